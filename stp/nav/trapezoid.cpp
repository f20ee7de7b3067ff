// The one-axis time-optimal profile and its per-period command (see trapezoid.h).
#include "stp/nav/trapezoid.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace stp::nav {

namespace {

constexpr int kCommandBisectionSteps = 40;  // a 2*a*dt bracket to ~1e-13 m/s

// d >= 0 and 0 <= v <= vmax, with stopping distance v^2 / 2a <= d: accelerate, maybe
// cruise, decelerate.
double time_forward(double d, double v, double vmax, double a) {
  const double peak_sq = a * d + 0.5 * v * v;  // peak speed^2 of the triangle
  if (peak_sq <= vmax * vmax) return (2.0 * std::sqrt(peak_sq) - v) / a;
  const double ramps_distance = (2.0 * vmax * vmax - v * v) / (2.0 * a);
  return (2.0 * vmax - v) / a + (d - ramps_distance) / vmax;
}

// Where the axis comes to rest, relative to now, if it ramps from v0 toward v1 at its
// acceleration limit (reaching v1 after |v1 - v0| / a <= dt), holds v1 to the end of the
// period, then brakes at the limit.
double stop_point(double v0, double v1, double a, double dt) {
  const double ramp = std::abs(v1 - v0) / a;
  return 0.5 * (v0 + v1) * ramp + v1 * (dt - ramp) + v1 * std::abs(v1) / (2.0 * a);
}

}  // namespace

double time_to_rest_at_target(double offset, double velocity, const AxisLimits& limits) {
  const double a = limits.max_accel, vmax = limits.max_speed;
  if (a <= 0.0 || vmax <= 0.0) {
    return offset == 0.0 && velocity == 0.0 ? 0.0 : std::numeric_limits<double>::infinity();
  }
  // Mirror so that the target is ahead.
  double d = std::abs(offset);
  double v = offset < 0.0 ? -velocity : velocity;
  double t = 0.0;
  if (v < 0.0) {  // moving away: stop first, then the target is farther
    t += -v / a;
    d += v * v / (2.0 * a);
    v = 0.0;
  }
  const double stop_distance = v * v / (2.0 * a);
  if (stop_distance > d) {  // cannot stop in time: overshoot, stop, come back from rest
    return t + v / a + time_forward(stop_distance - d, 0.0, vmax, a);
  }
  if (v > vmax) {  // slow down to the limit first; still enough room to stop (see above)
    t += (v - vmax) / a;
    d -= (v * v - vmax * vmax) / (2.0 * a);
    v = vmax;
  }
  return t + time_forward(d, v, vmax, a);
}

double next_velocity(double offset, double velocity, const AxisLimits& limits, double dt_s) {
  const double a = limits.max_accel;
  const double step = a * dt_s;
  if (step <= 0.0) return velocity;
  // Mirror so that the target is ahead; v0 is the velocity toward it.
  const double sign = offset < 0.0 ? -1.0 : 1.0;
  const double d = std::abs(offset), v0 = sign * velocity;
  double lo = std::max(v0 - step, -limits.max_speed);
  double hi = std::max(std::min(v0 + step, limits.max_speed), lo);
  // The stop point grows with v1: the largest v1 whose stop point is not past the target.
  if (stop_point(v0, hi, a, dt_s) <= d) return sign * hi;
  if (stop_point(v0, lo, a, dt_s) >= d) return sign * lo;
  for (int i = 0; i < kCommandBisectionSteps; ++i) {
    const double mid = 0.5 * (lo + hi);
    (stop_point(v0, mid, a, dt_s) <= d ? lo : hi) = mid;
  }
  return sign * lo;
}

}  // namespace stp::nav
