// The field's walls in an own robot's motion model (paper, section 2.2.1: the filters' forward
// model predicts through the latency). A robot driven into a wall keeps trying: its servo pushes
// with its full acceleration while the wall holds it, so a model of the servo alone runs the
// robot through the wall by its commanded speed times the latency and the frame period (35 mm
// at 0.7 m/s and 50 ms + 33 ms) and then sees a measurement it must treat as a surprise. With
// the walls, the prediction stops as the robot does: the velocity across a wall it touches,
// pointing out, is taken by the wall, and the wall's friction takes speed along it in
// proportion to the push (Coulomb friction, as the simulator's contacts: the normal impulse of
// one tick is the blocked velocity change, the tangential one at most mu times that).
//
// The robot is a disc cut by its flat front (front_distance from the centre, Fig. 3 of the
// paper), so how close its centre comes to a wall depends on its heading: one radius, or less
// when the front faces the wall (75 mm with the front flush). The walls are the side walls, the
// end walls beside the goals, and in a goal mouth the goal's back wall (a goalie may back into
// its goal; the posts' corners and the goal's side walls are not modelled).
#pragma once

#include "sim/wire/field_geometry.h"
#include "sim/wire/vec2.h"

namespace stp::tracking {

struct RobotWalls {
  double side_y_m = 0.0;       // wall faces: |y| <= side_y_m
  double end_x_m = 0.0;        // |x| <= end_x_m, except in a goal mouth
  double mouth_y_m = 0.0;      // a centre with |y| <= mouth_y_m may enter the goal
  double goal_back_x_m = 0.0;  // ... up to the goal's back wall at |x| = goal_back_x_m
  double radius_m = 0.0;       // the robot's
  double front_m = 0.0;        // centre to its flat front
  double friction = 0.0;       // robot-wall Coulomb friction coefficient
};

RobotWalls robot_walls(const sim::wire::FieldGeometry& field, double robot_radius_m,
                       double front_distance_m, double friction);

// How far the robot reaches from its centre in the unit direction `u` with its front along
// `theta_rad`: the radius, or less where the flat front faces u.
double robot_reach(const RobotWalls& walls, double theta_rad, sim::wire::Vec2 u);

// The largest |x| (axis 0) or |y| (axis 1) the centre may have at `pos_m` with heading theta.
double wall_line(const RobotWalls& walls, sim::wire::Vec2 pos_m, double theta_rad, int axis);

// One tick of a robot's motion against the walls: `pos_m` and `vel_mps` are the position and
// the velocity after the servo's change of this tick, before the move; `theta_rad` the heading
// after the tick's turn. A wall the robot touches (within 2 mm of its line) takes the outward
// velocity and friction the speed along it; the position is then advanced by dt and kept
// inside the lines.
void constrain_by_walls(sim::wire::Vec2& pos_m, sim::wire::Vec2& vel_mps, double theta_rad,
                        const RobotWalls& walls, double dt_s);

}  // namespace stp::tracking
