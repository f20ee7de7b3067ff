// Camera settings that the world already needs: the frame rate sets the camera period, which
// is also the period of the match log's frame lines. The perception issue adds the camera model,
// noise and drops to this struct.
#pragma once

namespace sim {

struct CameraConfig {
  int frame_hz = 30;  // the paper's 30 Hz (section 2.2.1); must divide physics_hz
  bool operator==(const CameraConfig&) const = default;
};

}  // namespace sim
