// Shared geometry of the tactics (paper, section 4.1): the goal mouths, the robots as circular
// obstacles for the evaluation module (section 4.3), and the robot's own hardware numbers the
// tactics reason with. Free functions over the belief, so every tactic builds its evaluation
// inputs the same way.
#pragma once

#include <optional>
#include <vector>

#include "stp/eval/shapes.h"
#include "stp/world/belief.h"

namespace stp::tactics {

using sim::wire::Vec2;

// The goal mouths, post to post (team frame): ours at x = -length/2, theirs at +length/2.
// Listed from the -y post to the +y post.
eval::Segment our_goal_mouth(const world::Belief& belief);
eval::Segment their_goal_mouth(const world::Belief& belief);

struct ObstacleFilter {
  std::optional<int> skip_own_id;   // usually the robot itself
  std::optional<int> skip_own_id2;  // e.g. the pass receiver
  std::optional<int> skip_opponent_track;
  bool own = true;
  bool opponents = true;
};

// Robots as circles of radius robot_radius + extra_m (extra: the ball's radius for a shot, so
// that the ball's edge clears).
std::vector<eval::Circle> robot_circles(const world::Belief& belief, const ObstacleFilter& filter,
                                        double extra_m);

// Distance from a robot's centre to its flat front (kicker plate, dribbler bar): a 180 mm robot
// with a 150 mm-wide front, as the 2004 CMDragons robots (paper, Fig. 3).
inline constexpr double kFrontDistance_m = 0.075;

// The point in front of the kicker where the ball's centre is when it touches the plate.
Vec2 kicker_point(const world::OwnRobot& robot, double ball_radius_m);

}  // namespace stp::tactics
