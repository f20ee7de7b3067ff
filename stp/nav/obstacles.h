// The obstacle set one navigation query plans against (paper, section 2.2.3; Bruce and
// Veloso, "Real-time randomized path planning for robot navigation", IROS 2002).
//
// Everything is expressed for the robot's centre point: each shape is already inflated by
// the planning robot's radius plus a safety margin, so the robot is a point and a path is
// free when no segment of it enters any shape. Shapes:
//   - circles: other robots (their radius + ours + margin) and, when a skill asks, the ball;
//   - axis-aligned rectangles: the defense areas, when the rules or the skill ask;
//   - the bounds: the field walls inset by our radius; the centre must stay inside them.
// Tests are exact (closed-form segment-circle distance, slab test for segment-rectangle),
// so a path that passes here passes any later sampling check.
#pragma once

#include <optional>
#include <vector>

#include "sim/wire/field_geometry.h"
#include "sim/wire/vec2.h"

namespace stp::nav {

using sim::wire::Vec2;

struct Circle {
  Vec2 centre_m;
  double radius_m = 0.0;  // already inflated
};

// Axis-aligned rectangle, min_m.x <= max_m.x and min_m.y <= max_m.y.
struct Box {
  Vec2 min_m;
  Vec2 max_m;
};

struct ObstacleSet {
  Box bounds;  // where the centre may be: the field walls inset by our radius
  std::vector<Circle> circles;
  std::vector<Box> boxes;

  // Strictly inside an obstacle or outside the bounds. Touching a boundary is free, so that
  // a point pushed exactly onto a boundary (nearest_free) is a valid start.
  bool blocked(Vec2 p) const;
  // The segment a-b touches no obstacle interior and stays inside the bounds.
  bool segment_free(Vec2 a, Vec2 b) const;
  // The nearest free point to p no farther than max_shift_m, moved clear_m beyond the
  // boundary it was pushed to; p itself when it is free; nullopt when none was found
  // (p buried in overlapping obstacles).
  std::optional<Vec2> nearest_free(Vec2 p, double max_shift_m, double clear_m) const;
};

// `v_mps` without its components that take a robot at `p` deeper into the obstacles holding it
// (each circle and box `p` is inside, along the way out of it; the bounds it is outside):
// what a robot buried with no free point near it may still drive, sliding along what holds it.
Vec2 slide_velocity(const ObstacleSet& set, Vec2 p, Vec2 v_mps);

// A robot (or the ball) at `centre_m` of radius `radius_m`, as an obstacle for a robot of
// radius `our_radius_m` keeping `margin_m` of clearance.
Circle inflated_circle(Vec2 centre_m, double radius_m, double our_radius_m, double margin_m);

// The field walls inset by our radius plus margin: the bounds of ObstacleSet.
Box field_bounds(const sim::wire::FieldGeometry& field, double our_radius_m, double margin_m);

// The defense area in front of the goal at x = sign * length/2, grown by our radius plus
// margin on its field sides; it reaches behind the goal line so that it meets the bounds.
Box defense_area(const sim::wire::FieldGeometry& field, int sign, double our_radius_m,
                 double margin_m);

// Geometry used by the set, exposed for tests.
double segment_point_distance(Vec2 a, Vec2 b, Vec2 p);
bool segment_enters_circle(Vec2 a, Vec2 b, const Circle& c);
bool segment_enters_box(Vec2 a, Vec2 b, const Box& box);

}  // namespace stp::nav
