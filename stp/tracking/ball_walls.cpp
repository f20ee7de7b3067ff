// The walls in the ball's process model; see ball_walls.h.
#include "stp/tracking/ball_walls.h"

#include <algorithm>
#include <cmath>

namespace stp::tracking {

namespace {

// Past the walls by more than this, a state is not a ball on this field (a bad estimate):
// it is moved without walls rather than mirrored far across a line.
constexpr double kOutsideMarginM = 0.05;

bool in_field(double x, double y, const BallWalls& w) {
  return std::abs(x) <= w.end_x_m && std::abs(y) <= w.side_y_m;
}

bool in_goal(double x, double y, const BallWalls& w) {
  return std::abs(x) > w.end_x_m && std::abs(x) <= w.goal_back_x_m &&
         std::abs(y) <= w.goal_side_y_m;
}

bool inside_with_margin(double x, double y, const BallWalls& w) {
  const double m = kOutsideMarginM;
  if (std::abs(x) <= w.end_x_m + m && std::abs(y) <= w.side_y_m + m) return true;
  return std::abs(x) <= w.goal_back_x_m + m && std::abs(y) <= w.goal_side_y_m + m;
}

double sign(double v) {
  return v < 0.0 ? -1.0 : 1.0;
}

// Mirrors component `axis` (0 for x, 1 for y) about the line at `line` and scales the speed
// across it by -restitution. F becomes M F for the (constant, linear) map M.
void reflect(Vec<4>& x, Mat<4>& F, int axis, double line, double restitution) {
  x(axis) = 2.0 * line - x(axis);
  x(axis + 2) = -restitution * x(axis + 2);
  F.row(axis) *= -1.0;
  F.row(axis + 2) *= -restitution;
}

// After one tick from `before`, reflects the state off every wall line it has crossed moving
// outward. Returns whether it did.
bool bounce(Vec<4>& x, Mat<4>& F, double before_x, double before_y, const BallWalls& w,
            double restitution) {
  // Inside a goal once past the goal line between the posts.
  const bool goal = std::abs(before_x) > w.end_x_m && std::abs(before_y) < w.mouth_y_m;
  bool bounced = false;
  const double y_line = goal ? w.goal_side_y_m : w.side_y_m;
  if (std::abs(x(1)) > y_line && x(3) * sign(x(1)) > 0.0) {
    reflect(x, F, 1, sign(x(1)) * y_line, restitution);
    bounced = true;
  }
  if (goal) {
    if (std::abs(x(0)) > w.goal_back_x_m && x(2) * sign(x(0)) > 0.0) {
      reflect(x, F, 0, sign(x(0)) * w.goal_back_x_m, restitution);
      bounced = true;
    }
  } else if (std::abs(x(0)) > w.end_x_m && std::abs(x(1)) >= w.mouth_y_m &&
             x(2) * sign(x(0)) > 0.0) {
    reflect(x, F, 0, sign(x(0)) * w.end_x_m, restitution);
    bounced = true;
  }
  return bounced;
}

}  // namespace

BallWalls ball_walls(const sim::wire::FieldGeometry& field, double ball_radius_m) {
  BallWalls w;
  w.side_y_m = field.half_width() - ball_radius_m;
  w.end_x_m = field.half_length() - ball_radius_m;
  w.mouth_y_m = field.goal_width_m / 2;
  w.goal_side_y_m = field.goal_width_m / 2 - ball_radius_m;
  w.goal_back_x_m = field.half_length() + field.goal_depth_m - ball_radius_m;
  return w;
}

WallStep advance_ball_in_walls(const Vec<4>& x, BallPhaseEstimate phase, double dt_s,
                               const BallFilterConfig& config, const BallWalls& walls,
                               double tick_s) {
  WallStep out{advance_ball(x, phase, dt_s, config)};
  const Vec<4>& end = out.step.x;
  // The field and each goal are convex: a straight path between two points of one is in it.
  const bool same_region =
      (in_field(x(0), x(1), walls) && in_field(end(0), end(1), walls)) ||
      (in_goal(x(0), x(1), walls) && in_goal(end(0), end(1), walls) && x(0) * end(0) > 0.0);
  if (same_region || !inside_with_margin(x(0), x(1), walls) || tick_s <= 0.0) return out;

  BallStep s{x, Mat<4>::Identity(), phase};
  double done_s = 0.0;
  while (done_s < dt_s) {
    const double h = std::min(tick_s, dt_s - done_s);
    const double before_x = s.x(0), before_y = s.x(1);
    const BallStep next = advance_ball(s.x, s.phase, h, config);
    s.F = (next.F * s.F).eval();
    s.x = next.x;
    s.phase = next.phase;
    done_s += h;
    if (bounce(s.x, s.F, before_x, before_y, walls, config.wall_restitution)) {
      // The contact changed the velocity: the ball slides again from its new speed (as
      // sim/ball.cpp restarts sliding after any contact).
      s.phase = {BallPhase::kSliding, s.x.tail<2>().norm()};
      out.bounced = true;
      out.bounce_after_s = done_s;
    }
    if (s.x.tail<2>().squaredNorm() == 0.0) {
      // At rest: the remaining time moves nothing, and F is that of constant velocity (see
      // advance_ball()).
      Mat<4> rest = Mat<4>::Identity();
      rest(0, 2) = rest(1, 3) = dt_s - done_s;
      s.F = (rest * s.F).eval();
      break;
    }
  }
  out.step = s;
  return out;
}

}  // namespace stp::tracking
