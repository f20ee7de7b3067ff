// Settings of the two overhead cameras (paper, section 2.2.1; DESIGN.md section 7): frame
// rate, vision latency and drops, the pinhole-with-distortion model of each team's camera,
// the realism of the image (sensor noise, illumination, jitter, motion smear), how each paint
// looks in YUV, and each team's marker pattern set.
#pragma once

#include <array>

#include "sim/wire/camera_model.h"
#include "sim/wire/marker_pattern.h"
#include "sim/wire/paint.h"
#include "sim/wire/team_colour.h"

namespace sim {

struct Yuv {
  int y = 0, u = 128, v = 128;
  bool operator==(const Yuv&) const = default;
};

// BT.601 YUV of plausible RGB paints: carpet (40,120,40), white (230,230,230), ball orange
// (255,100,0), robot black (30,30,30), team yellow (240,220,30) and blue (30,60,220), markers
// pink (255,80,180), light green (120,240,80) and cyan (40,200,230), floor grey (90,90,90).
inline std::array<Yuv, wire::kPaintCount> default_paints() {
  return {{{87, 102, 95},
           {230, 128, 128},
           {135, 52, 214},
           {30, 128, 128},
           {204, 30, 153},
           {69, 213, 100},
           {144, 148, 207},
           {186, 68, 81},
           {156, 170, 46},
           {90, 128, 128}}};
}

// The two cameras differ slightly in position and tilt, as two teams' cameras on one rig did.
inline wire::CameraModel default_camera(wire::TeamColour team) {
  wire::CameraModel m;
  const bool yellow = team == wire::TeamColour::kYellow;
  m.position_m = yellow ? wire::Vec3{0.04, -0.03, 3.5} : wire::Vec3{-0.05, 0.02, 3.45};
  m.rx_rad = yellow ? 0.012 : -0.009;
  m.ry_rad = yellow ? -0.008 : 0.011;
  m.rz_rad = yellow ? 0.006 : -0.004;
  m.focal_px = yellow ? 580.0 : 585.0;
  m.k1 = yellow ? -0.06 : -0.05;
  return m;
}

struct CameraConfig {
  int frame_hz = 30;        // the paper's 30 Hz (section 2.2.1); must divide physics_hz
  double latency_s = 0.05;  // capture to delivery (DESIGN.md section 7)
  double drop_rate = 0.01;  // fraction of frames lost
  std::array<wire::CameraModel, 2> models = {default_camera(wire::TeamColour::kYellow),
                                             default_camera(wire::TeamColour::kBlue)};
  double noise_y_sigma = 4.0;  // per-pixel sensor noise, grey levels
  double noise_uv_sigma = 3.0;
  double illumination_gradient = 0.12;   // Y gain falls by this much toward the image corners
  double brightness_jitter_sigma = 2.0;  // per-frame Y offset, grey levels
  double exposure_s = 0.01;              // shutter time: a moving ball smears over this time
  std::array<Yuv, wire::kPaintCount> paints = default_paints();
  std::array<wire::PatternSet, 2> patterns = {wire::default_pattern_set(),
                                              wire::default_pattern_set()};
  bool operator==(const CameraConfig&) const = default;
};

}  // namespace sim
