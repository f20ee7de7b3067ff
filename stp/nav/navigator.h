// Navigation and motion control for one robot (paper, section 2.2.3 and Table 1): a skill's
// RobotCommand in, the radio packet out. For kNavigate the obstacle set is built from the belief
// (every other robot, the ball when the command asks or when it is the goalie's, the defense
// areas the rules keep the robot out of, a keep-out circle around the ball during stoppages),
// ERRT plans to the target and motion control drives to the next way-point; kMove drives straight
// to the target with motion control (planned as kNavigate when it could touch the goalie's ball);
// kVelocity sends the velocity as it is; kStop sends zero. Kick and dribble pass through.
//
// The heading is held at the command's theta all the way (an omni robot turns while it drives).
// When the robot is not in the belief (tracking lost it) the packet is a stop.
#pragma once

#include <optional>
#include <vector>

#include "sim/wire/radio_packet.h"
#include "sim/wire/random_stream.h"
#include "stp/nav/errt.h"
#include "stp/nav/motion_control.h"
#include "stp/nav/obstacles.h"
#include "stp/skills/robot_command.h"
#include "stp/world/belief.h"

namespace stp::nav {

struct NavigatorConfig {
  ErrtConfig errt;
  MotionLimits limits;
  double robot_margin_m = 0.03;    // clearance kept from other robots
  double wall_margin_m = 0.01;     // clearance kept from the walls
  double defense_margin_m = 0.02;  // clearance kept from a forbidden defense area
  // Only the goalie may touch the ball in our defense area (SSL 2004 rules: a penalty kick
  // otherwise). A robot that must stay out of the area keeps this clear of a ball that lies in
  // it, or within this of it (the belief is a few centimetres off, and the ball rolls), even
  // when its skill means to touch the ball: its centre outside the area would still reach a
  // ball just inside the line.
  double goalie_ball_margin_m = 0.04;
  // Intermediate way-points are driven through rather than stopped at: the motion target is
  // pushed along the path's direction this far past a way-point that is not the goal.
  double waypoint_lookahead_m = 0.3;
};

struct NavigationResult {
  sim::wire::RadioPacket packet;
  std::optional<PlanResult> plan;  // kNavigate only
  MotionCommand motion;            // kNavigate and kMove
};

// Whether the ball is the goalie's and this command's robot must keep off it (NavigatorConfig::
// goalie_ball_margin_m).
bool keep_off_goalies_ball(const world::Belief& belief, const skills::RobotCommand& command,
                           const NavigatorConfig& config);
// The obstacle set for robot `robot_id` executing `command` (exposed for tests and the overlay).
ObstacleSet obstacles_for(const world::Belief& belief, int robot_id,
                          const skills::RobotCommand& command, const NavigatorConfig& config);

class Navigator {
 public:
  Navigator(int robot_id, const NavigatorConfig& config, sim::wire::RandomStream stream);

  NavigationResult drive(const skills::RobotCommand& command, const world::Belief& belief);
  int robot_id() const { return robot_id_; }

 private:
  int robot_id_;
  NavigatorConfig config_;
  ErrtPlanner planner_;
};

}  // namespace stp::nav
