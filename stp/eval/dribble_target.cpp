// The dribble target evaluation (paper, section 4.3, Table 3 line 16); see dribble_target.h.
#include "stp/eval/dribble_target.h"

#include <algorithm>
#include <cmath>

namespace stp::eval {
namespace {

// Out of the defense area in front of the goal line at x = sign * length/2, grown by `grow`
// toward the field and to the sides: to whichever of its front or side edges is nearest. (The
// wall clamp has already kept the point in front of the goal line.)
Vec2 out_of_defense_area(Vec2 p, const sim::wire::FieldGeometry& field, int sign, double grow) {
  const double front = sign * (field.half_length() - field.defense_area_depth_m - grow);
  const double half_w = field.defense_area_width_m / 2 + grow;
  const bool inside_x = sign > 0 ? p.x > front : p.x < front;
  if (!inside_x || std::abs(p.y) >= half_w) return p;
  const double to_front = std::abs(p.x - front);
  const double to_side = half_w - std::abs(p.y);
  if (to_front <= to_side) return {front, p.y};
  return {p.x, p.y >= 0.0 ? half_w : -half_w};
}

}  // namespace

Vec2 legal_dribble_point(Vec2 p, const sim::wire::FieldGeometry& field,
                         const DribbleTargetConfig& config) {
  const double x = field.half_length() - config.wall_margin_m;
  const double y = field.half_width() - config.wall_margin_m;
  p.x = std::clamp(p.x, -x, x);
  p.y = std::clamp(p.y, -y, y);
  p = out_of_defense_area(p, field, +1, config.defense_margin_m);
  p = out_of_defense_area(p, field, -1, config.defense_margin_m);
  return p;
}

double dribble_value(Vec2 p, const DribbleScene& scene, const DribbleTargetConfig& config) {
  const std::optional<AimResult> shot = aim(p, scene.goal, scene.obstacles, config.aim);
  double value = shot ? shot->width_rad : 0.0;
  value -= config.distance_weight_per_m * (p - scene.ball).norm();
  if (config.opponent_radius_m > 0.0) {
    for (const Vec2& o : scene.opponents) {
      const double closeness = 1.0 - (p - o).norm() / config.opponent_radius_m;
      if (closeness > 0.0) value -= config.opponent_weight_rad * closeness;
    }
  }
  return value;
}

std::optional<SampledTarget> dribble_target(const DribbleScene& scene, const Region& region,
                                            const DribbleTargetConfig& config,
                                            sim::wire::RandomStream& rng,
                                            std::optional<Vec2> previous_target_m) {
  const Objective objective = [&](Vec2 p) {
    return dribble_value(legal_dribble_point(p, scene.field, config), scene, config);
  };
  std::optional<SampledTarget> s =
      sample_target(region, objective, config.sampling, rng, previous_target_m);
  if (s) s->target_m = legal_dribble_point(s->target_m, scene.field, config);
  return s;
}

}  // namespace stp::eval
