// Kick; see kick.h.
#include "stp/skills/kick.h"

#include <algorithm>
#include <cmath>

#include "stp/skills/skill_geometry.h"

namespace stp::skills {

std::optional<Transition> kick_transition(const SkillContext& ctx) {
  const BallSensors& s = ctx.sensors;
  const SkillConfig& cfg = ctx.config;
  if (!s.ball_on_front) return Transition{Skill::kGotoBall, Cause::kBallNotOnFront};
  const bool move_ball = ctx.machine == Machine::kMoveBall;
  if (move_ball) {
    const double limit = cfg.aim_exit_factor * shot_tolerance(ctx.machine, ctx.params, cfg);
    if (ctx.params.kick == KickMode::kNoKick || std::abs(s.aim_error_rad) > limit)
      return Transition{Skill::kDriveToGoal, Cause::kAimLost};
  }
  if (ctx.time_in_skill_s > cfg.kick_timeout_s)
    return Transition{move_ball ? Skill::kDriveToGoal : Skill::kGotoBall, Cause::kTimeout};
  return std::nullopt;
}

nav::RobotCommand kick_command(const SkillContext& ctx) {
  const SkillConfig& cfg = ctx.config;
  nav::RobotCommand c = base_command(ctx);
  if (!ctx.sensors.ball_valid) return c;
  c.theta_rad = aim_heading(ctx, ctx.robot.theta_rad);
  c.mode = nav::CommandMode::kMove;
  c.target_m =
      ctx.sensors.ball_m - unit_vector(c.theta_rad) * (touch_distance(ctx) - cfg.kick_push_m);
  c.avoid_ball = false;
  c.ball_margin_m = 0.0;
  c.dribble = true;
  c.kick_speed_mps = std::clamp(ctx.params.kick_speed_mps, 0.0, cfg.kick_speed_max_mps);
  cap_speed(c, cfg.kick_approach_speed_mps);
  cap_omega(c, cfg.dribble_max_omega_radps);
  return c;
}

}  // namespace stp::skills
