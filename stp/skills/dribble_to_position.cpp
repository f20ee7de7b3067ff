// DribbleToPosition; see dribble_to_position.h.
#include "stp/skills/dribble_to_position.h"

#include "stp/skills/ball_approach.h"
#include "stp/skills/drive_to_goal.h"
#include "stp/skills/skill_geometry.h"

namespace stp::skills {

std::optional<Transition> dribble_to_position_transition(const SkillContext& ctx) {
  if (const std::optional<Cause> slip = ball_slipped(ctx))
    return Transition{Skill::kGotoBall, *slip};
  if (ctx.sensors.robot_stuck && ctx.time_in_skill_s >= ctx.config.stuck_s &&
      ball_approach(ctx).against_wall)
    return Transition{Skill::kPullOffWall, Cause::kBallOnWall};
  // Short of the target with the ball held still by an opponent (or a wall): spin it free. At
  // the target a still ball is the point of the skill.
  const bool arrived =
      (ctx.params.target_m - ctx.sensors.ball_m).norm() <= ctx.config.dribble_arrive_m;
  if (!arrived) return spin_if_pinned(ctx);
  return std::nullopt;
}

nav::RobotCommand dribble_to_position_command(const SkillContext& ctx) {
  if (!ctx.sensors.ball_valid) return base_command(ctx);
  const Vec2 goal = ctx.params.target_m;
  const Vec2 to_goal = goal - ctx.sensors.ball_m;
  const double want =
      to_goal.norm() > ctx.config.dribble_arrive_m ? heading_of(to_goal) : ctx.params.theta_rad;
  return carry_ball_command(ctx, goal, want);
}

}  // namespace stp::skills
