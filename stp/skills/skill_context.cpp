// Helpers shared by the skills' command generation; see skill_context.h.
#include "stp/skills/skill_context.h"

#include <algorithm>
#include <cmath>

#include "stp/skills/skill_geometry.h"
#include "stp/skills/skill_machine.h"

namespace stp::skills {

nav::RobotCommand base_command(const SkillContext& ctx) {
  nav::RobotCommand c;
  c.mode = nav::CommandMode::kStop;
  c.target_m = ctx.robot.pos_m;
  c.theta_rad = ctx.robot.theta_rad;
  c.max_speed_mps = ctx.params.max_speed_mps;
  c.avoid_ball = ctx.params.avoid_ball;
  c.ball_margin_m = ctx.params.avoid_ball ? ctx.config.ball_avoid_margin_m : 0.0;
  c.avoid_our_defense_area = ctx.params.avoid_our_defense_area;
  c.avoid_their_defense_area = ctx.params.avoid_their_defense_area;
  c.ball_keep_out_m = ctx.params.ball_keep_out_m;
  return c;
}

double placement_hold_m(const SkillContext& ctx) {
  const world::RunState run = ctx.belief.game.run;
  const bool placing = run == world::RunState::kStopped || run == world::RunState::kRestartSetup;
  return placing ? ctx.config.placement_hold_m : 0.0;
}

void cap_speed(nav::RobotCommand& command, double cap_mps) {
  if (cap_mps <= 0.0) return;
  command.max_speed_mps =
      command.max_speed_mps > 0.0 ? std::min(command.max_speed_mps, cap_mps) : cap_mps;
}

void cap_omega(nav::RobotCommand& command, double cap_radps) {
  if (cap_radps <= 0.0) return;
  command.max_omega_radps =
      command.max_omega_radps > 0.0 ? std::min(command.max_omega_radps, cap_radps) : cap_radps;
}

double touch_distance(const SkillContext& ctx) {
  return ctx.config.front_distance_m + ctx.belief.ball_radius_m;
}

double aim_heading(const SkillContext& ctx, double fallback_rad) {
  const std::optional<Vec2>& aim = ctx.sensors.aim_target_m;
  if (!aim || (*aim - ctx.sensors.ball_m).norm() < 1e-6) return fallback_rad;
  return heading_of(*aim - ctx.sensors.ball_m);
}

std::optional<Transition> spin_if_pinned(const SkillContext& ctx) {
  if (!ctx.sensors.ball_pinned || ctx.time_in_skill_s < ctx.config.pinned_s) return std::nullopt;
  // In a corner the front's edge can only sweep the ball into the other wall: pulling it out
  // along the bisector (PullOffWall) or backing off are the ways out there.
  const Vec2 walls = wall_normal(ctx.belief.field, ctx.sensors.ball_m,
                                 ctx.belief.ball_radius_m + ctx.config.pinned_wall_gap_m);
  if (std::abs(walls.x) > 0.1 && std::abs(walls.y) > 0.1) return std::nullopt;
  if (!machine_has(ctx.machine, Skill::kSpinAtBall)) return std::nullopt;
  return Transition{Skill::kSpinAtBall,
                    ctx.sensors.ball_at_wall ? Cause::kSpinOffWall : Cause::kBallPinned};
}

}  // namespace stp::skills
