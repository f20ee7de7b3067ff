// The spin_to_region tactic; see spin_to_region.h.
#include "stp/tactics/spin_to_region.h"

#include <algorithm>
#include <cmath>
#include <variant>

#include "stp/eval/shapes.h"

namespace stp::tactics {
namespace {

// Half the region's largest extent: how far from its centre the ball may still be in it.
double half_extent(const eval::Region& region) {
  if (const auto* r = std::get_if<eval::RectRegion>(&region)) {
    return std::max(r->axis.length(), r->width_m) / 2;
  }
  return std::get<eval::CircleRegion>(region).disc.radius_m;
}

}  // namespace

double spin_region_value(Vec2 p, const world::Belief& b, int robot_id,
                         const SpinToRegionConfig& config) {
  double own = 1e9, opp = 1e9;
  for (const world::OwnRobot& r : b.own) {
    if (r.id != robot_id) own = std::min(own, (r.pos_m - p).norm());
  }
  double value = 0.0;
  for (const world::Opponent& o : b.opponents) {
    opp = std::min(opp, (o.pos_m - p).norm());
    if (config.lane_m > 0.0) {
      const double near =
          1.0 - (o.pos_m - eval::closest_point({b.ball.pos_m, p}, o.pos_m)).norm() / config.lane_m;
      if (near > 0.0) value -= config.lane_weight * near;
    }
  }
  // Without anyone on a side, its distance is the field's length: nobody gets there soon.
  const double far = b.field.length_m;
  own = std::min(own, far);
  opp = std::min(opp, far);
  if (config.race_m > 0.0)
    value += config.race_weight * std::clamp((opp - own) / config.race_m, -1.0, 1.0);
  if (far > 0.0) value += config.progress_weight * (p.x - b.ball.pos_m.x) / far;
  value -= config.distance_weight_per_m * (p - b.ball.pos_m).norm();
  return value;
}

SpinToRegion::SpinToRegion(Region region, SpinToRegionConfig config)
    : region_(region), config_(config), watch_(config.kick_watch) {}

Vec2 SpinToRegion::target(const world::Belief& belief) const {
  return eval::legal_dribble_point(last_target_ ? *last_target_ : region_.centre(belief),
                                   belief.field, config_.legal);
}

TacticOutput SpinToRegion::run(const TacticContext& ctx) {
  TacticOutput out = decide(ctx);
  fail_on_loss(loss_, ctx.belief, out);
  return out;
}

TacticOutput SpinToRegion::decide(const TacticContext& ctx) {
  const world::Belief& b = ctx.belief;
  if (b.ball.valid && b.robot(ctx.robot_id) != nullptr && may_touch_ball(b.game)) {
    const eval::Objective objective = [&](Vec2 p) {
      return spin_region_value(eval::legal_dribble_point(p, b.field, config_.legal), b,
                               ctx.robot_id, config_);
    };
    if (const auto s = eval::sample_target(region_.resolve(b), objective, config_.sampling,
                                           ctx.decisions, last_target_)) {
      last_target_ = s->target_m;
    }
  }
  const Vec2 to = target(b);
  // MoveBall holds SpinAtBall; the ball's heading comes from the spin, not from theta.
  const CarryRequest carry{.machine = skills::Machine::kMoveBall,
                           .tactic = skills::TacticKind::kSpin,
                           .theta_rad = 0.0,
                           .to_is_aim = true,
                           .note = "spin to region"};
  Carry c = carry_ball(b, ctx.robot_id, to, carry, config_.handling);
  if (c.robot == nullptr) return c.output;
  TacticOutput& out = c.output;

  const eval::Region region = region_.resolve(b);
  const double distance = (to - b.ball.pos_m).norm();
  const double tolerance =
      std::max(config_.min_tolerance_rad, distance > 0.0 ? std::atan(half_extent(region) / distance)
                                                         : config_.min_tolerance_rad);
  const bool spun = watch_.update(b, *c.robot, to, tolerance);
  if (spun || region_contains(region, b.ball.pos_m)) {
    out.status = TacticStatus::kSucceeded;
    out.debug.note = spun ? "spun" : "in region";
  }
  return out;
}

double SpinToRegion::estimated_time_s(const TacticContext& ctx) const {
  return time_to_approach(ctx.belief, ctx.robot_id, target(ctx.belief), config_.handling);
}

TacticDeclaration SpinToRegion::declaration() {
  return {.name = "spin_to_region",
          .kinds = {ParamKind::kRegion},
          .required = 1,
          .defaults = {},
          .aliases = {},
          .make = make_from_region<SpinToRegion>};
}

}  // namespace stp::tactics
