// SpinAtBall; see spin_at_ball.h.
#include "stp/skills/spin_at_ball.h"

#include "stp/skills/skill_geometry.h"

namespace stp::skills {

std::optional<Transition> spin_at_ball_transition(const SkillContext& ctx) {
  const SkillConfig& cfg = ctx.config;
  if (!ctx.sensors.ball_valid || (ctx.sensors.ball_m - ctx.entry.ball_m).norm() > cfg.spin_moved_m)
    return Transition{Skill::kGotoBall, Cause::kBallMoved};
  if (ctx.time_in_skill_s > cfg.spin_timeout_s)
    return Transition{Skill::kGotoBall, Cause::kTimeout};
  return std::nullopt;
}

RobotCommand spin_at_ball_command(const SkillContext& ctx) {
  const SkillEntry& e = ctx.entry;
  const Vec2 r = e.ball_m - e.robot_m;
  // Where the ball should go: the aim target, else off the wall, else toward the centre.
  const Vec2 off_wall = -wall_normal(ctx.belief.field, e.ball_m, 0.3);
  const Vec2 fallback = off_wall.norm() > 0.5 ? off_wall : normalized_or(-e.ball_m, Vec2{1, 0});
  const Vec2 n = e.aim_target_m ? normalized_or(*e.aim_target_m - e.ball_m, fallback) : fallback;
  RobotCommand c = base_command(ctx);
  c.mode = CommandMode::kVelocity;
  c.vx_mps = 0.0;
  c.vy_mps = 0.0;
  c.omega_radps = r.cross(n) >= 0.0 ? ctx.config.spin_omega_radps : -ctx.config.spin_omega_radps;
  return c;
}

}  // namespace stp::skills
