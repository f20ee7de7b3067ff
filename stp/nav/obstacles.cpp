// Exact point and segment tests against inflated circles, rectangles and the field bounds
// (see obstacles.h).
#include "stp/nav/obstacles.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace stp::nav {

namespace {

bool inside_open(const Box& b, Vec2 p) {
  return p.x > b.min_m.x && p.x < b.max_m.x && p.y > b.min_m.y && p.y < b.max_m.y;
}

bool inside_closed(const Box& b, Vec2 p) {
  return p.x >= b.min_m.x && p.x <= b.max_m.x && p.y >= b.min_m.y && p.y <= b.max_m.y;
}

Vec2 clamp_to(const Box& b, Vec2 p, double inset) {
  return {std::clamp(p.x, b.min_m.x + inset, std::max(b.min_m.x + inset, b.max_m.x - inset)),
          std::clamp(p.y, b.min_m.y + inset, std::max(b.min_m.y + inset, b.max_m.y - inset))};
}

// Narrows [t0, t1] to the parameters where a + t d lies strictly between lo and hi on one
// axis; false when that set is empty.
bool clip_axis(double a, double d, double lo, double hi, double& t0, double& t1) {
  if (d == 0.0) return a > lo && a < hi;
  double ta = (lo - a) / d, tb = (hi - a) / d;
  if (ta > tb) std::swap(ta, tb);
  t0 = std::max(t0, ta);
  t1 = std::min(t1, tb);
  return t0 < t1;
}

// Points that leave the obstacles containing p by the shortest move for each one.
void push_out_candidates(const ObstacleSet& set, Vec2 p, double clear, std::vector<Vec2>& out) {
  for (const Circle& c : set.circles) {
    const Vec2 d = p - c.centre_m;
    const double n = d.norm();
    if (n >= c.radius_m) continue;
    // A point at the very centre has no preferred direction; +x is as good as any and fixed.
    const Vec2 dir = n > 1e-12 ? d / n : Vec2{1.0, 0.0};
    out.push_back(c.centre_m + dir * (c.radius_m + clear));
  }
  for (const Box& b : set.boxes) {
    if (!inside_open(b, p)) continue;
    out.push_back({b.min_m.x - clear, p.y});
    out.push_back({b.max_m.x + clear, p.y});
    out.push_back({p.x, b.min_m.y - clear});
    out.push_back({p.x, b.max_m.y + clear});
  }
  if (!inside_closed(set.bounds, p)) out.push_back(clamp_to(set.bounds, p, clear));
}

}  // namespace

double segment_point_distance(Vec2 a, Vec2 b, Vec2 p) {
  const Vec2 ab = b - a;
  const double len2 = ab.squared_norm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + ab * t - p).norm();
}

bool segment_enters_circle(Vec2 a, Vec2 b, const Circle& c) {
  return segment_point_distance(a, b, c.centre_m) < c.radius_m;
}

bool segment_enters_box(Vec2 a, Vec2 b, const Box& box) {
  const Vec2 d = b - a;
  double t0 = 0.0, t1 = 1.0;
  return clip_axis(a.x, d.x, box.min_m.x, box.max_m.x, t0, t1) &&
         clip_axis(a.y, d.y, box.min_m.y, box.max_m.y, t0, t1);
}

bool ObstacleSet::blocked(Vec2 p) const {
  if (!inside_closed(bounds, p)) return true;
  for (const Circle& c : circles) {
    if ((p - c.centre_m).squared_norm() < c.radius_m * c.radius_m) return true;
  }
  for (const Box& b : boxes) {
    if (inside_open(b, p)) return true;
  }
  return false;
}

bool ObstacleSet::segment_free(Vec2 a, Vec2 b) const {
  // The bounds are convex: both ends inside means the whole segment is.
  if (!inside_closed(bounds, a) || !inside_closed(bounds, b)) return false;
  for (const Circle& c : circles) {
    if (segment_enters_circle(a, b, c)) return false;
  }
  for (const Box& box : boxes) {
    if (segment_enters_box(a, b, box)) return false;
  }
  return true;
}

std::optional<Vec2> ObstacleSet::nearest_free(Vec2 p, double max_shift_m, double clear_m) const {
  if (!blocked(p)) return p;
  // Two rounds of shortest push-outs cover a point pushed out of one obstacle into its
  // neighbour; a ring of fixed directions catches what they miss (deep in a cluster).
  std::vector<Vec2> candidates;
  push_out_candidates(*this, p, clear_m, candidates);
  const std::size_t first_round = candidates.size();
  for (std::size_t i = 0; i < first_round; ++i) {
    if (blocked(candidates[i])) push_out_candidates(*this, candidates[i], clear_m, candidates);
  }
  constexpr int kRings = 8, kDirections = 16;
  for (int r = 1; r <= kRings; ++r) {
    for (int k = 0; k < kDirections; ++k) {
      const double angle = 2.0 * std::numbers::pi * k / kDirections;
      candidates.push_back(p + Vec2{std::cos(angle), std::sin(angle)} * (max_shift_m * r / kRings));
    }
  }
  std::optional<Vec2> best;
  double best_d2 = max_shift_m * max_shift_m;
  for (Vec2 c : candidates) {
    const double d2 = (c - p).squared_norm();
    if (d2 <= best_d2 && !blocked(c)) {
      best = c;
      best_d2 = d2;
    }
  }
  return best;
}

namespace {

// v without its component against the outward unit normal n (kept when it points out).
Vec2 without_inward(Vec2 v, Vec2 n) {
  const double into = v.dot(n);
  return into < 0.0 ? v - n * into : v;
}

// The outward normal of the face of `box` nearest to `p` (inside it).
Vec2 nearest_face_normal(const Box& box, Vec2 p) {
  const double faces[4] = {p.x - box.min_m.x, box.max_m.x - p.x, p.y - box.min_m.y,
                           box.max_m.y - p.y};
  const Vec2 normals[4] = {{-1.0, 0.0}, {1.0, 0.0}, {0.0, -1.0}, {0.0, 1.0}};
  int best = 0;
  for (int i = 1; i < 4; ++i)
    if (faces[i] < faces[best]) best = i;
  return normals[best];
}

bool inside_box(const Box& box, Vec2 p) {
  return p.x > box.min_m.x && p.x < box.max_m.x && p.y > box.min_m.y && p.y < box.max_m.y;
}

}  // namespace

Vec2 slide_velocity(const ObstacleSet& set, Vec2 p, Vec2 v_mps) {
  Vec2 v = v_mps;
  // Two passes: removing one inward component can add one toward a neighbour.
  for (int pass = 0; pass < 2; ++pass) {
    for (const Circle& c : set.circles) {
      const Vec2 out = p - c.centre_m;
      const double d = out.norm();
      if (d < c.radius_m && d > 1e-9) v = without_inward(v, out * (1.0 / d));
    }
    for (const Box& b : set.boxes)
      if (inside_box(b, p)) v = without_inward(v, nearest_face_normal(b, p));
    if (p.x < set.bounds.min_m.x) v.x = std::max(v.x, 0.0);
    if (p.x > set.bounds.max_m.x) v.x = std::min(v.x, 0.0);
    if (p.y < set.bounds.min_m.y) v.y = std::max(v.y, 0.0);
    if (p.y > set.bounds.max_m.y) v.y = std::min(v.y, 0.0);
  }
  return v;
}

Circle inflated_circle(Vec2 centre_m, double radius_m, double our_radius_m, double margin_m) {
  return {centre_m, radius_m + our_radius_m + margin_m};
}

Box field_bounds(const sim::wire::FieldGeometry& field, double our_radius_m, double margin_m) {
  const double inset = our_radius_m + margin_m;
  return {{-field.half_length() + inset, -field.half_width() + inset},
          {field.half_length() - inset, field.half_width() - inset}};
}

Box defense_area(const sim::wire::FieldGeometry& field, int sign, double our_radius_m,
                 double margin_m) {
  const double grow = our_radius_m + margin_m;
  const double line = sign * field.half_length();
  const double inner = line - sign * (field.defense_area_depth_m + grow);
  const double outer = line + sign * field.goal_depth_m;  // behind the line: meets the bounds
  const double half_w = field.defense_area_width_m / 2 + grow;
  return {{std::min(inner, outer), -half_w}, {std::max(inner, outer), half_w}};
}

}  // namespace stp::nav
