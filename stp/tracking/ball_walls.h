// The field's walls in the ball's process model (paper, section 2.2.1: the filters' forward
// model predicts through the latency). A 2004 field is walled (sim/physics.cpp: side walls
// corner to corner, end walls beside each goal mouth, each goal a box with a back wall), and a
// ball at 3 m/s crosses 20 cm in the 66 ms between its capture and the present: a model
// without walls predicts it through the wall, and sees the rebound as a far sighting that it
// must first confirm. With them the prediction bounces as the simulator's ball does: the speed
// across the wall is reversed and scaled by the restitution (0.6, ER-Force), the speed along it
// kept (the ball's contacts have no friction), and the ball slides again from its new speed.
//
// Lines are those of the ball's centre, one radius inside each wall face. A ball whose centre
// crosses the goal line between the posts enters the goal; the posts' corners are not modelled
// (a ball grazing a post bounces as off the end wall or the goal's side wall).
#pragma once

#include "sim/wire/field_geometry.h"
#include "stp/tracking/ball_motion.h"
#include "stp/tracking/kalman.h"
#include "stp/tracking/tracking_config.h"

namespace stp::tracking {

struct BallWalls {
  double side_y_m = 0.0;       // side walls: |y| <= side_y_m
  double end_x_m = 0.0;        // end walls: |x| <= end_x_m, except in a goal mouth
  double mouth_y_m = 0.0;      // goal mouth: |y| < mouth_y_m at the goal line (the posts)
  double goal_side_y_m = 0.0;  // inside a goal: |y| <= goal_side_y_m
  double goal_back_x_m = 0.0;  // inside a goal: |x| <= goal_back_x_m
};

BallWalls ball_walls(const sim::wire::FieldGeometry& field, double ball_radius_m);

// One step of dt seconds as advance_ball(), bouncing off the walls on the way. A step that
// starts and ends on the field without crossing a wall line is advance_ball()'s own; otherwise
// the motion is followed at `tick_s` (the simulator's physics tick) and reflected where it
// crosses a line moving outward. F includes the reflections (each a constant linear map).
// `bounced` is set when a bounce happened, with the time of the last one after the step's start.
struct WallStep {
  BallStep step;
  bool bounced = false;
  double bounce_after_s = 0.0;
};
WallStep advance_ball_in_walls(const Vec<4>& x, BallPhaseEstimate phase, double dt_s,
                               const BallFilterConfig& config, const BallWalls& walls,
                               double tick_s);

}  // namespace stp::tracking
