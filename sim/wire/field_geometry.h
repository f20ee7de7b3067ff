// The 2004 Small-Size field (paper, section 2.1; DESIGN.md section 7), in metres, world frame.
// Walls enclose the playing surface exactly at +-length/2 and +-width/2; each goal is a box
// behind the goal line with a back wall and two side walls. The defense area is a rectangle
// in front of each goal; the 2004 rules' exact shape is not in the paper, so its size is a
// configurable approximation (250 mm deep, 1000 mm wide), like the penalty mark distance.
#pragma once

#include <cmath>

#include "sim/wire/vec2.h"

namespace sim::wire {

struct FieldGeometry {
  double length_m = 2.8;       // goal line to goal line, inside the walls
  double width_m = 2.3;        // side wall to side wall
  double goal_width_m = 0.7;   // between the posts
  double goal_depth_m = 0.18;  // goal line to the goal's back wall
  double goal_wall_thickness_m = 0.02;
  double wall_thickness_m = 0.05;
  double wall_height_m = 0.1;  // for the camera renderer
  double goal_height_m = 0.16;
  double line_width_m = 0.01;
  double centre_circle_radius_m = 0.25;
  double defense_area_depth_m = 0.25;     // from the goal line into the field
  double defense_area_width_m = 1.0;      // along y, centred on the goal
  double penalty_mark_distance_m = 0.45;  // from the goal line

  bool operator==(const FieldGeometry&) const = default;

  double half_length() const { return length_m / 2; }
  double half_width() const { return width_m / 2; }
  // The goal whose line is at x = sign * length/2 (sign is +1 or -1).
  Vec2 goal_centre(int sign) const { return {sign * half_length(), 0.0}; }
  Vec2 penalty_mark(int sign) const {
    return {sign * (half_length() - penalty_mark_distance_m), 0.0};
  }
  bool inside_field(Vec2 p) const {
    return std::abs(p.x) <= half_length() && std::abs(p.y) <= half_width();
  }
  // Inside the defense area in front of the goal at x = sign * length/2.
  bool in_defense_area(Vec2 p, int sign) const {
    const double depth = half_length() - sign * p.x;  // distance in front of the goal line
    return depth >= 0 && depth <= defense_area_depth_m && std::abs(p.y) <= defense_area_width_m / 2;
  }
};

}  // namespace sim::wire
