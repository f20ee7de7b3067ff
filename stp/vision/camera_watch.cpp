// The camera watch during play; see camera_watch.h.
#include "stp/vision/camera_watch.h"

#include <algorithm>

namespace stp::vision {

bool CameraWatch::jumped(const CalibrationCheck& check) const {
  const double limit = std::max(config_.min_jump_px, config_.jump_ratio * baseline_median_px_);
  return check.median_px > limit || check.samples < config_.lost_fraction * baseline_samples_;
}

std::optional<CalibrationResult> CameraWatch::watch(const sim::wire::CameraFrame& frame,
                                                    const sim::wire::FieldGeometry& field,
                                                    const sim::wire::CameraModel& model,
                                                    const CalibrationConfig& calibration) {
  if (frames_++ % config_.period_frames != 0) return std::nullopt;
  const CalibrationCheck check =
      check_calibration(frame, field, model, config_.site_stride, calibration);
  if (!check.ok) return std::nullopt;
  if (checks_ < config_.baseline_checks) {
    // The usual level: the smallest median and the largest count of the first checks, so that
    // a bump during them does not become the usual.
    baseline_median_px_ =
        checks_ == 0 ? check.median_px : std::min(baseline_median_px_, check.median_px);
    baseline_samples_ =
        checks_ == 0 ? check.samples : std::max(baseline_samples_, double(check.samples));
    ++checks_;
    return std::nullopt;
  }
  jumps_in_a_row_ = jumped(check) ? jumps_in_a_row_ + 1 : 0;
  if (jumps_in_a_row_ < 2) return std::nullopt;
  jumps_in_a_row_ = 0;
  CalibrationResult r = calibrate_camera(frame, field, model, calibration);
  if (!r.ok()) return std::nullopt;
  checks_ = 0;
  return r;
}

}  // namespace stp::vision
