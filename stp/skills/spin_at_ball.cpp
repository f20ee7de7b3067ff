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

double spin_direction(const SkillContext& ctx) {
  const SkillEntry& e = ctx.entry;
  const Vec2 r = e.ball_m - e.robot_m;
  // Where the ball should go: the aim target, else off the wall, else toward the centre.
  const Vec2 off_wall = -wall_normal(ctx.belief.field, e.ball_m, 0.3);
  const Vec2 fallback = off_wall.norm() > 0.5 ? off_wall : normalized_or(-e.ball_m, Vec2{1, 0});
  const Vec2 n = e.aim_target_m ? normalized_or(*e.aim_target_m - e.ball_m, fallback) : fallback;
  return r.cross(n) >= 0.0 ? 1.0 : -1.0;
}

nav::RobotCommand spin_at_ball_command(const SkillContext& ctx) {
  nav::RobotCommand c = base_command(ctx);
  c.mode = nav::CommandMode::kVelocity;
  c.omega_radps = spin_direction(ctx) * ctx.config.spin_omega_radps;
  // Press toward the ball, in the robot's frame as it will be halfway through the control
  // period (it turns by omega * dt meanwhile).
  const Vec2 ball = ctx.sensors.ball_valid ? ctx.sensors.ball_m : ctx.entry.ball_m;
  const Vec2 to_ball = normalized_or(ball - ctx.robot.pos_m, unit_vector(ctx.robot.theta_rad));
  const double mid_theta = ctx.robot.theta_rad + 0.5 * c.omega_radps * ctx.belief.dt_s;
  const Vec2 v = to_ball.rotated(-mid_theta) * ctx.config.spin_press_mps;
  c.vx_mps = v.x;
  c.vy_mps = v.y;
  return c;
}

}  // namespace stp::skills
