// Shared skill geometry; see skill_geometry.h.
#include "stp/skills/skill_geometry.h"

#include <algorithm>
#include <cmath>

#include "sim/wire/angle.h"

namespace stp::skills {

Vec2 unit_vector(double angle_rad) {
  return {std::cos(angle_rad), std::sin(angle_rad)};
}

double heading_of(Vec2 v) {
  return std::atan2(v.y, v.x);
}

Vec2 normalized_or(Vec2 v, Vec2 fallback) {
  const double n = v.norm();
  if (n < 1e-9) return fallback;
  return v / n;
}

double turn_toward(double from_rad, double to_rad, double max_step_rad) {
  const double err = sim::wire::wrap_angle(to_rad - from_rad);
  return sim::wire::wrap_angle(from_rad + std::clamp(err, -max_step_rad, max_step_rad));
}

Vec2 to_robot_frame(const world::OwnRobot& robot, Vec2 p) {
  return (p - robot.pos_m).rotated(-robot.theta_rad);
}

namespace {

// The end walls are open across the goal mouth; there the goal's back wall is the wall.
double end_wall_distance(const sim::wire::FieldGeometry& field, Vec2 p) {
  const double to_line = field.half_length() - std::abs(p.x);
  if (std::abs(p.y) < field.goal_width_m / 2) return to_line + field.goal_depth_m;
  return to_line;
}

}  // namespace

double distance_from_wall(const sim::wire::FieldGeometry& field, Vec2 p) {
  return std::min(end_wall_distance(field, p), field.half_width() - std::abs(p.y));
}

Vec2 wall_normal(const sim::wire::FieldGeometry& field, Vec2 p, double within_m) {
  Vec2 n;
  if (end_wall_distance(field, p) < within_m) n.x = p.x >= 0 ? 1.0 : -1.0;
  if (field.half_width() - std::abs(p.y) < within_m) n.y = p.y >= 0 ? 1.0 : -1.0;
  return normalized_or(n, Vec2{});
}

Vec2 keep_off_walls(const sim::wire::FieldGeometry& field, Vec2 p, double clearance_m) {
  const double x = std::max(field.half_length() - clearance_m, 0.0);
  const double y = std::max(field.half_width() - clearance_m, 0.0);
  return {std::clamp(p.x, -x, x), std::clamp(p.y, -y, y)};
}

namespace {

double segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = ab.dot(ab);
  const double t = len2 > 1e-12 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + ab * t)).norm();
}

}  // namespace

bool segment_clear_of_robots(const world::Belief& belief, int own_id, Vec2 from, Vec2 to,
                             double clearance_m) {
  for (const world::OwnRobot& r : belief.own)
    if (r.id != own_id && segment_distance(r.pos_m, from, to) < clearance_m) return false;
  for (const world::Opponent& o : belief.opponents)
    if (segment_distance(o.pos_m, from, to) < clearance_m) return false;
  return true;
}

}  // namespace stp::skills
