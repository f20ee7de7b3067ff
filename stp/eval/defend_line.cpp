// Line defense by the product of a static-kick and an interception Gaussian (paper, section
// 4.3); see defend_line.h for the geometry and its sources.
#include "stp/eval/defend_line.h"

#include <algorithm>
#include <cmath>

namespace stp::eval {
namespace {

// Unit normal of the segment pointing to p's side (the left normal when p is on the line).
Vec2 normal_toward(const Segment& s, Vec2 p) {
  const Vec2 u = (s.b - s.a) / s.length();
  const Vec2 n{-u.y, u.x};
  return n.dot(p - s.a) < 0.0 ? -n : n;
}

// The part of `defended` that shots from `ball` can reach past the obstacles: its largest open
// interval, or the whole segment when there are no obstacles or nothing is open (then any
// shot is blocked already and the whole goal is the honest fallback).
Segment shot_targets(const Segment& defended, Vec2 ball, std::span<const Circle> obstacles,
                     const AimConfig& config) {
  if (obstacles.empty()) return defended;
  const std::optional<AimResult> open = aim(ball, defended, obstacles, config);
  if (!open) return defended;
  const auto meet = [&](double direction) {
    const Vec2 d{std::cos(direction), std::sin(direction)};
    const Vec2 e = defended.b - defended.a;
    const double s = std::clamp((ball - defended.a).cross(d) / e.cross(d), 0.0, 1.0);
    return defended.a + e * s;
  };
  return {meet(open->interval.lo_rad), meet(open->interval.hi_rad)};
}

// The static-kick Gaussian along `line` (p1 to p2) for a ball at `ball`.
LineGaussian static_kick(const Segment& line, Vec2 ball, const LineDefenseConfig& config) {
  const double y = line.length();
  if (y <= 0.0) return {0.0, 0.0};
  const Vec2 u = (line.b - line.a) / y;
  const auto inset = [&](Vec2 p) {
    const Vec2 shot = ball - p;
    const double sine = std::abs(u.cross(shot / shot.norm()));
    return sine > 0.0 ? std::min(config.robot_radius_m / sine, y / 2) : y / 2;
  };
  const double o1 = inset(line.a), o2 = inset(line.b);
  const Vec2 q1 = line.a + u * o1, q2 = line.b - u * o2;
  const double width = std::max(0.0, y - o1 - o2);
  const double d1 = (ball - q1).norm(), d2 = (ball - q2).norm();
  const double along = o1 + (d1 + d2 > 0.0 ? width * d1 / (d1 + d2) : 0.0);
  const double sigma = config.static_sigma_fraction * width;
  return {along, sigma * sigma};
}

}  // namespace

std::optional<LineDefense> defend_line(const Segment& defended, double distance_m,
                                       const BallState& ball, std::span<const Circle> obstacles,
                                       const LineDefenseConfig& config) {
  if (defended.length() <= 0.0) return std::nullopt;
  const double dist = std::max(0.0, distance_m);
  const Vec2 n = normal_toward(defended, ball.pos_m);
  double height = n.dot(ball.pos_m - defended.a);
  Vec2 shooter = ball.pos_m;
  const double min_height = dist + config.ball_radius_m;
  if (height < min_height) {
    shooter += n * (min_height - height);
    height = min_height;
  }

  // Shots from the (virtual) ball to each end cross the defense line at this fraction of the
  // way from the ball to the segment.
  const Segment targets = shot_targets(defended, shooter, obstacles, config.aim);
  const double k = (height - dist) / height;
  LineDefense d;
  d.line = {shooter + (targets.a - shooter) * k, shooter + (targets.b - shooter) * k};

  const LineGaussian stat = static_kick(d.line, shooter, config);
  std::optional<LineGaussian> intercept;
  if (d.line.length() > 0.0) {
    intercept = crossing_gaussian(d.line, ball, obstacles, config.crossing);
  }
  d.blend = blend(stat, intercept);
  const double len = d.line.length();
  const double along = std::clamp(d.blend.blended.mean_m, 0.0, len);
  d.target_m = len > 0.0 ? d.line.a + (d.line.b - d.line.a) * (along / len) : d.line.a;
  return d;
}

double defense_distance(const Segment& defended, Vec2 ball_m, double min_m, double max_m,
                        double ball_clearance_m) {
  if (defended.length() <= 0.0) return min_m;
  const Vec2 n = normal_toward(defended, ball_m);
  const Vec2 from_centre = ball_m - defended.midpoint();
  const double r = from_centre.norm();
  const double cosine = r > 0.0 ? std::abs(n.dot(from_centre)) / r : 1.0;
  const double height = std::abs(n.dot(ball_m - defended.a));
  double dist = min_m + cosine * (max_m - min_m);
  dist = std::min(dist, height - ball_clearance_m);
  return std::clamp(dist, min_m, max_m);
}

}  // namespace stp::eval
