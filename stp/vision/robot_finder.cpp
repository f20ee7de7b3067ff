// The robot finder; see robot_finder.h.
#include "stp/vision/robot_finder.h"

#include <algorithm>
#include <cmath>

#include "stp/vision/pattern_matcher.h"

namespace stp::vision {

namespace {

using sim::wire::Vec2;

struct Centre {
  Vec2 pos_m;
  double confidence;
};

// Centre markers of the right size, one per robot: a marker split by noise, or a neighbour's
// stray blob, yields a second region close to a larger one, which is dropped.
std::vector<Centre> centres(std::span<const Region> regions, const ImageGeometry& g,
                            double radius_m, const RobotFinderConfig& c) {
  std::vector<Centre> out;
  for (const Region& r : regions) {
    if (r.area_px < 3) break;  // sorted by area
    const auto p = g.to_field(r, c.top_height_m);
    if (!p) continue;
    const double ratio = r.area_px / g.disc_area_px(*p, c.top_height_m, radius_m);
    if (ratio < c.centre_min_area_ratio || ratio > c.centre_max_area_ratio) continue;
    const bool duplicate = std::any_of(out.begin(), out.end(), [&](const Centre& o) {
      return (o.pos_m - *p).norm() < c.min_separation_m;
    });
    if (duplicate) continue;
    out.push_back({*p, std::clamp(1.0 - std::abs(std::log(ratio)) / 2.0, 0.05, 1.0)});
  }
  return out;
}

std::vector<MarkerSeen> markers(std::span<const std::span<const Region>> lists,
                                const ImageGeometry& g, const sim::wire::PatternSet& pattern,
                                const RobotFinderConfig& c) {
  double slot_radius = 0.0;
  for (const auto& s : pattern.slots) slot_radius = std::max(slot_radius, s.radius_m);
  std::vector<MarkerSeen> out;
  for (const auto& list : lists) {
    for (const Region& r : list) {
      if (r.area_px < 2) break;
      const auto p = g.to_field(r, c.top_height_m);
      if (!p) continue;
      const double ratio = r.area_px / g.disc_area_px(*p, c.top_height_m, slot_radius);
      if (ratio < c.marker_min_area_ratio || ratio > c.marker_max_area_ratio) continue;
      out.push_back({*p, r.paint});
    }
  }
  return out;
}

}  // namespace

RobotsFound find_robots(std::span<const Region> own_centres,
                        std::span<const Region> opponent_centres,
                        std::span<const std::span<const Region>> marker_regions,
                        const ImageGeometry& geometry, const sim::wire::PatternSet& pattern,
                        const RobotFinderConfig& config) {
  RobotsFound found;
  const double centre_r = pattern.centre_radius_m;
  for (const Centre& c : centres(opponent_centres, geometry, centre_r, config)) {
    found.opponents.push_back({std::nullopt, c.pos_m, std::nullopt, c.confidence, 0.0});
  }
  const std::vector<MarkerSeen> all_markers = markers(marker_regions, geometry, pattern, config);
  std::vector<MarkerSeen> near;
  for (const Centre& c : centres(own_centres, geometry, centre_r, config)) {
    near.clear();
    for (const MarkerSeen& m : all_markers) {
      if ((m.pos_m - c.pos_m).norm() <= config.marker_search_radius_m) near.push_back(m);
    }
    const auto match = match_pattern(c.pos_m, near, pattern);
    if (!match || match->fit_error_m > config.max_fit_error_m) continue;
    const double fit_quality = 1.0 - match->fit_error_m / config.max_fit_error_m;
    const double completeness =
        static_cast<double>(match->markers_matched) / static_cast<double>(pattern.slots.size());
    const sim::wire::RobotDetection d{match->id, match->pos_m, match->theta_rad,
                                      c.confidence * fit_quality * completeness,
                                      match->fit_error_m};
    auto same_id = std::find_if(found.own.begin(), found.own.end(),
                                [&](const auto& o) { return o.id == d.id; });
    if (same_id == found.own.end()) {
      found.own.push_back(d);
    } else if (d.confidence > same_id->confidence) {
      *same_id = d;
    }
  }
  std::sort(found.own.begin(), found.own.end(),
            [](const auto& a, const auto& b) { return *a.id < *b.id; });
  return found;
}

}  // namespace stp::vision
