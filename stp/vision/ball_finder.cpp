// The ball finder; see ball_finder.h.
#include "stp/vision/ball_finder.h"

#include <algorithm>
#include <cmath>

namespace stp::vision {

std::vector<sim::wire::BallDetection> find_balls(std::span<const Region> orange,
                                                 const ImageGeometry& geometry,
                                                 const BallFinderConfig& config) {
  std::vector<sim::wire::BallDetection> found;
  for (const Region& r : orange) {
    if (r.area_px < 2) break;  // sorted by area: the rest is noise
    const auto pos = geometry.to_field(r, config.radius_m);
    if (!pos) continue;
    const double expected = geometry.disc_area_px(*pos, config.radius_m, config.radius_m);
    const double ratio = r.area_px / expected;
    const double elongation = static_cast<double>(std::max(r.width_px(), r.height_px())) /
                              std::max(1, std::min(r.width_px(), r.height_px()));
    if (ratio < config.min_area_ratio || ratio > config.max_area_ratio ||
        elongation > config.max_elongation) {
      continue;
    }
    // Confidence: 1 for the expected area, falling off logarithmically on either side.
    const double confidence = std::clamp(1.0 - std::abs(std::log(ratio)) / 2.0, 0.05, 1.0);
    found.push_back({*pos, confidence});
  }
  std::stable_sort(found.begin(), found.end(),
                   [](const auto& a, const auto& b) { return a.confidence > b.confidence; });
  if (found.size() > static_cast<size_t>(config.max_candidates)) {
    found.resize(static_cast<size_t>(config.max_candidates));
  }
  return found;
}

}  // namespace stp::vision
