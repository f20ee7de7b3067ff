// DriveToGoal; see drive_to_goal.h.
#include "stp/skills/drive_to_goal.h"

#include <algorithm>
#include <cmath>

#include "sim/wire/angle.h"
#include "stp/skills/skill_geometry.h"

namespace stp::skills {

std::optional<Cause> ball_slipped(const SkillContext& ctx) {
  const BallSensors& s = ctx.sensors;
  if (!s.ball_on_front && s.ball_is_visible) return Cause::kBallTooFarToSide;
  if (s.ball_on_front && !s.ball_held && std::abs(s.ball_local_m.y) > ctx.config.drive_exit_side_m)
    return Cause::kBallTooFarToSide;
  if (!s.ball_on_front && s.ball_lost) return Cause::kBallLost;
  return std::nullopt;
}

std::optional<Transition> drive_to_goal_transition(const SkillContext& ctx) {
  const BallSensors& s = ctx.sensors;
  const SkillConfig& cfg = ctx.config;
  const bool retrying = ctx.entry.from == Skill::kKick && ctx.entry.cause == Cause::kTimeout &&
                        ctx.time_in_skill_s < cfg.kick_retry_s;
  if (ctx.machine == Machine::kMoveBall && s.ball_on_front && s.can_kick && s.shot_is_good &&
      !retrying)
    return Transition{Skill::kKick, Cause::kCanKick};
  if (const std::optional<Cause> slip = ball_slipped(ctx))
    return Transition{Skill::kGotoBall, *slip};
  if (ctx.machine == Machine::kMoveBall && s.robot_distance_from_wall_m < cfg.spin_wall_m &&
      s.robot_stuck && ctx.time_in_skill_s >= cfg.stuck_s)
    return Transition{Skill::kSpinAtBall, Cause::kSpinOffWall};
  return spin_if_pinned(ctx);
}

nav::RobotCommand carry_ball_command(const SkillContext& ctx, Vec2 ball_goal_m,
                                     double want_heading_rad) {
  const SkillConfig& cfg = ctx.config;
  nav::RobotCommand c = base_command(ctx);
  c.dribble = true;
  c.avoid_ball = false;
  c.ball_margin_m = 0.0;
  cap_speed(c, cfg.dribble_max_speed_mps);
  cap_omega(c, cfg.dribble_max_omega_radps);
  const double err = sim::wire::wrap_angle(want_heading_rad - ctx.robot.theta_rad);
  // The heading leads the robot's by one period of the dribbling turn rate, so the turn stays
  // slow even if the motion controller would turn faster.
  const double h = turn_toward(ctx.robot.theta_rad, want_heading_rad,
                               cfg.dribble_max_omega_radps * ctx.belief.dt_s);
  c.theta_rad = h;
  const Vec2 ball = ctx.sensors.ball_m;
  const double touch = touch_distance(ctx);
  if (std::abs(err) > cfg.pivot_rad) {
    c.mode = nav::CommandMode::kMove;  // pivot: keep the ball where it is, swing round it
    c.target_m = ball - unit_vector(h) * touch;
    return c;
  }
  const Vec2 to_goal = ball_goal_m - ball;
  const double reach = std::min(cfg.drive_carrot_m, to_goal.norm());
  const Vec2 ball_next = ball + normalized_or(to_goal, Vec2{}) * reach;
  c.mode =
      to_goal.norm() > cfg.drive_carrot_m ? nav::CommandMode::kNavigate : nav::CommandMode::kMove;
  c.target_m = ball_next - unit_vector(h) * touch;
  return c;
}

nav::RobotCommand drive_to_goal_command(const SkillContext& ctx) {
  if (!ctx.sensors.ball_valid) return base_command(ctx);
  const double want = aim_heading(ctx, ctx.robot.theta_rad);
  const Vec2 goal = ctx.sensors.aim_target_m.value_or(ctx.sensors.ball_m);
  return carry_ball_command(ctx, goal, want);
}

}  // namespace stp::skills
