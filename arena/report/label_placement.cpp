// Greedy label placement; see label_placement.h.
#include "arena/report/label_placement.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace arena {

namespace {

constexpr int kRings = 3;  // candidate rings around the anchor, each a label height farther out

// The eight positions of ring k, in order of preference: right, left, above, below, then the
// diagonals (a label to the right reads most naturally, as in the paper's Fig. 5).
std::vector<LabelBox> candidates(const LabelRequest& r) {
  std::vector<LabelBox> out;
  for (int k = 0; k < kRings; ++k) {
    const double d = r.anchor_radius + r.gap + k * (r.h + r.gap);
    const double ax = r.anchor_x, ay = r.anchor_y, w = r.w, h = r.h;
    out.push_back({ax + d, ay - h / 2, w, h});      // right
    out.push_back({ax - d - w, ay - h / 2, w, h});  // left
    out.push_back({ax - w / 2, ay - d - h, w, h});  // above
    out.push_back({ax - w / 2, ay + d, w, h});      // below
    out.push_back({ax + d, ay - d - h, w, h});      // above right
    out.push_back({ax - d - w, ay - d - h, w, h});  // above left
    out.push_back({ax + d, ay + d, w, h});          // below right
    out.push_back({ax - d - w, ay + d, w, h});      // below left
  }
  return out;
}

LabelBox clamped(LabelBox b, const LabelBox& bounds) {
  b.x = std::max(bounds.x, std::min(b.x, bounds.x + bounds.w - b.w));
  b.y = std::max(bounds.y, std::min(b.y, bounds.y + bounds.h - b.h));
  return b;
}

double overlap_sum(const LabelBox& b, const std::vector<LabelBox>& boxes) {
  double sum = 0.0;
  for (const LabelBox& o : boxes) sum += overlap_area(b, o);
  return sum;
}

// The grid's place free of labels that covers obstacles least, then is nearest the anchor.
std::optional<LabelBox> grid_place(const LabelRequest& r, const LabelBox& bounds,
                                   const std::vector<LabelBox>& placed,
                                   const std::vector<LabelBox>& obstacles) {
  std::optional<LabelBox> best;
  double best_cost = std::numeric_limits<double>::infinity();
  const double sx = std::max(1.0, r.w / 4), sy = std::max(1.0, r.h / 2);
  for (double y = bounds.y; y + r.h <= bounds.y + bounds.h + 1e-9; y += sy) {
    for (double x = bounds.x; x + r.w <= bounds.x + bounds.w + 1e-9; x += sx) {
      const LabelBox b{x, y, r.w, r.h};
      if (overlap_sum(b, placed) > 0.0) continue;
      const double c = 1e6 * overlap_sum(b, obstacles) +
                       std::hypot(x + r.w / 2 - r.anchor_x, y + r.h / 2 - r.anchor_y);
      if (c < best_cost) best = b, best_cost = c;
    }
  }
  return best;
}

}  // namespace

double overlap_area(const LabelBox& a, const LabelBox& b) {
  const double w = std::min(a.x + a.w, b.x + b.w) - std::max(a.x, b.x);
  const double h = std::min(a.y + a.h, b.y + b.h) - std::max(a.y, b.y);
  return w > 0.0 && h > 0.0 ? w * h : 0.0;
}

bool inside(const LabelBox& box, const LabelBox& bounds) {
  return box.x >= bounds.x && box.y >= bounds.y && box.x + box.w <= bounds.x + bounds.w &&
         box.y + box.h <= bounds.y + bounds.h;
}

std::vector<LabelBox> place_labels(const std::vector<LabelRequest>& labels, const LabelBox& bounds,
                                   const std::vector<LabelBox>& obstacles) {
  std::vector<LabelBox> placed;
  for (const LabelRequest& r : labels) {
    LabelBox best;
    double best_cost = std::numeric_limits<double>::infinity();
    for (const LabelBox& candidate : candidates(r)) {
      // A candidate off the picture is moved inside; one that had to move counts a little
      // against it, so an untouched free position wins.
      const LabelBox b = clamped(candidate, bounds);
      const bool moved = b.x != candidate.x || b.y != candidate.y;
      const double c =
          4.0 * overlap_sum(b, placed) + overlap_sum(b, obstacles) + (moved ? 1e-3 : 0.0);
      if (c < best_cost) best = b, best_cost = c;
      if (c == 0.0) break;
    }
    if (overlap_sum(best, placed) > 0.0)
      best = grid_place(r, bounds, placed, obstacles).value_or(best);
    placed.push_back(best);
  }
  return placed;
}

}  // namespace arena
