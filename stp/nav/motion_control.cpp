// Two synchronised translation axes and one rotation axis (see motion_control.h).
#include "stp/nav/motion_control.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace stp::nav {

using sim::wire::Vec2;

namespace {

constexpr int kBisectionSteps = 30;  // alpha to about 1.5e-9 rad: far below any effect

AxisLimits scaled(double speed, double accel, double share) {
  return {speed * share, accel * share};
}

}  // namespace

AxisSplit synchronise_axes(double d_u, double v_u, double v_w, const MotionLimits& limits) {
  const double vmax = limits.max_speed_mps, amax = limits.max_accel_mps2;
  auto split_at = [&](double alpha) {
    return AxisSplit{alpha, time_to_rest_at_target(d_u, v_u, scaled(vmax, amax, std::cos(alpha))),
                     time_to_rest_at_target(0.0, v_w, scaled(vmax, amax, std::sin(alpha)))};
  };
  // Nothing across: everything goes toward the target. Nothing along: everything across.
  if (v_w == 0.0) return split_at(0.0);
  if (d_u == 0.0 && v_u == 0.0) return split_at(std::numbers::pi / 2);
  // t_u grows and t_w shrinks with alpha: bisect on their difference.
  double lo = 0.0, hi = std::numbers::pi / 2;
  for (int i = 0; i < kBisectionSteps; ++i) {
    const double mid = 0.5 * (lo + hi);
    const AxisSplit s = split_at(mid);
    (s.time_u_s < s.time_w_s ? lo : hi) = mid;
  }
  return split_at(0.5 * (lo + hi));
}

MotionCommand motion_command(const MotionState& state, const MotionTarget& target,
                             const MotionLimits& limits, double dt_s) {
  MotionCommand cmd;
  const Vec2 offset = target.pos_m - state.pos_m;
  const double d = offset.norm();
  const bool arrived = d < limits.arrived_m && state.vel_mps.norm() < limits.arrived_mps;
  if (!arrived) {
    // At the target but still moving: align u with the velocity so that w has nothing to do.
    const double vn = state.vel_mps.norm();
    const Vec2 u = d > 1e-9 ? offset / d : (vn > 0.0 ? state.vel_mps / vn : Vec2{1.0, 0.0});
    const Vec2 w{-u.y, u.x};
    const double v_u = state.vel_mps.dot(u), v_w = state.vel_mps.dot(w);
    const AxisSplit split = synchronise_axes(d, v_u, v_w, limits);
    const double cu = std::cos(split.alpha_rad), sw = std::sin(split.alpha_rad);
    const double next_u =
        next_velocity(d, v_u, scaled(limits.max_speed_mps, limits.max_accel_mps2, cu), dt_s);
    const double next_w =
        next_velocity(0.0, v_w, scaled(limits.max_speed_mps, limits.max_accel_mps2, sw), dt_s);
    cmd.world_vel_mps = u * next_u + w * next_w;
    cmd.time_to_position_s = std::max(split.time_u_s, split.time_w_s);
  }
  const AxisLimits turn{limits.max_omega_radps, limits.max_alpha_radps2};
  const double heading_error = wrap_angle(target.theta_rad - state.theta_rad);
  cmd.omega_radps = next_velocity(heading_error, state.omega_radps, turn, dt_s);
  cmd.time_to_heading_s = time_to_rest_at_target(heading_error, state.omega_radps, turn);
  const Vec2 robot = cmd.world_vel_mps.rotated(-(state.theta_rad + 0.5 * cmd.omega_radps * dt_s));
  cmd.vx_mps = robot.x;
  cmd.vy_mps = robot.y;
  return cmd;
}

}  // namespace stp::nav
