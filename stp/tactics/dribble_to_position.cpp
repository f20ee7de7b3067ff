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
  const world::Belief& b = ctx.belief;
  TacticOutput out;
  const world::OwnRobot* me = b.robot(ctx.robot_id);
  if (me == nullptr || !b.ball.valid) {
    out.debug.note = "no ball";
    return out;
  }
  const Vec2 to = target(b);
  out.debug.target_m = to;
  if (!may_touch_ball(b.game)) {
    out.request = wait_off_ball(b, to, config_.handling);
    out.debug.target_m = out.request.params.target_m;
    out.debug.note = "wait for restart";
    return out;
  }
  out.request.machine = skills::Machine::kDribbleToPoint;
  skills::SkillParams& p = out.request.params;
  p.tactic = skills::TacticKind::kDribble;
  p.target_m = to;
  p.theta_rad = theta_rad_;
  p.kick = skills::KickMode::kNoKick;
  p.avoid_our_defense_area = true;
  p.avoid_their_defense_area = true;
  out.debug.note = "dribble to position";
  if (ball_at_robot(b, *me, config_.handling) && (b.ball.pos_m - to).norm() <= config_.arrived_m &&
      std::abs(sim::wire::wrap_angle(me->theta_rad - theta_rad_)) <=
          config_.heading_tolerance_rad) {
    out.status = TacticStatus::kSucceeded;
    out.debug.note = "there";
  }
  return out;
}

double DribbleToPosition::estimated_time_s(const TacticContext& ctx) const {
  return time_to_approach(ctx.belief, ctx.robot_id, target(ctx.belief), config_.handling);
}

}  // namespace stp::tactics
