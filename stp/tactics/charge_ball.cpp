// The charge_ball tactic; see charge_ball.h.
#include "stp/tactics/charge_ball.h"

#include <cmath>

#include "sim/wire/angle.h"
#include "stp/tactics/tactic_geometry.h"

namespace stp::tactics {

ChargeBall::ChargeBall(ChargeBallConfig config) : config_(config), watch_(config.kick_watch) {}

TacticOutput ChargeBall::run(const TacticContext& ctx) {
  const world::Belief& b = ctx.belief;
  TacticOutput out;
  const world::OwnRobot* me = b.robot(ctx.robot_id);
  if (me == nullptr || !b.ball.valid) {
    out.debug.note = "no ball";
    return out;
  }
  const eval::Segment goal = their_goal_mouth(b);
  const Vec2 to = goal.midpoint();
  const Vec2 ball = b.ball.pos_m;
  out.debug.aim_m = to;
  if (!may_touch_ball(b.game)) {
    out.request = wait_off_ball(b, to, config_.handling);
    out.debug.target_m = out.request.params.target_m;
    out.debug.note = "wait for restart";
    return out;
  }
  const double span =
      std::abs(sim::wire::wrap_angle(heading_of(goal.b - ball) - heading_of(goal.a - ball)));
  const double tolerance = aim_tolerance(span, config_.handling);
  out.request.machine = skills::Machine::kMoveBall;
  skills::SkillParams& p = out.request.params;
  p.tactic = skills::TacticKind::kCharge;
  p.target_m = to;
  p.kick = skills::KickMode::kKickIfWeCan;
  p.kick_speed_mps = config_.handling.max_kick_mps;
  p.aim_tolerance_rad = tolerance;
  p.avoid_our_defense_area = true;
  p.avoid_their_defense_area = true;
  out.debug.target_m = ball;
  out.debug.note = "charge";
  if (watch_.update(b, *me, to, tolerance)) {
    out.status = TacticStatus::kSucceeded;
    out.debug.note = "kicked";
  }
  return out;
}

double ChargeBall::estimated_time_s(const TacticContext& ctx) const {
  return time_to_approach(ctx.belief, ctx.robot_id, ctx.belief.their_goal(), config_.handling);
}

TacticDeclaration ChargeBall::declaration() {
  return {.name = "charge_ball",
          .kinds = {},
          .required = 0,
          .defaults = {},
          .aliases = {},
          .make = make_plain<ChargeBall>};
}

}  // namespace stp::tactics
