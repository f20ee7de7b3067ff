// The steal tactic; see steal.h.
#include "stp/tactics/steal.h"

namespace stp::tactics {

Steal::Steal(std::optional<Coordinate> target, StealConfig config)
    : target_(target), config_(config) {}

Vec2 Steal::target(const world::Belief& belief) const {
  return target_ ? target_->resolve(belief) : belief.their_goal();
}

TacticOutput Steal::run(const TacticContext& ctx) {
  const world::Belief& b = ctx.belief;
  TacticOutput out;
  const world::OwnRobot* me = b.robot(ctx.robot_id);
  if (me == nullptr || !b.ball.valid) {
    out.debug.note = "no ball";
    return out;
  }
  const Vec2 to = target(b);
  out.debug.aim_m = to;
  if (!may_touch_ball(b.game)) {
    out.request = wait_off_ball(b, to, config_.handling);
    out.debug.target_m = out.request.params.target_m;
    out.debug.note = "wait for restart";
    return out;
  }
  out.request.machine = skills::Machine::kMoveBall;
  skills::SkillParams& p = out.request.params;
  p.tactic = skills::TacticKind::kSteal;
  p.target_m = to;
  p.kick = skills::KickMode::kNoKick;
  p.avoid_our_defense_area = true;
  p.avoid_their_defense_area = true;
  out.debug.target_m = b.ball.pos_m;
  out.debug.note = "steal";

  bool opponent_on_ball = false;
  for (const world::Opponent& o : b.opponents) {
    if ((o.pos_m - b.ball.pos_m).norm() <= config_.opponent_clear_m) opponent_on_ball = true;
  }
  if (!opponent_on_ball && ball_at_robot(b, *me, config_.handling)) {
    out.status = TacticStatus::kSucceeded;
    out.debug.note = "stolen";
  }
  return out;
}

double Steal::estimated_time_s(const TacticContext& ctx) const {
  return time_to_approach(ctx.belief, ctx.robot_id, target(ctx.belief), config_.handling);
}

}  // namespace stp::tactics
