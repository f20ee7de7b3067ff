// The walls in an own robot's motion model; see robot_walls.h.
#include "stp/tracking/robot_walls.h"

#include <algorithm>
#include <cmath>

namespace stp::tracking {

namespace {

using sim::wire::Vec2;

// A robot this close to a wall line (or past it) touches the wall: one tick at top speed
// (2 m/s / 240 Hz) is 8 mm, the measurement noise a few mm.
constexpr double kContactM = 0.002;

double sign(double v) {
  return v < 0.0 ? -1.0 : 1.0;
}

double& component(Vec2& v, int axis) {
  return axis == 0 ? v.x : v.y;
}

}  // namespace

RobotWalls robot_walls(const sim::wire::FieldGeometry& field, double robot_radius_m,
                       double front_distance_m, double friction) {
  RobotWalls w;
  w.side_y_m = field.half_width();
  w.end_x_m = field.half_length();
  w.mouth_y_m = field.goal_width_m / 2 - robot_radius_m;
  w.goal_back_x_m = field.half_length() + field.goal_depth_m;
  w.radius_m = robot_radius_m;
  w.front_m = std::min(front_distance_m, robot_radius_m);
  w.friction = friction;
  return w;
}

double robot_reach(const RobotWalls& w, double theta_rad, Vec2 u) {
  const double c = std::cos(theta_rad) * u.x + std::sin(theta_rad) * u.y;  // cos of the angle
  if (c * w.radius_m <= w.front_m) return w.radius_m;
  // The front's corners at (front, +-half) reach furthest along u.
  const double half = std::sqrt(w.radius_m * w.radius_m - w.front_m * w.front_m);
  const double s = std::sqrt(std::max(0.0, 1.0 - c * c));
  return w.front_m * c + half * s;
}

double wall_line(const RobotWalls& w, Vec2 pos_m, double theta_rad, int axis) {
  const double out = sign(axis == 0 ? pos_m.x : pos_m.y);
  const Vec2 u = axis == 0 ? Vec2{out, 0.0} : Vec2{0.0, out};
  double face = w.side_y_m;
  if (axis == 0) face = std::abs(pos_m.y) <= w.mouth_y_m ? w.goal_back_x_m : w.end_x_m;
  return face - robot_reach(w, theta_rad, u);
}

void constrain_by_walls(Vec2& pos_m, Vec2& vel_mps, double theta_rad, const RobotWalls& walls,
                        double dt_s) {
  for (int axis = 0; axis < 2; ++axis) {
    const double line = wall_line(walls, pos_m, theta_rad, axis);
    double& p = component(pos_m, axis);
    double& v = component(vel_mps, axis);
    if (std::abs(p) < line - kContactM || v * sign(p) <= 0.0) continue;
    // The wall takes the outward velocity; friction takes up to mu times it along the wall.
    const double blocked = std::abs(v);
    v = 0.0;
    double& t = component(vel_mps, 1 - axis);
    const double brake = std::min(std::abs(t), walls.friction * blocked);
    t -= sign(t) * brake;
  }
  pos_m = pos_m + vel_mps * dt_s;
  for (int axis = 0; axis < 2; ++axis) {
    const double line = wall_line(walls, pos_m, theta_rad, axis);
    double& p = component(pos_m, axis);
    p = std::clamp(p, -line, line);
  }
}

}  // namespace stp::tracking
