// BumpToGoal; see bump_to_goal.h.
#include "stp/skills/bump_to_goal.h"

#include "stp/skills/ball_approach.h"
#include "stp/skills/skill_geometry.h"

namespace stp::skills {

std::optional<Transition> bump_to_goal_transition(const SkillContext& ctx) {
  const BallSensors& s = ctx.sensors;
  const SkillConfig& cfg = ctx.config;
  if (s.can_kick && s.shot_is_good) return Transition{Skill::kKick, Cause::kCanKick};
  if (!s.ball_valid) return Transition{Skill::kGotoBall, Cause::kBallAwayFromMe};
  if (ctx.params.kick == KickMode::kNoKick) return Transition{Skill::kGotoBall, Cause::kAimLost};
  if (ctx.params.tactic != TacticKind::kCharge && s.aim_target_m &&
      (*s.aim_target_m - s.ball_m).norm() > cfg.bump_exit_m)
    return Transition{Skill::kGotoBall, Cause::kTargetTooFar};
  if (ball_approach(ctx).cone_angle_rad > cfg.bump_exit_cone_rad)
    return Transition{Skill::kGotoBall, Cause::kBallTooFarToSide};
  if (s.ball_front_gap_m > cfg.bump_lose_m)
    return Transition{Skill::kGotoBall, Cause::kBallAwayFromMe};
  return std::nullopt;
}

nav::RobotCommand bump_to_goal_command(const SkillContext& ctx) {
  const SkillConfig& cfg = ctx.config;
  nav::RobotCommand c = base_command(ctx);
  if (!ctx.sensors.ball_valid) return c;
  const BallApproach a = ball_approach(ctx);
  c.mode = nav::CommandMode::kMove;
  c.theta_rad = heading_of(a.dir);
  c.target_m = a.ball_m + a.dir * cfg.bump_through_m;
  c.avoid_ball = false;
  c.ball_margin_m = 0.0;
  cap_speed(c, cfg.bump_speed_mps);
  return c;
}

}  // namespace stp::skills
