// The dribble_to_position tactic; see dribble_to_position.h.
#include "stp/tactics/dribble_to_position.h"

#include <cmath>

#include "sim/wire/angle.h"

namespace stp::tactics {

DribbleToPosition::DribbleToPosition(Coordinate c, double theta_rad, DribbleToPositionConfig config)
    : c_(c), theta_rad_(theta_rad), config_(config) {}

Vec2 DribbleToPosition::target(const world::Belief& belief) const {
  return eval::legal_dribble_point(c_.resolve(belief), belief.field, config_.legal);
}

TacticOutput DribbleToPosition::run(const TacticContext& ctx) {
  TacticOutput out = decide(ctx);
  fail_on_loss(loss_, ctx.belief, out);
  return out;
}

TacticOutput DribbleToPosition::decide(const TacticContext& ctx) {
  const world::Belief& b = ctx.belief;
  const Vec2 to = target(b);
  const CarryRequest carry{.machine = skills::Machine::kDribbleToPoint,
                           .tactic = skills::TacticKind::kDribble,
                           .theta_rad = theta_rad_,
                           .to_is_aim = false,
                           .note = "dribble to position"};
  Carry c = carry_ball(b, ctx.robot_id, to, carry, config_.handling);
  const world::OwnRobot* me = c.robot;
  if (me != nullptr && ball_at_robot(b, *me, config_.handling) &&
      (b.ball.pos_m - to).norm() <= config_.arrived_m &&
      std::abs(sim::wire::wrap_angle(me->theta_rad - theta_rad_)) <=
          config_.heading_tolerance_rad) {
    c.output.status = TacticStatus::kSucceeded;
    c.output.debug.note = "there";
  }
  return c.output;
}

double DribbleToPosition::estimated_time_s(const TacticContext& ctx) const {
  return time_to_approach(ctx.belief, ctx.robot_id, target(ctx.belief), config_.handling);
}

TacticDeclaration DribbleToPosition::declaration() {
  return {.name = "dribble_to_position",
          .kinds = {ParamKind::kCoordinate, ParamKind::kAngle},
          .required = 1,
          .defaults = {0.0},
          .aliases = {},
          .make = make_from_coordinate_and_angle<DribbleToPosition>};
}

}  // namespace stp::tactics
