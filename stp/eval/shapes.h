// The plain geometric inputs of the evaluation module (paper, section 4.3): segments (a goal
// mouth, a reception segment, a defense line), circular obstacles (robots, already inflated
// by whatever margin the caller wants, e.g. the ball's radius for a shot) and a ball state
// with its tracker uncertainty. Evaluations take these values rather than the whole belief so
// that every one of them can be tested on a hand-drawn geometry (STYLE.md item 6).
#pragma once

#include "sim/wire/vec2.h"
#include "stp/tracking/tracked_world.h"

namespace stp::eval {

using sim::wire::Vec2;

struct Segment {
  Vec2 a;
  Vec2 b;
  bool operator==(const Segment&) const = default;
  Vec2 midpoint() const { return (a + b) * 0.5; }
  double length() const { return (b - a).norm(); }
};

struct Circle {
  Vec2 centre_m;
  double radius_m = 0.0;
  bool operator==(const Circle&) const = default;
};

// Where the ball is, how it moves, and how sure the tracker is of both (world or team frame,
// whichever the caller's other inputs use).
struct BallState {
  Vec2 pos_m;
  Vec2 vel_mps;
  tracking::Cov2 pos_cov_m2;
  tracking::Cov2 vel_cov_m2ps2;
  bool operator==(const BallState&) const = default;
};

inline BallState ball_state_of(const tracking::BallBelief& b) {
  return {b.pos_m, b.vel_mps, b.pos_cov_m2, b.vel_cov_m2ps2};
}

// u^T C u: the variance of a 2-D estimate along the unit direction u.
inline double variance_along(const tracking::Cov2& c, Vec2 u) {
  return c.xx * u.x * u.x + 2.0 * c.xy * u.x * u.y + c.yy * u.y * u.y;
}

// The point of segment s nearest to p.
inline Vec2 closest_point(const Segment& s, Vec2 p) {
  const Vec2 d = s.b - s.a;
  const double len2 = d.squared_norm();
  if (len2 <= 0.0) return s.a;
  double t = (p - s.a).dot(d) / len2;
  t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
  return s.a + d * t;
}

}  // namespace stp::eval
