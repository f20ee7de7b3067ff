// Motion control: from a way-point to the robot-frame velocity command of the radio packet
// (paper, section 2.2.3 and Fig. 4; Bruce and Veloso's trapezoidal near-optimal control,
// reference [12]).
//
// Translation is planned in a frame aligned with the target: axis u points from the robot
// to the way-point (offset d, velocity v.u) and axis w across it (offset 0, velocity v.w,
// which must be brought to zero). Each axis follows the one-axis time-optimal profile of
// trapezoid.h, with the robot's limits split between them by an angle alpha:
//   u gets (vmax cos alpha, amax cos alpha), w gets (vmax sin alpha, amax sin alpha),
// so the combined command never exceeds the robot's limits. Alpha is found by bisection so
// that the two axes arrive together (t_u(alpha) = t_w(alpha)): the time of the slower axis
// is then as small as this split allows, and the robot moves on a near-straight line
// instead of curving as two independent axes would. Rotation uses the same profile on the
// wrapped heading error with its own limits.
//
// The world velocity is turned into the robot frame with the heading expected half-way
// through the period (theta + omega dt / 2): the robot holds its robot-frame command while it
// turns, so this keeps the mean world direction right when spinning while driving.
// The final velocity is always zero (a way-point is a place to stop at; the planner's next
// way-point moves on each frame, so the robot does not actually stop in between).
#pragma once

#include "sim/wire/angle.h"

#include "sim/wire/vec2.h"
#include "stp/nav/trapezoid.h"

namespace stp::nav {

struct MotionLimits {
  double max_speed_mps = 2.0;     // paper, section 2.1
  double max_accel_mps2 = 3.0;    // paper, section 2.1
  double max_omega_radps = 10.0;  // CMDragons-class omni robots
  double max_alpha_radps2 = 40.0;
  double arrived_m = 0.002;  // closer than this and slower than arrived_mps: stop
  double arrived_mps = 0.02;
};

struct MotionState {
  sim::wire::Vec2 pos_m;
  sim::wire::Vec2 vel_mps;  // world frame
  double theta_rad = 0.0;
  double omega_radps = 0.0;
};

struct MotionTarget {
  sim::wire::Vec2 pos_m;
  double theta_rad = 0.0;
};

// The split of the translation limits between the target-aligned axes.
struct AxisSplit {
  double alpha_rad = 0.0;  // 0: all to u (toward the target); pi/2: all to w
  double time_u_s = 0.0;   // predicted time of each axis with its share
  double time_w_s = 0.0;
};

struct MotionCommand {
  double vx_mps = 0.0;  // robot frame, forward
  double vy_mps = 0.0;  // robot frame, left
  double omega_radps = 0.0;
  sim::wire::Vec2 world_vel_mps;    // the same command in the world frame
  double time_to_position_s = 0.0;  // predicted arrival at the target position
  double time_to_heading_s = 0.0;   // predicted arrival at the target heading
};

// Bisection on alpha for offset `d_u` along u (>= 0) and velocities v_u, v_w.
AxisSplit synchronise_axes(double d_u, double v_u, double v_w, const MotionLimits& limits);

// The command for the next control period of `dt_s` seconds.
MotionCommand motion_command(const MotionState& state, const MotionTarget& target,
                             const MotionLimits& limits, double dt_s);

using sim::wire::wrap_angle;

}  // namespace stp::nav
