// Watching the camera during play (paper, section 2.2.1, extended: a camera knocked during a
// match, a real hazard of the shared 2004 rigs, leaves the team's calibration wrong by the knock
// and shifts every position it reports by the same few millimetres; nothing in the motion of the
// robots shows it, since the error is the same for everything). Every period_frames frames the
// team checks its model against the live frame (check_calibration): the first baseline_checks
// give the model's usual median edge distance (the smallest) and edge count (the largest) on
// frames of play; afterwards a check whose median distance is above max(min_jump_px, jump_ratio x
// the usual) or whose edges fall below lost_fraction of the usual, twice in a row, means the
// camera has moved. The team
// then re-estimates its camera from that frame, starting from its current model (calibrate_camera
// with robots on the field: the robust fit discounts them), and takes the result only when the
// fit succeeded; the watch then starts a new baseline. Deterministic; it reads only pixels. Not run
// by the team yet: on the default tournament it changed matches without a bump (stp/team.cpp).
#pragma once

#include <optional>

#include "sim/wire/camera_frame.h"
#include "sim/wire/camera_model.h"
#include "sim/wire/field_geometry.h"
#include "stp/vision/calibration.h"

namespace stp::vision {

struct CameraWatchConfig {
  int period_frames = 30;  // one check a second at 30 Hz
  int baseline_checks = 3;
  double min_jump_px = 0.6;  // a shift of 4 mm on the field at 6 mm a pixel
  double jump_ratio = 3.0;
  double lost_fraction = 0.5;
  int site_stride = 4;  // a quarter of the edge sites: the check costs a fraction of a fit
  bool operator==(const CameraWatchConfig&) const = default;
};

class CameraWatch {
 public:
  explicit CameraWatch(const CameraWatchConfig& config = {}) : config_(config) {}

  // One frame of play seen through `model`: a new model when the camera was found moved and
  // re-estimated, else nothing.
  std::optional<CalibrationResult> watch(const sim::wire::CameraFrame& frame,
                                         const sim::wire::FieldGeometry& field,
                                         const sim::wire::CameraModel& model,
                                         const CalibrationConfig& calibration);

 private:
  bool jumped(const CalibrationCheck& check) const;

  CameraWatchConfig config_;
  int frames_ = 0;
  int checks_ = 0;  // in the current baseline
  double baseline_median_px_ = 0.0;
  double baseline_samples_ = 0.0;
  int jumps_in_a_row_ = 0;
};

}  // namespace stp::vision
