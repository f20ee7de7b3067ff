// The position_for_kick tactic; see position_for_kick.h.
#include "stp/tactics/position_for_kick.h"

#include <algorithm>

#include "stp/tactics/tactic_geometry.h"

namespace stp::tactics {

TacticOutput run_kick_setup(const TacticContext& ctx, Vec2 ball, Vec2 aim,
                            const KickSetupConfig& config, const char* note) {
  const world::Belief& b = ctx.belief;
  TacticOutput out;
  // Our restart: the kick is the kicker's one touch, so it stands where it can kick from
  // (ball_handling.h's restart_kick): a corner or a wall can leave only a bank open.
  const Vec2 want = aim - ball;
  if (!ball_keep_out_applies(b, Placement::kFieldPlayer) && want.norm() > 1e-9 &&
      !kick_approach_clear(b, ctx.robot_id, ball, want / want.norm(), config.back_m,
                           config.handling)) {
    if (const auto k = restart_kick(b, ctx.robot_id, ball, want, config.back_m, config.handling)) {
      aim = ball + k->dir * std::max(want.norm(), config.handling.approach_m);
    }
  }
  const KickerPose pose = kicker_pose(b, ball, aim, config.back_m, config.handling.placement);
  out.request = kicker_request(b, pose, config.handling.placement);
  out.debug.target_m = pose.pos_m;
  out.debug.aim_m = aim;
  out.debug.note = note;
  const world::OwnRobot* me = b.robot(ctx.robot_id);
  if (me != nullptr &&
      (b.game.run == world::RunState::kRunning ||
       (restart_ready(b.game) && at_pose(*me, pose, config.arrived_m, config.arrived_rad)))) {
    out.status = TacticStatus::kSucceeded;
    out.debug.note = "ready";
  }
  return out;
}

Vec2 SetupAim::hold(const world::GameState& game, Vec2 ball_m, Vec2 fresh) {
  const bool setting_up =
      game.run == world::RunState::kStopped || game.run == world::RunState::kRestartSetup;
  if (setting_up && aim_ && (ball_m - ball_m_).norm() <= kMoved_m) return *aim_;
  aim_ = fresh;
  ball_m_ = ball_m;
  return fresh;
}

PositionForKick::PositionForKick(KickSetupConfig config) : config_(config) {}

TacticOutput PositionForKick::run(const TacticContext& ctx) {
  const world::Belief& b = ctx.belief;
  const world::OwnRobot* me = b.robot(ctx.robot_id);
  if (me == nullptr || !b.ball.valid) {
    TacticOutput out;
    out.debug.note = "no ball";
    return out;
  }
  const eval::Segment goal = their_goal_mouth(b);
  const auto aim = eval::aim(b.ball.pos_m, goal, kick_obstacles(b, me->id), config_.aim, last_aim_);
  const Vec2 to = aim ? aim->target_m : goal.midpoint();
  last_aim_ = aim ? std::optional<Vec2>(to) : std::nullopt;
  return run_kick_setup(ctx, b.ball.pos_m, setup_aim_.hold(b.game, b.ball.pos_m, to), config_,
                        "position for kick");
}

double PositionForKick::estimated_time_s(const TacticContext& ctx) const {
  const world::Belief& b = ctx.belief;
  if (!b.ball.valid) return kUnreachable_s;
  const Vec2 aim = setup_aim_.kept().value_or(last_aim_.value_or(b.their_goal()));
  const KickerPose pose =
      kicker_pose(b, b.ball.pos_m, aim, config_.back_m, config_.handling.placement);
  return time_to_reach(b, ctx.robot_id, pose.pos_m);
}

TacticDeclaration PositionForKick::declaration() {
  return {.name = "position_for_kick",
          .kinds = {},
          .required = 0,
          .defaults = {},
          .aliases = {},
          .make = make_plain<PositionForKick>};
}

}  // namespace stp::tactics
