// One overhead camera image as it reaches a team (paper, section 2.2.1): YUV 4:2:2 pixels in
// UYVY byte order and the tick at which the image was captured. The renderer that fills it
// is sim/camera.cpp.
#pragma once

#include <cstdint>
#include <vector>

#include "sim/wire/time.h"

namespace sim::wire {

struct CameraFrame {
  Time capture_time;
  std::int64_t sequence = 0;  // frame number of this camera, counting dropped frames
  int width_px = 640;
  int height_px = 480;
  std::vector<std::uint8_t> uyvy;  // width_px * height_px * 2 bytes: U0 Y0 V0 Y1 per pixel pair
  // The empty field at game setup, shot for the team's calibration: not a frame of play.
  bool setup = false;

  bool operator==(const CameraFrame&) const = default;
};

}  // namespace sim::wire
