// The clear tactic; see clear.h.
#include "stp/tactics/clear.h"

namespace stp::tactics {

eval::Segment clear_line(const world::Belief& belief, const ClearConfig& config) {
  const double x = belief.field.half_length();
  const double y = belief.field.half_width() - config.line_margin_m;
  return {{x, -y}, {x, y}};
}

std::optional<eval::AimResult> clear_aim(const world::Belief& belief, int robot_id,
                                         const ClearConfig& config,
                                         std::optional<Vec2> previous_target_m) {
  if (!belief.ball.valid) return std::nullopt;
  return eval::aim(belief.ball.pos_m, clear_line(belief, config), kick_obstacles(belief, robot_id),
                   config.aim, previous_target_m);
}

Clear::Clear(ClearConfig config) : config_(config), watch_(config.kick_watch) {}

TacticOutput Clear::run(const TacticContext& ctx) {
  const world::Belief& b = ctx.belief;
  TacticOutput out;
  const world::OwnRobot* me = b.robot(ctx.robot_id);
  if (me == nullptr || !b.ball.valid) {
    out.debug.note = "no ball";
    return out;
  }
  const std::optional<eval::AimResult> aim = clear_aim(b, me->id, config_, last_aim_);
  const Vec2 to = aim ? aim->target_m : b.their_goal();
  last_aim_ = aim ? std::optional<Vec2>(to) : std::nullopt;
  out.debug.aim_m = to;
  if (!may_touch_ball(b.game)) {
    out.request = wait_off_ball(b, to, config_.handling);
    out.debug.target_m = out.request.params.target_m;
    out.debug.note = "wait for restart";
    return out;
  }
  out.request.machine = skills::Machine::kMoveBall;
  skills::SkillParams& p = out.request.params;
  p.tactic = skills::TacticKind::kClear;
  p.target_m = to;
  p.kick = skills::KickMode::kKickAnywhere;
  p.kick_speed_mps = config_.handling.max_kick_mps;
  p.aim_tolerance_rad =
      aim ? aim_tolerance(aim->width_rad, config_.handling) : config_.success_tolerance_rad;
  p.avoid_our_defense_area = true;
  p.avoid_their_defense_area = true;
  out.debug.target_m = behind_ball(b.ball.pos_m, to, config_.handling.approach_m);
  out.debug.note = aim ? "clear" : "clear blind";
  if (watch_.update(b, *me, to, config_.success_tolerance_rad)) {
    out.status = TacticStatus::kSucceeded;
    out.debug.note = "cleared";
  }
  return out;
}

double Clear::estimated_time_s(const TacticContext& ctx) const {
  const Vec2 aim = last_aim_ ? *last_aim_ : ctx.belief.their_goal();
  return time_to_approach(ctx.belief, ctx.robot_id, aim, config_.handling);
}

TacticDeclaration Clear::declaration() {
  return {.name = "clear",
          .kinds = {},
          .required = 0,
          .defaults = {},
          .aliases = {},
          .make = make_plain<Clear>};
}

}  // namespace stp::tactics
