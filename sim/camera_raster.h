// Row spans for the camera's object passes (sim/camera.cpp, for speed): the part of
// one image row that a shape covers, so that a pass visits only the pixels an object can touch
// instead of its bounding box. Every shape here is convex, so its cut by a row is one interval;
// all coordinates are pixels (pixel i's centre at i + 0.5), rows are the line y = const.
// Header only: sim/CMakeLists.txt lists its sources by name.
#pragma once

#include <algorithm>
#include <cmath>
#include <utility>

#include "sim/wire/vec2.h"

namespace sim {

// The x interval [lo, hi] of a row inside a shape; empty when lo > hi.
struct RowSpan {
  double lo = 1.0, hi = 0.0;
  bool empty() const { return lo > hi; }
  RowSpan hull(RowSpan o) const {  // the smallest interval holding both
    if (empty()) return o;
    if (o.empty()) return *this;
    return {std::min(lo, o.lo), std::max(hi, o.hi)};
  }
  RowSpan meet(RowSpan o) const { return {std::max(lo, o.lo), std::min(hi, o.hi)}; }
};

// The half-plane k x + e <= 0 (x the column; e holds the row's part).
inline RowSpan half_plane_span(double k, double e) {
  if (k == 0) return e <= 0 ? RowSpan{-1e300, 1e300} : RowSpan{};
  return k > 0 ? RowSpan{-1e300, -e / k} : RowSpan{-e / k, 1e300};
}

// The disc of radius r about c.
inline RowSpan disc_span(wire::Vec2 c, double r, double y) {
  const double dy = y - c.y;
  if (!(r > 0) || std::abs(dy) > r) return {};
  const double half = std::sqrt(r * r - dy * dy);
  return {c.x - half, c.x + half};
}

// The ellipse {c + d : d^T Q d <= 1}, Q = [[q00, q01], [q01, q11]] positive definite: a circle
// on a plane seen through the camera's local affine map.
inline RowSpan ellipse_span(wire::Vec2 c, double q00, double q01, double q11, double y) {
  // q00 du^2 + 2 q01 dv du + (q11 dv^2 - 1) <= 0, a quadratic in du.
  const double dv = y - c.y;
  if (!(q00 > 0)) return {};
  const double b = q01 * dv, disc = b * b - q00 * (q11 * dv * dv - 1.0);
  if (disc < 0) return {};
  const double root = std::sqrt(disc);
  return {c.x + (-b - root) / q00, c.x + (-b + root) / q00};
}

// The capsule of points within r of the segment a-b: the union of the discs at its ends and
// the band along it; the union is convex, so the hull of the three cuts is the capsule's cut.
inline RowSpan capsule_span(wire::Vec2 a, wire::Vec2 b, double r, double y) {
  RowSpan s = disc_span(a, r, y).hull(disc_span(b, r, y));
  const wire::Vec2 d = b - a;
  const double len = d.norm();
  if (!(len > 0) || !(r > 0)) return s;
  const wire::Vec2 t = d / len;
  // Along the segment: 0 <= (p - a).t <= len; across it: |(p - a) x t| <= r, p = (x, y).
  // Each is lo <= k x + e <= hi, an interval of x (all or nothing when k = 0).
  RowSpan band{-1e300, 1e300};
  auto cut = [&](double k, double e, double lo, double hi) {
    if (k == 0) {
      if (e < lo || e > hi) band = {};
      return;
    }
    double x0 = (lo - e) / k, x1 = (hi - e) / k;
    if (x0 > x1) std::swap(x0, x1);
    band = band.meet({x0, x1});
  };
  const double ry = y - a.y;
  cut(t.x, -a.x * t.x + ry * t.y, 0.0, len);
  cut(t.y, -a.x * t.y - ry * t.x, -r, r);
  return band.empty() ? s : s.hull(band);
}

// A convex polygon with `n` corners in order (either winding).
inline RowSpan convex_span(const wire::Vec2* corners, int n, double y) {
  RowSpan s;
  for (int i = 0; i < n; ++i) {
    const wire::Vec2 p = corners[i], q = corners[(i + 1) % n];
    if ((p.y - y) * (q.y - y) > 0) continue;  // the edge lies above or below the row
    if (p.y == q.y) {
      s = s.hull({std::min(p.x, q.x), std::max(p.x, q.x)});
      continue;
    }
    const double x = p.x + (q.x - p.x) * (y - p.y) / (q.y - p.y);
    s = s.hull({x, x});
  }
  return s;
}

// The columns of whole UYVY pairs (lo even, hi odd) holding every pixel whose centre lies in
// `s`, clipped to the image; lo > hi when there is none.
struct PairColumns {
  int lo = 0, hi = -1;
};
inline PairColumns pair_columns(RowSpan s, int width) {
  if (s.empty() || s.hi < 0.5 || s.lo > width - 0.5) return {};
  // Pixel u has its centre inside when lo <= u + 0.5 <= hi.
  const int first = std::max(0, static_cast<int>(std::ceil(s.lo - 0.5)));
  const int last = std::min(width - 1, static_cast<int>(std::floor(s.hi - 0.5)));
  if (first > last) return {};
  return {first & ~1, std::min(width - 1, last | 1)};
}

}  // namespace sim
