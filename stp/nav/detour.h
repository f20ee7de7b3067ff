// One-way-point detours: the shortest path start -> p -> goal that passes one obstacle on the
// straight segment, for the navigation module's planner (paper, section 2.2.3).
//
// Why: ERRT (errt.h) stops at the first tree node that sees the goal, so when the tree grew
// toward an old cached way-point the path can swing far out of the way: at a kickoff, a robot
// sent around two teammates was seen to plan back across the field. Most blocked segments
// between robots on a small-size field are blocked by one robot or one cluster, and then the
// best path bends once: around the obstacle, where the tangents from the start and from the
// goal meet. These candidates are exact (closed-form tangents) and cheap (a few segment tests
// per obstacle), so they are tried before the tree is grown, and the tree is only needed when
// no single bend is free.
//
// Candidates for a circle of (inflated) radius R grown by clear_m: the meeting points of the
// two tangents from the start with the two from the goal. For a box (a defense area): its
// corners, pushed out diagonally by clear_m. Every candidate is checked with the obstacle
// set's exact segment test, so a detour around one obstacle that enters another is dropped.
#pragma once

#include <optional>

#include "stp/nav/obstacles.h"

namespace stp::nav {

struct Detour {
  Vec2 waypoint_m;
  double length_m = 0.0;  // |start - waypoint| + |waypoint - goal|
};

// The shortest free one-way-point path from `start_m` to `goal_m`, or nullopt when none of
// the candidates is free. Meant for a blocked straight segment (it does not test the straight
// segment itself).
std::optional<Detour> shortest_detour(Vec2 start_m, Vec2 goal_m, const ObstacleSet& obstacles,
                                      double clear_m);

}  // namespace stp::nav
