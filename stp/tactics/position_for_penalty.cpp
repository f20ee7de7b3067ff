// The position_for_penalty tactic; see position_for_penalty.h.
#include "stp/tactics/position_for_penalty.h"

#include "stp/tactics/tactic_geometry.h"

namespace stp::tactics {

PositionForPenalty::PositionForPenalty(KickSetupConfig config) : config_(config) {}

Vec2 PositionForPenalty::ball(const world::Belief& belief) const {
  return belief.ball.valid ? belief.ball.pos_m : belief.field.penalty_mark(+1);
}

TacticOutput PositionForPenalty::run(const TacticContext& ctx) {
  const world::Belief& b = ctx.belief;
  const Vec2 at = ball(b);
  const eval::Segment goal = their_goal_mouth(b);
  const auto aim = eval::aim(at, goal, kick_obstacles(b, ctx.robot_id), config_.aim, last_aim_);
  const Vec2 to = aim ? aim->target_m : goal.midpoint();
  last_aim_ = aim ? std::optional<Vec2>(to) : std::nullopt;
  return run_kick_setup(ctx, at, setup_aim_.hold(b.game, at, to), config_, "position for penalty");
}

double PositionForPenalty::estimated_time_s(const TacticContext& ctx) const {
  const world::Belief& b = ctx.belief;
  const Vec2 aim = setup_aim_.kept().value_or(last_aim_.value_or(b.their_goal()));
  const KickerPose pose = kicker_pose(b, ball(b), aim, config_.back_m, config_.handling.placement);
  return time_to_reach(b, ctx.robot_id, pose.pos_m);
}

TacticDeclaration PositionForPenalty::declaration() {
  return {.name = "position_for_penalty",
          .kinds = {},
          .required = 0,
          .defaults = {},
          .aliases = {},
          .make = make_plain<PositionForPenalty>};
}

}  // namespace stp::tactics
