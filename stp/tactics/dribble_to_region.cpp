// The dribble_to_region tactic; see dribble_to_region.h.
#include "stp/tactics/dribble_to_region.h"

#include <algorithm>
#include <vector>

#include "stp/eval/aim.h"
#include "stp/eval/shapes.h"
#include "stp/tactics/tactic_geometry.h"

namespace stp::tactics {
double dribble_region_value(Vec2 p, const world::Belief& b, int robot_id,
                            const DribbleToRegionConfig& config) {
  const std::vector<eval::Circle> obstacles = kick_obstacles(b, robot_id);
  const std::optional<eval::AimResult> shot = eval::aim(p, their_goal_mouth(b), obstacles);
  double value = config.open_weight * (shot ? shot->width_rad : 0.0);
  double clear = config.space_m;
  for (const world::Opponent& o : b.opponents) {
    clear = std::min(clear, (o.pos_m - p).norm());
    if (config.lane_m > 0.0) {
      const double near =
          1.0 - (o.pos_m - eval::closest_point({b.ball.pos_m, p}, o.pos_m)).norm() / config.lane_m;
      if (near > 0.0) value -= config.lane_weight * near;
    }
  }
  if (config.space_m > 0.0) value += config.space_weight * std::min(1.0, clear / config.space_m);
  value -= config.distance_weight_per_m * (p - b.ball.pos_m).norm();
  return value;
}

Vec2 dribble_region_target(const world::Belief& b, int robot_id, const eval::Region& region,
                           Vec2 centre, const DribbleToRegionConfig& config,
                           sim::wire::RandomStream& rng, std::optional<Vec2> previous) {
  const auto legal = [&](Vec2 p) { return eval::legal_dribble_point(p, b.field, config.legal); };
  const eval::Objective objective = [&](Vec2 p) {
    return dribble_region_value(legal(p), b, robot_id, config);
  };
  const std::optional<eval::SampledTarget> s =
      eval::sample_target(region, objective, config.sampling, rng, previous);
  return s ? s->target_m : centre;
}

DribbleToRegion::DribbleToRegion(Region region, DribbleToRegionConfig config)
    : region_(region), config_(config) {}

TacticOutput DribbleToRegion::run(const TacticContext& ctx) {
  TacticOutput out = decide(ctx);
  fail_on_loss(loss_, ctx.belief, out);
  return out;
}

TacticOutput DribbleToRegion::decide(const TacticContext& ctx) {
  const world::Belief& b = ctx.belief;
  const eval::Region region = region_.resolve(b);
  const Vec2 centre = eval::legal_dribble_point(region_.centre(b), b.field, config_.legal);
  Vec2 to = centre;
  // The evaluation needs the ball and the robot; without them carry_ball answers alone. The
  // previous point is kept raw (in the region) so that alpha compares like with like.
  if (b.ball.valid && b.robot(ctx.robot_id) != nullptr && may_touch_ball(b.game)) {
    last_target_ = dribble_region_target(b, ctx.robot_id, region, region_.centre(b), config_,
                                         ctx.decisions, last_target_);
  }
  if (last_target_) to = eval::legal_dribble_point(*last_target_, b.field, config_.legal);
  // Arriving turned toward their goal, ready for the play's next tactic (usually a shot).
  const CarryRequest carry{.machine = skills::Machine::kDribbleToPoint,
                           .tactic = skills::TacticKind::kDribble,
                           .theta_rad = heading_of(b.their_goal() - to),
                           .to_is_aim = false,
                           .note = "dribble to region"};
  Carry c = carry_ball(b, ctx.robot_id, to, carry, config_.handling);
  if (c.robot != nullptr && ball_at_robot(b, *c.robot, config_.handling) &&
      (region_contains(region, b.ball.pos_m) || (b.ball.pos_m - to).norm() <= config_.arrived_m)) {
    c.output.status = TacticStatus::kSucceeded;
    c.output.debug.note = "in region";
  }
  return c.output;
}

double DribbleToRegion::estimated_time_s(const TacticContext& ctx) const {
  const world::Belief& b = ctx.belief;
  const Vec2 to = eval::legal_dribble_point(last_target_ ? *last_target_ : region_.centre(b),
                                            b.field, config_.legal);
  return time_to_approach(b, ctx.robot_id, to, config_.handling);
}

TacticDeclaration DribbleToRegion::declaration() {
  return {.name = "dribble_to_region",
          .kinds = {ParamKind::kRegion},
          .required = 1,
          .defaults = {},
          .aliases = {},
          .make = make_from_region<DribbleToRegion>};
}

}  // namespace stp::tactics
