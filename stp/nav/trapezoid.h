// One-axis near-optimal (bang-bang) motion control: the trapezoidal velocity profile of
// Bruce and Veloso's motion control (paper, section 2.2.3, reference [12]).
//
// The axis is a double integrator with |v| <= max_speed and |a| <= max_accel that must come
// to rest at its target. From any offset and velocity the time-optimal profile is: turn
// around if moving away (or if it cannot stop before the target: overshoot, stop, come back),
// slow down to max_speed if faster, then accelerate, cruise at max_speed when the distance
// allows (trapezoid) and decelerate to rest at the target (otherwise a triangle). From rest,
// for distance d:
//   trapezoid (d >= vmax^2 / amax): t = d / vmax + vmax / amax
//   triangle  (d <  vmax^2 / amax): t = 2 sqrt(d / amax)
//
// Commands are velocities sent once per control period dt (one per camera frame). The robot
// reaches each within its acceleration limit: its velocity ramps from v0 (now) toward the
// command v1 at amax and then holds it to the end of the period. The command is the largest
// v1 (within amax dt of v0 and within max_speed) from which the robot, braking at amax
// afterwards, comes to rest not past the target. That rest point grows with v1, so v1 is found
// by bisection; it is exact for such a robot, so the axis settles on the target instead of
// chattering around it, and overshoots only when braking at once cannot avoid it (it then
// aims to come back exactly). Using the continuous sqrt(2 amax d) instead would overshoot by
// about the distance of half a period.
#pragma once

namespace stp::nav {

struct AxisLimits {
  double max_speed = 2.0;  // m/s (rad/s for the heading)
  double max_accel = 3.0;  // m/s^2 (rad/s^2)
};

// Time for the axis at `offset` (target minus position) moving at `velocity` to reach the
// target at rest, following the time-optimal profile. Infinite when the limits are zero and
// there is something to do.
double time_to_rest_at_target(double offset, double velocity, const AxisLimits& limits);

// The velocity to command for the next period of `dt_s` seconds: the profile's velocity,
// reachable from `velocity` within one period of acceleration.
double next_velocity(double offset, double velocity, const AxisLimits& limits, double dt_s);

}  // namespace stp::nav
