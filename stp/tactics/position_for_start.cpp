// The position_for_start tactic; see position_for_start.h.
#include "stp/tactics/position_for_start.h"

namespace stp::tactics {

PositionForStart::PositionForStart(Coordinate c, double theta_rad, PositionForStartConfig config)
    : c_(c), theta_rad_(theta_rad), config_(config) {}

KickerPose PositionForStart::pose(const world::Belief& belief) const {
  return {legal_position(belief, c_.resolve(belief), Placement::kFieldPlayer, config_.placement),
          theta_rad_};
}

TacticOutput PositionForStart::run(const TacticContext& ctx) {
  const world::Belief& b = ctx.belief;
  TacticOutput out;
  const KickerPose p = pose(b);
  out.request = kicker_request(b, p, config_.placement);
  out.debug.target_m = p.pos_m;
  out.debug.note = "position for start";
  const world::OwnRobot* me = b.robot(ctx.robot_id);
  if (me != nullptr &&
      (b.game.run == world::RunState::kRunning ||
       (restart_ready(b.game) && at_pose(*me, p, config_.arrived_m, config_.arrived_rad)))) {
    out.status = TacticStatus::kSucceeded;
    out.debug.note = "ready";
  }
  return out;
}

double PositionForStart::estimated_time_s(const TacticContext& ctx) const {
  return time_to_reach(ctx.belief, ctx.robot_id, pose(ctx.belief).pos_m);
}

TacticDeclaration PositionForStart::declaration() {
  return {.name = "position_for_start",
          .kinds = {ParamKind::kCoordinate, ParamKind::kAngle},
          .required = 1,
          .defaults = {0.0},
          .aliases = {},
          .make = make_from_coordinate_and_angle<PositionForStart>};
}

}  // namespace stp::tactics
