// One team's overhead camera and the line from it to the team's computer (paper, section 2.2.1;
// DESIGN.md sections 3 and 7): at every camera tick the camera takes a frame of the truth (or
// drops it), and the frame reaches the team one vision latency later, through the world's one
// delay type (delay_line.h), as the radio packets and the RefBox characters do.
//
// The camera either renders pixels (the team runs its own vision on them) or, in the reduced
// perception mode, draws noisy detections directly (detection_camera.h). Each delivery also
// carries the truth at capture: the team never sees it, the arena uses it to judge what the team
// made of the frame. A camera fault (camera_faults.h) loses frames before the camera takes them,
// and a bump moves the camera before the capture it comes before. Rendered frames' buffers are
// pooled, so a match allocates a handful of them.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "sim/camera.h"
#include "sim/camera_faults.h"
#include "sim/delay_line.h"
#include "sim/detection_camera.h"
#include "sim/truth.h"
#include "sim/wire/camera_frame.h"
#include "sim/wire/detection_frame.h"
#include "sim/wire/random_stream.h"
#include "sim/wire/team_colour.h"
#include "sim/wire/time.h"

namespace sim {

struct WorldConfig;

enum class CameraOutput { kPixels, kDetections };

struct CameraDelivery {
  WorldTruth truth;                 // the world at capture: for judging, never for the team
  wire::CameraFrame frame;          // CameraOutput::kPixels
  wire::DetectionFrame detections;  // CameraOutput::kDetections
};

class CameraLink {
 public:
  // `stream` gives the camera's noise, jitter and drops; `faults` its blackouts, drop bursts
  // and bumps (none by default).
  CameraLink(CameraOutput output, const WorldConfig& world, const DetectionNoise& noise,
             wire::TeamColour team, wire::RandomStream stream, CameraFaults faults = {});

  CameraOutput output() const { return output_; }
  std::int64_t latency_ticks() const { return line_.delay_ticks(); }
  // Game setup: the empty field, shot for the team's calibration and handed over at once (a
  // frame marked `setup`); nothing in the detections mode, which has no image.
  std::optional<wire::CameraFrame> setup_frame(wire::Time now);
  // Frame `sequence` of the truth at truth.now, sent down the line; false when it was dropped.
  bool capture(const WorldTruth& truth, std::int64_t sequence);
  // The oldest frame that has arrived by `now`, or nothing.
  std::optional<CameraDelivery> take_arrived(wire::Time now) { return line_.take_arrived(now); }
  // A delivered frame's pixel buffer, back for the next capture.
  void recycle(wire::CameraFrame&& frame);
  // The pixel camera (nothing in the detections mode), for looking through it.
  Camera* camera() { return camera_ ? &*camera_ : nullptr; }

 private:
  wire::CameraFrame spare_frame();

  CameraOutput output_;
  std::optional<Camera> camera_;                     // kPixels
  std::optional<DetectionCamera> detection_camera_;  // kDetections
  DelayLine<CameraDelivery> line_;
  CameraFaults faults_;
  wire::CameraModel calibrated_;  // the pose before any bump
  std::vector<wire::CameraFrame> spare_frames_;
};

}  // namespace sim
