// Shared tactic geometry; see tactic_geometry.h.
#include "stp/tactics/tactic_geometry.h"

#include <cmath>

namespace stp::tactics {

eval::Segment our_goal_mouth(const world::Belief& belief) {
  const double x = -belief.field.half_length();
  const double h = belief.field.goal_width_m / 2;
  return {{x, -h}, {x, h}};
}

eval::Segment their_goal_mouth(const world::Belief& belief) {
  const double x = belief.field.half_length();
  const double h = belief.field.goal_width_m / 2;
  return {{x, -h}, {x, h}};
}

std::vector<eval::Circle> robot_circles(const world::Belief& belief, const ObstacleFilter& filter,
                                        double extra_m) {
  std::vector<eval::Circle> out;
  const double r = belief.robot_radius_m + extra_m;
  if (filter.own) {
    for (const world::OwnRobot& robot : belief.own) {
      if (robot.id == filter.skip_own_id || robot.id == filter.skip_own_id2) continue;
      out.push_back({robot.pos_m, r});
    }
  }
  if (filter.opponents) {
    for (const world::Opponent& o : belief.opponents) {
      if (o.track_id == filter.skip_opponent_track) continue;
      out.push_back({o.pos_m, r});
    }
  }
  return out;
}

Vec2 kicker_point(const world::OwnRobot& robot, double ball_radius_m) {
  const double d = kFrontDistance_m + ball_radius_m;
  return robot.pos_m + Vec2{std::cos(robot.theta_rad), std::sin(robot.theta_rad)} * d;
}

}  // namespace stp::tactics
