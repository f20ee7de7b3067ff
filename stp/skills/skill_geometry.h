// Small geometric verbs the skills share (paper, section 4.2: command generation "requires a
// number of geometric calculations"): unit vectors and headings, turning at a bounded rate, the
// robot's own frame, and the walls. Team frame, SI units.
#pragma once

#include "sim/wire/field_geometry.h"
#include "sim/wire/vec2.h"
#include "stp/world/belief.h"

namespace stp::skills {

using sim::wire::Vec2;

Vec2 unit_vector(double angle_rad);
double heading_of(Vec2 v);
// v scaled to length 1, or `fallback` when v is (nearly) zero.
Vec2 normalized_or(Vec2 v, Vec2 fallback);
// From `from_rad` toward `to_rad` by at most `max_step_rad` (the shorter way round), wrapped.
double turn_toward(double from_rad, double to_rad, double max_step_rad);
// `p` in the robot's frame: x forward through the kicker, y to its left.
Vec2 to_robot_frame(const world::OwnRobot& robot, Vec2 p);
// Distance from `p` to the nearest wall; in front of a goal mouth the goal's back wall counts.
double distance_from_wall(const sim::wire::FieldGeometry& field, Vec2 p);
// The outward unit normal of the walls closer to `p` than `within_m` (their sum, normalised, in
// a corner); zero when no wall is that close.
Vec2 wall_normal(const sim::wire::FieldGeometry& field, Vec2 p, double within_m);
// `p` moved inside the field so that it is at least `clearance_m` from the side and end walls.
Vec2 keep_off_walls(const sim::wire::FieldGeometry& field, Vec2 p, double clearance_m);
// No robot but `own_id` has its centre within `clearance_m` of the segment from `from` to `to`:
// a straight move there touches nobody.
bool segment_clear_of_robots(const world::Belief& belief, int own_id, Vec2 from, Vec2 to,
                             double clearance_m);

}  // namespace stp::skills
