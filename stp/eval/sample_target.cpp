// Sample-based target positions with the alpha-deviation hysteresis (paper, section 4.3).
#include "stp/eval/sample_target.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace stp::eval {

Vec2 sample_point(const Region& region, sim::wire::RandomStream& rng) {
  if (const auto* r = std::get_if<RectRegion>(&region)) {
    const Vec2 e = r->axis.b - r->axis.a;
    const double len = e.norm();
    const Vec2 across = len > 0.0 ? Vec2{-e.y, e.x} / len : Vec2{0.0, 1.0};
    const double s = rng.uniform(), t = rng.uniform(-0.5, 0.5);
    return r->axis.a + e * s + across * (t * r->width_m);
  }
  const Circle& c = std::get<CircleRegion>(region).disc;
  // Radius as the square root of a uniform draw, so that the density is uniform by area.
  const double rho = c.radius_m * std::sqrt(rng.uniform());
  const double phi = 2.0 * std::numbers::pi * rng.uniform();
  return c.centre_m + Vec2{rho * std::cos(phi), rho * std::sin(phi)};
}

std::optional<SampledTarget> sample_target(const Region& region, const Objective& objective,
                                           const SampleConfig& config, sim::wire::RandomStream& rng,
                                           std::optional<Vec2> previous_target_m) {
  std::optional<SampledTarget> best;
  double sum = 0.0, sum2 = 0.0;
  for (int i = 0; i < config.samples; ++i) {
    const Vec2 p = sample_point(region, rng);
    const double v = objective(p);
    sum += v;
    sum2 += v * v;
    if (!best || v > best->value) best = SampledTarget{p, v, v, 0.0, false};
  }
  if (!best) {
    if (!previous_target_m) return std::nullopt;
    const double v = objective(*previous_target_m);
    return SampledTarget{*previous_target_m, v, v, 0.0, true};
  }
  const double n = config.samples;
  best->value_std = std::sqrt(std::max(0.0, sum2 / n - (sum / n) * (sum / n)));
  if (previous_target_m) {
    const double v = objective(*previous_target_m);
    if (v >= best->best_value - config.alpha * best->value_std) {
      return SampledTarget{*previous_target_m, v, best->best_value, best->value_std, true};
    }
  }
  return best;
}

double receive_pass_value(Vec2 point, Vec2 ball, const Segment& goal,
                          std::span<const Circle> obstacles, double reception_half_width_m,
                          double penalty_per_m) {
  const std::optional<AimResult> shot = aim(point, goal, obstacles);
  const double shot_open = shot ? shot->width_rad / shot->span_rad : 0.0;
  const Vec2 pass = point - ball;
  const double len = pass.norm();
  if (len <= 0.0) return 0.0;
  const Vec2 across = Vec2{-pass.y, pass.x} * (reception_half_width_m / len);
  const Segment reception{point + across, point - across};
  double lane_open = 0.0;
  for (const AngleInterval& i : open_intervals(ball, reception, obstacles)) {
    lane_open += i.width_rad();
  }
  const double span = 2.0 * std::atan(reception_half_width_m / len);
  return shot_open * (lane_open / span) - penalty_per_m * len;
}

}  // namespace stp::eval
