// The ball's predicted crossing of a line and its uncertainty (paper, section 4.3); see
// ball_crossing.h for the model.
#include "stp/eval/ball_crossing.h"

#include <algorithm>
#include <cmath>

namespace stp::eval {
namespace {

double distance_to_segment(Vec2 p, const Segment& s) {
  return (p - closest_point(s, p)).norm();
}

// Time to travel `distance` from `speed` at constant deceleration; nullopt if it stops first.
std::optional<double> travel_time(double distance, double speed, double decel) {
  if (decel <= 0.0) return distance / speed;
  const double disc = speed * speed - 2.0 * decel * distance;
  if (disc < 0.0) return std::nullopt;
  // (v - sqrt(v^2 - 2 a D)) / a, written to keep precision when a D << v^2.
  return 2.0 * distance / (speed + std::sqrt(disc));
}

}  // namespace

std::optional<BallCrossing> predict_crossing(const Segment& line, const BallState& ball,
                                             std::span<const Circle> obstacles,
                                             const CrossingConfig& config) {
  const Vec2 e = line.b - line.a;
  const double len = e.norm();
  if (len <= 0.0) return std::nullopt;
  const Vec2 u = e / len;
  Vec2 n{-u.y, u.x};
  double gap = n.dot(ball.pos_m - line.a);
  if (gap < 0.0) {
    n = -n;
    gap = -gap;
  }
  const double toward = -n.dot(ball.vel_mps);
  if (toward < config.min_speed_toward_mps) return std::nullopt;
  const double speed = ball.vel_mps.norm();
  const double path = gap * speed / toward;
  const std::optional<double> t = travel_time(path, speed, config.ball_decel_mps2);
  if (!t) return std::nullopt;

  BallCrossing c;
  c.point_m = ball.pos_m + ball.vel_mps * (path / speed);
  c.along_m = u.dot(c.point_m - line.a);
  c.time_s = *t;
  const double q = config.velocity_noise_std_mps * config.velocity_noise_std_mps;
  c.variance_m2 = variance_along(ball.pos_cov_m2, u) +
                  c.time_s * c.time_s * (variance_along(ball.vel_cov_m2ps2, u) + q);
  const Segment travelled{ball.pos_m, c.point_m};
  for (const Circle& o : obstacles) {
    if (distance_to_segment(o.centre_m, travelled) < o.radius_m) {
      ++c.obstacles_in_path;
      c.variance_m2 *= config.obstacle_variance_gain;
    }
  }
  return c;
}

std::optional<LineGaussian> crossing_gaussian(const Segment& line, const BallState& ball,
                                              std::span<const Circle> obstacles,
                                              const CrossingConfig& config) {
  const std::optional<BallCrossing> c = predict_crossing(line, ball, obstacles, config);
  if (!c) return std::nullopt;
  const double len = line.length();
  const double mean = std::clamp(c->along_m, 0.0, len);
  const double excess = std::abs(c->along_m - mean);
  double variance = c->variance_m2;
  if (excess > 0.0) {
    if (variance <= 0.0) return std::nullopt;
    variance *= std::exp(excess * excess / variance);
    if (!std::isfinite(variance)) return std::nullopt;
  }
  return LineGaussian{mean, variance};
}

}  // namespace stp::eval
