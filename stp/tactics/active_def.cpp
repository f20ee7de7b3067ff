// The active_def tactic; see active_def.h.
#include "stp/tactics/active_def.h"

namespace stp::tactics {

ActiveDef::ActiveDef(std::optional<Coordinate> target, ActiveDefConfig config)
    : target_(target), config_(config), watch_(config.clear.kick_watch) {}

TacticOutput ActiveDef::run(const TacticContext& ctx) {
  const world::Belief& b = ctx.belief;
  const BallHandlingConfig& handling = config_.clear.handling;
  TacticOutput out;
  const world::OwnRobot* me = b.robot(ctx.robot_id);
  if (me == nullptr || !b.ball.valid) {
    out.debug.note = "no ball";
    return out;
  }
  Vec2 to = b.their_goal();
  double tolerance = config_.coordinate_tolerance_rad;
  if (target_) {
    to = target_->resolve(b);
  } else if (const auto aim = clear_aim(b, me->id, config_.clear, last_aim_)) {
    to = aim->target_m;
    tolerance = aim_tolerance(aim->width_rad, handling);
    last_aim_ = to;
  } else {
    last_aim_.reset();
  }
  out.debug.aim_m = to;
  if (!may_touch_ball(b.game)) {
    out.request = wait_off_ball(b, to, handling);
    out.debug.target_m = out.request.params.target_m;
    out.debug.note = "wait for restart";
    return out;
  }
  out.request.machine = skills::Machine::kMoveBall;
  skills::SkillParams& p = out.request.params;
  p.tactic = skills::TacticKind::kClear;
  p.target_m = to;
  p.kick = skills::KickMode::kKickIfWeCan;
  p.kick_speed_mps = handling.max_kick_mps;
  p.aim_tolerance_rad = tolerance;
  p.avoid_our_defense_area = true;
  p.avoid_their_defense_area = true;
  out.debug.target_m = behind_ball(b.ball.pos_m, to, handling.approach_m);
  out.debug.note = "active defense";
  if (watch_.update(b, *me, to, tolerance)) {
    out.status = TacticStatus::kSucceeded;
    out.debug.note = "cleared";
  }
  return out;
}

double ActiveDef::estimated_time_s(const TacticContext& ctx) const {
  const world::Belief& b = ctx.belief;
  const Vec2 aim = target_ ? target_->resolve(b) : (last_aim_ ? *last_aim_ : b.their_goal());
  return time_to_approach(b, ctx.robot_id, aim, config_.clear.handling);
}

}  // namespace stp::tactics
