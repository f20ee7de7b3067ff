// Tangent meeting points and box corners as one-way-point detours (see detour.h).
#include "stp/nav/detour.h"

#include <array>
#include <cmath>
#include <vector>

namespace stp::nav {

namespace {

// The two directions from `from` that touch the circle (centre c, radius r), or nothing when
// `from` is inside it.
std::optional<std::array<Vec2, 2>> tangent_directions(Vec2 from, Vec2 c, double r) {
  const Vec2 d = c - from;
  const double n = d.norm();
  if (n <= r) return std::nullopt;
  const double half = std::asin(r / n);
  const Vec2 u = d / n;
  return std::array<Vec2, 2>{u.rotated(half), u.rotated(-half)};
}

// Where the rays a + s da and b + t db meet with s, t > 0; nothing for parallel rays.
std::optional<Vec2> ray_meeting(Vec2 a, Vec2 da, Vec2 b, Vec2 db) {
  const double det = da.x * db.y - da.y * db.x;
  if (std::abs(det) < 1e-9) return std::nullopt;
  const Vec2 ab = b - a;
  const double s = (ab.x * db.y - ab.y * db.x) / det;
  const double t = (ab.x * da.y - ab.y * da.x) / det;
  if (s <= 0.0 || t <= 0.0) return std::nullopt;
  return a + da * s;
}

void circle_candidates(Vec2 start, Vec2 goal, const Circle& c, double clear,
                       std::vector<Vec2>& out) {
  const double r = c.radius_m + clear;
  const auto from_start = tangent_directions(start, c.centre_m, r);
  const auto from_goal = tangent_directions(goal, c.centre_m, r);
  if (!from_start || !from_goal) return;
  for (const Vec2 ds : *from_start) {
    for (const Vec2 dg : *from_goal) {
      if (const auto p = ray_meeting(start, ds, goal, dg)) out.push_back(*p);
    }
  }
}

void box_candidates(const Box& b, double clear, std::vector<Vec2>& out) {
  out.push_back({b.min_m.x - clear, b.min_m.y - clear});
  out.push_back({b.min_m.x - clear, b.max_m.y + clear});
  out.push_back({b.max_m.x + clear, b.min_m.y - clear});
  out.push_back({b.max_m.x + clear, b.max_m.y + clear});
}

}  // namespace

std::optional<Detour> shortest_detour(Vec2 start_m, Vec2 goal_m, const ObstacleSet& obstacles,
                                      double clear_m) {
  std::vector<Vec2> candidates;
  for (const Circle& c : obstacles.circles) {
    if (segment_enters_circle(start_m, goal_m, c))
      circle_candidates(start_m, goal_m, c, clear_m, candidates);
  }
  for (const Box& b : obstacles.boxes) {
    if (segment_enters_box(start_m, goal_m, b)) box_candidates(b, clear_m, candidates);
  }
  std::optional<Detour> best;
  for (const Vec2 p : candidates) {
    const double length = (p - start_m).norm() + (goal_m - p).norm();
    if (best && length >= best->length_m) continue;
    if (obstacles.blocked(p) || !obstacles.segment_free(start_m, p) ||
        !obstacles.segment_free(p, goal_m))
      continue;
    best = Detour{p, length};
  }
  return best;
}

}  // namespace stp::nav
