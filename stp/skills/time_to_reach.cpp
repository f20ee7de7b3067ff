// A robot's time to drive to a point; see time_to_reach.h.
#include "stp/skills/time_to_reach.h"

#include "stp/nav/motion_control.h"

namespace stp::skills {

// The motion controller's own prediction (synchronised trapezoids from the robot's present
// velocity), so that role assignment ranks robots by the time they would really take; obstacles
// are ignored, as CMDragons' estimates did, because a plan per robot and role costs too much.
double time_to_reach(const world::Belief& belief, int robot_id, sim::wire::Vec2 target_m) {
  const world::OwnRobot* robot = belief.robot(robot_id);
  if (robot == nullptr) return kUnreachable_s;
  const nav::MotionState state{robot->pos_m, robot->vel_mps, robot->theta_rad, robot->omega_radps};
  const nav::MotionCommand c =
      nav::motion_command(state, {target_m, robot->theta_rad}, nav::MotionLimits{}, belief.dt_s);
  return c.time_to_position_s;
}

}  // namespace stp::skills
