// The vision pipeline of one team; see vision.h.
#include "stp/vision/vision.h"

#include <algorithm>

namespace stp::vision {

using sim::wire::Paint;

Vision::Vision(const VisionConfig& config, sim::wire::TeamColour team,
               const sim::wire::CameraModel& camera)
    : config_(config), team_(team), table_(config.thresholds), geometry_(camera) {
  for (const auto& robot : config_.pattern.robots) {
    for (Paint p : robot) {
      if (std::find(marker_paints_.begin(), marker_paints_.end(), p) == marker_paints_.end()) {
        marker_paints_.push_back(p);
      }
    }
  }
  std::sort(marker_paints_.begin(), marker_paints_.end());
}

sim::wire::DetectionFrame Vision::process(const sim::wire::CameraFrame& frame) {
  sim::wire::DetectionFrame out;
  out.capture_time = frame.capture_time;
  out.sequence = frame.sequence;
  counts_ = {};
  if (segmenter_.segment(table_, frame) != SegmentStatus::kOk) return out;
  counts_.regions = static_cast<int>(segmenter_.regions().all().size());

  out.balls = find_balls(segmenter_.regions(Paint::kOrange), geometry_, config_.ball);
  const bool yellow = team_ == sim::wire::TeamColour::kYellow;
  std::vector<std::span<const Region>> marker_lists;
  for (Paint p : marker_paints_) marker_lists.push_back(segmenter_.regions(p));
  RobotsFound robots = find_robots(segmenter_.regions(yellow ? Paint::kYellow : Paint::kBlue),
                                   segmenter_.regions(yellow ? Paint::kBlue : Paint::kYellow),
                                   marker_lists, geometry_, config_.pattern, config_.robots);
  out.own = std::move(robots.own);
  out.opponents = std::move(robots.opponents);
  counts_.balls = static_cast<int>(out.balls.size());
  counts_.own = static_cast<int>(out.own.size());
  counts_.opponents = static_cast<int>(out.opponents.size());
  return out;
}

}  // namespace stp::vision
