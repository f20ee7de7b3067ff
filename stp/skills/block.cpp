// Block; see block.h.
#include "stp/skills/block.h"

#include "stp/skills/ball_approach.h"
#include "stp/skills/position.h"
#include "stp/skills/skill_geometry.h"
#include "stp/world/defense_area.h"

namespace stp::skills {

std::optional<Transition> block_transition(const SkillContext& ctx) {
  const BallSensors& s = ctx.sensors;
  if (ctx.machine != Machine::kGoalie) return std::nullopt;
  if (ctx.belief.game.run == world::RunState::kRunning && s.ball_valid &&
      (s.ball_is_visible || s.ball_held) &&
      world::in_defense_area(ctx.belief.field, s.ball_m, -1,
                             ctx.config.goalie_clear_enter_margin_m) &&
      s.ball_speed_mps < ctx.config.goalie_clear_enter_mps &&
      !pushes_at_our_goal(ctx, ball_approach(ctx)))
    return Transition{Skill::kGotoBall, Cause::kBallInDefenseArea};
  return std::nullopt;
}

nav::RobotCommand block_command(const SkillContext& ctx) {
  nav::RobotCommand c = base_command(ctx);
  c.target_m = ctx.params.target_m;
  c.theta_rad = holding_heading(ctx);
  c.hold_target_m = placement_hold_m(ctx);
  // Straight there when near and nobody is in the way; a blocker driving straight into a
  // teammate at the ball pins the ball against the wall (the referee's stuck rule).
  const bool near = (c.target_m - ctx.robot.pos_m).norm() <= ctx.config.block_move_m;
  const double clearance = 2.0 * ctx.belief.robot_radius_m + ctx.config.block_robot_margin_m;
  c.mode = near && segment_clear_of_robots(ctx.belief, ctx.robot.id, ctx.robot.pos_m, c.target_m,
                                           clearance)
               ? nav::CommandMode::kMove
               : nav::CommandMode::kNavigate;
  // A slow ball by the goalie's point (one it would not clear, on our goal line): the goalie
  // keeps off it, since facing it there means pushing it in; a fast one it meets.
  const BallSensors& s = ctx.sensors;
  if (ctx.machine == Machine::kGoalie && s.ball_valid &&
      s.ball_speed_mps < ctx.config.goalie_clear_enter_mps &&
      (s.ball_m - c.target_m).norm() < touch_distance(ctx) + ctx.config.approach_gap_m) {
    c.mode = nav::CommandMode::kNavigate;
    c.avoid_ball = true;
    c.ball_margin_m = ctx.config.ball_avoid_margin_m;
  }
  return c;
}

}  // namespace stp::skills
