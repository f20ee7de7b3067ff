// Shared pieces of the tactic interface; see tactic.h.
#include "stp/tactics/tactic.h"

#include "stp/nav/motion_control.h"

namespace stp::tactics {

const char* to_string(TacticStatus s) {
  switch (s) {
    case TacticStatus::kInProgress:
      return "in_progress";
    case TacticStatus::kSucceeded:
      return "succeeded";
    case TacticStatus::kFailed:
      return "failed";
  }
  return "in_progress";
}

// The motion controller's own prediction (synchronised trapezoids from the robot's present
// velocity), so that role assignment ranks robots by the time they would really take; obstacles
// are ignored, as CMDragons' estimates did, because a plan per robot and role costs too much.
double time_to_reach(const world::Belief& belief, int robot_id, Vec2 target_m) {
  const world::OwnRobot* robot = belief.robot(robot_id);
  if (robot == nullptr) return kUnreachable_s;
  const nav::MotionState state{robot->pos_m, robot->vel_mps, robot->theta_rad, robot->omega_radps};
  const nav::MotionCommand c =
      nav::motion_command(state, {target_m, robot->theta_rad}, nav::MotionLimits{}, belief.dt_s);
  return c.time_to_position_s;
}

}  // namespace stp::tactics
