// Navigation and motion control for one robot (paper, section 2.2.3 and Table 1): a skill's
// RobotCommand in, the radio packet out. For kNavigate the obstacle set is built from the belief
// (every other robot, the ball when the command asks or when it is the goalie's, the defense
// areas the rules keep the robot out of, a keep-out circle around the ball during stoppages),
// ERRT plans to the target and motion control drives to the next way-point; kMove drives straight
// to the target with motion control (planned as kNavigate when it could touch the goalie's ball);
// kVelocity sends the velocity as it is; kStop sends zero. Kick and dribble pass through.
// Whatever the mode, a robot that must keep out of our defense area is kept from driving into
// it (guard_box): the one foul the referee punishes with a penalty (sim/referee.h), which a
// skill's direct move, a dribble or an overshoot would otherwise commit; and one near the
// goalie's ball (keep_off_goalies_ball) is kept from closing on it, or backs away (guard_circle).
//
// A command that holds its target (RobotCommand::hold_target_m, a robot taking its place for a
// restart) keeps the target it was driving to while the new one stays that close to it.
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
#include "stp/nav/robot_command.h"
#include "stp/world/belief.h"

namespace stp::nav {

struct NavigatorConfig {
  ErrtConfig errt;
  MotionLimits limits;
  double robot_margin_m = 0.03;  // clearance kept from other robots
  double wall_margin_m = 0.01;   // clearance kept from the walls
  // Clearance kept from a forbidden defense area by planned paths. More than the ball's radius
  // (0.0215 m) and tracking's error: a ball that touches a robot standing this far out of our
  // area has its centre outside the area, so the robot cannot commit the defense-area foul
  // however the ball rolls into it.
  double defense_margin_m = 0.05;
  // Every command of a field robot (navigated, direct, velocity: a dribble, a pull off the
  // wall, an interception) is limited so that the robot can stop before our defense area grown
  // by its reach and this margin (a little inside the planned paths' margin, so that a path
  // along the boundary is not slowed). The braking uses this share of the robot's acceleration:
  // the rest covers the latency between the command and the robot (radio, motor response).
  double defense_guard_margin_m = 0.04;
  double defense_guard_accel_share = 0.5;
  // A robot found inside that box (pushed by an opponent, or carried by its own momentum)
  // drives out through the nearest face at this gain on its depth, up to the speed: a push is
  // resisted instead of accepted. The cap is a quarter of the robot's top speed, enough to
  // push back, not so much that a jostled robot jumps.
  double defense_guard_escape_gain_per_s = 10.0;
  double defense_guard_escape_max_mps = 0.5;
  // Only the goalie may touch the ball in our defense area (SSL 2004 rules: a penalty kick
  // otherwise). A robot that must stay out of the area keeps this clear of a ball that lies in
  // it, or within this of it (the belief is a few centimetres off, and the ball rolls), even
  // when its skill means to touch the ball: its centre outside the area would still reach a
  // ball just inside the line. The margin is also the goalie's band: planned paths keep a field
  // robot's centre out of the area grown by its radius and defense_margin_m (0.14 m), so its
  // front reaches a ball 4 cm outside the line only from straight ahead, and at the end wall
  // beside the area (the wall closing the other side) not at all until about 10 cm out: in
  // seed-1 matches such balls lay by the wall until the referee freed them. Up to 10 cm out
  // the ball is the goalie's (stp/skills/skill_config.h goalie_clear_enter_margin_m), and the
  // field robots stay off it instead of queueing for it.
  double goalie_ball_margin_m = 0.10;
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
bool keep_off_goalies_ball(const world::Belief& belief, const RobotCommand& command,
                           const NavigatorConfig& config);
// The world velocity `v_mps` of a robot at `p` with its component toward `box` limited so that,
// braking at `accel_mps2`, it stops at the box's boundary (the command holds for `dt_s`); inside
// the box, a component out through its nearest face (never the one beyond the goal line: the box
// is a defense area) of at least escape_gain_per_s times the depth (at most escape_max_mps).
// Tangential motion is kept.
Vec2 guard_box(Vec2 p, Vec2 v_mps, const Box& box, double accel_mps2, double dt_s,
               double escape_gain_per_s, double escape_max_mps);
// The same for a disc of `radius_m` about `centre_m` (the goalie's ball grown by the robot's
// radius and the margin): the approach braked to stop at its edge, and inside, a component
// straight away from the centre.
Vec2 guard_circle(Vec2 p, Vec2 v_mps, Vec2 centre_m, double radius_m, double accel_mps2,
                  double dt_s, double escape_gain_per_s, double escape_max_mps);
// The obstacle set for robot `robot_id` executing `command` (exposed for tests and the overlay).
ObstacleSet obstacles_for(const world::Belief& belief, int robot_id, const RobotCommand& command,
                          const NavigatorConfig& config);

class Navigator {
 public:
  Navigator(int robot_id, const NavigatorConfig& config, sim::wire::RandomStream stream);

  NavigationResult drive(const RobotCommand& command, const world::Belief& belief);
  int robot_id() const { return robot_id_; }

 private:
  void guard_our_defense_area(const RobotCommand& command, const world::Belief& belief,
                              const world::OwnRobot& self, sim::wire::RadioPacket& packet) const;

  static void slide(const ObstacleSet& obstacles, Vec2 at_m, MotionCommand& motion);
  // The target driven to when the command holds its target (RobotCommand::hold_target_m).
  Vec2 held_target(const RobotCommand& command);

  int robot_id_;
  NavigatorConfig config_;
  ErrtPlanner planner_;
  std::optional<Vec2> held_;
};

}  // namespace stp::nav
