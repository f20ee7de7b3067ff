// Braking before a teammate; see teammate_guard.h.
#include "stp/nav/teammate_guard.h"

#include <algorithm>
#include <cmath>

namespace stp::nav {

Vec2 guard_circle(Vec2 p, Vec2 v_mps, Vec2 centre_m, double contact_radius_m, double accel_mps2,
                  double dt_s) {
  const double speed = v_mps.norm();
  if (speed <= 1e-9) return v_mps;
  const Vec2 dir = v_mps / speed;
  const Vec2 to = centre_m - p;
  const double along = to.dot(dir);
  if (along <= 0.0) return v_mps;  // moving away
  const double miss = std::abs(to.cross(dir));
  if (miss >= contact_radius_m) return v_mps;  // passing by: its line never touches
  // Distance along the line to contact (zero when already touching).
  const double s =
      std::max(0.0, along - std::sqrt(contact_radius_m * contact_radius_m - miss * miss));
  const double a = accel_mps2;
  // The fastest speed from which braking after one period still stops in s (as guard_box).
  const double allowed = std::max(0.0, -a * dt_s + std::sqrt(a * a * dt_s * dt_s + 2.0 * a * s));
  if (speed <= allowed) return v_mps;
  return dir * allowed;
}

Vec2 guard_teammates(Vec2 p, Vec2 v_mps, std::span<const Vec2> teammates_m, double robot_radius_m,
                     double max_accel_mps2, double dt_s, const TeammateGuardConfig& config) {
  const double contact = 2.0 * robot_radius_m + config.contact_margin_m;
  const double accel = config.accel_share * max_accel_mps2;
  for (const Vec2 t : teammates_m) v_mps = guard_circle(p, v_mps, t, contact, accel, dt_s);
  return v_mps;
}

}  // namespace stp::nav
