// The ball finder; see ball_finder.h.
#include "stp/vision/ball_finder.h"

#include <algorithm>
#include <cmath>

namespace stp::vision {

namespace {

// An orange piece and where it lies on the field.
struct Piece {
  Region region;
  sim::wire::Vec2 pos_m;
};

// Two regions as one: areas summed, centroids weighted by area, bounding boxes joined.
Region merged(const Region& a, const Region& b) {
  Region m = a;
  const double total = a.area_px + b.area_px;
  m.area_px = a.area_px + b.area_px;
  m.centroid_x_px = (a.centroid_x_px * a.area_px + b.centroid_x_px * b.area_px) / total;
  m.centroid_y_px = (a.centroid_y_px * a.area_px + b.centroid_y_px * b.area_px) / total;
  m.x_min_px = std::min(a.x_min_px, b.x_min_px);
  m.y_min_px = std::min(a.y_min_px, b.y_min_px);
  m.x_max_px = std::max(a.x_max_px, b.x_max_px);
  m.y_max_px = std::max(a.y_max_px, b.y_max_px);
  m.run_count = a.run_count + b.run_count;
  return m;
}

}  // namespace

std::vector<sim::wire::BallDetection> find_balls(std::span<const Region> orange,
                                                 const ImageGeometry& geometry,
                                                 const BallFinderConfig& config) {
  // Regions come largest first, so each piece joins the largest one near it; a ball's pieces
  // are few and the list is short (a handful of orange regions in a frame).
  std::vector<Piece> pieces;
  for (const Region& r : orange) {
    if (r.area_px < 2) break;  // sorted by area: the rest is single-pixel noise
    const auto pos = geometry.to_field(r, config.radius_m);
    if (!pos) continue;
    auto near = std::find_if(pieces.begin(), pieces.end(), [&](const Piece& p) {
      return (p.pos_m - *pos).norm() < config.merge_distance_m;
    });
    if (near == pieces.end()) {
      pieces.push_back({r, *pos});
      continue;
    }
    const Region joined = merged(near->region, r);
    if (const auto joined_pos = geometry.to_field(joined, config.radius_m)) {
      near->region = joined;
      near->pos_m = *joined_pos;
    }
  }

  std::vector<sim::wire::BallDetection> found;
  for (const Piece& p : pieces) {
    const Region& r = p.region;
    const double expected = geometry.disc_area_px(p.pos_m, config.radius_m, config.radius_m);
    const double ratio = r.area_px / expected;
    const double elongation = static_cast<double>(std::max(r.width_px(), r.height_px())) /
                              std::max(1, std::min(r.width_px(), r.height_px()));
    if (ratio < config.min_area_ratio || ratio > config.max_area_ratio ||
        elongation > config.max_elongation) {
      continue;
    }
    found.push_back({p.pos_m, std::min(1.0, ratio / config.whole_area_ratio)});
  }
  std::stable_sort(found.begin(), found.end(),
                   [](const auto& a, const auto& b) { return a.confidence > b.confidence; });
  if (found.size() > static_cast<size_t>(config.max_candidates)) {
    found.resize(static_cast<size_t>(config.max_candidates));
  }
  return found;
}

}  // namespace stp::vision
