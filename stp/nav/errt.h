// ERRT: the execution-extended RRT path planner of the navigation module (paper, section
// 2.2.3, reference [13]: Bruce and Veloso, "Real-time randomized path planning for robot
// navigation", IROS 2002; RRT: LaValle, 1998), built on OMPL's base interfaces.
//
// One query grows a tree from the start. Each iteration picks a target:
//   - the goal, with probability goal_bias (p_goal);
//   - a way-point of earlier plans from the cache, with probability waypoint_bias
//     (p_waypoint): the world changes little between frames, so last frame's path is
//     probably still good and the tree regrows along it in a few steps;
//   - a uniform random point in the field otherwise,
// extends the nearest node by at most step_m toward it when that motion is free, and tries
// to connect the new node straight to the goal (one exact segment test: with inflated
// circles this is cheap and ends most queries far earlier than waiting for the tree to land
// within a step of the goal). The path found is shortened greedily (from the start, jump to
// the farthest point directly reachable) and its tree states replace random cache entries.
//
// Two additions keep the path short and steady from frame to frame, as a robot needs (a tree
// that first saw the goal from a node grown toward an old way-point gives a long swing out of
// the way, and a fresh random tree each frame flips between the sides of an obstacle):
//   - before the tree, the shortest single bend around one obstacle on the straight segment
//     (detour.h); the tree is grown only when no single bend is free;
//   - the path of the last query, re-anchored at the start, still free and shortened, is kept
//     unless the new one is shorter by keep_path_gain (its share of the kept length).
//
// What OMPL provides: the 2-D state space and its bounds (the field walls),
// SpaceInformation, a StateValidityChecker and an exact MotionValidator over the obstacle set
// (obstacles.h) and the StateSampler. The nearest-neighbour search is a plain linear scan over
// the tree's nodes (fastest for a few hundred nodes), written here because OMPL's
// NearestNeighborsLinear calls its distance through std::function, which was about half of a
// plan's time; it picks the same node (the first of the nearest). The loop is written here rather
// than using ompl::geometric::RRT so that every random draw (samples, goal bias, cache choice)
// comes from the planner's own seeded sim::wire::RandomStream: ompl::RNG can be seeded only once
// per process, and RRT draws from it. Termination is by iteration count only; no clock is read.
//
// Invalid inputs are handled before planning. A start inside an obstacle (a robot pushed into
// another, or inflation larger than the real gap) is moved to the nearest free point within
// max_start_shift_m; the path then begins with that escape move. A goal inside an obstacle is
// moved to the nearest free point within max_goal_shift_m (when move_blocked_goal), or else
// the query fails with kGoalBlocked and the safe command "stay" (next way-point = start).
//
// Recommended parameters (ranges from the ERRT paper and CMDragons' use, at 30 Hz with 10
// robots on a 2.8 m x 2.3 m field):
//   goal_bias 0.1 (0.05-0.2), waypoint_bias 0.5 (0.4-0.6), step_m 0.15 (0.1-0.2),
//   max_nodes 500 (200-1000), max_iterations 2 * max_nodes, cache_size 50 (20-100).
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "sim/wire/random_stream.h"
#include "sim/wire/vec2.h"
#include "stp/nav/obstacles.h"

namespace stp::nav {

struct ErrtConfig {
  double goal_bias = 0.1;          // p_goal: probability of extending toward the goal
  double waypoint_bias = 0.5;      // p_waypoint: probability of extending toward a cached point
  double step_m = 0.15;            // longest tree edge
  int max_nodes = 500;             // tree size bound
  int max_iterations = 1000;       // extension attempts, blocked ones included
  int cache_size = 50;             // way-points kept from earlier plans
  double max_start_shift_m = 0.3;  // farthest escape from a blocked start
  double max_goal_shift_m = 0.3;   // farthest move of a blocked goal
  double clear_m = 0.005;          // how far past an obstacle's boundary a point is moved
  bool move_blocked_goal = true;   // false: a goal inside an obstacle gives kGoalBlocked
  // A new path replaces the kept one only when it is this share shorter: enough that noise in
  // the belief (millimetres on a metre's path) never flips the side a robot passes on.
  double keep_path_gain = 0.05;
};

enum class PlanStatus {
  kDirect,        // the straight segment to the goal is free
  kPlanned,       // the tree reached the goal
  kNoPath,        // bound reached: path leads to the tree node nearest the goal
  kGoalBlocked,   // goal inside obstacles with no free point near it: stay
  kStartBlocked,  // start buried in obstacles with no free point near it: stay
};

const char* to_string(PlanStatus status);

struct PlanResult {
  PlanStatus status = PlanStatus::kDirect;
  bool start_moved = false;  // path[1] is the escape point out of an obstacle
  bool goal_moved = false;   // goal_m is the nearest free point to the asked goal
  Vec2 goal_m;               // the goal planned to
  // path.front() is the robot's position; each later segment is free (the escape segment of
  // a moved start excepted). For kNoPath it ends at the tree node nearest the goal; for the
  // blocked statuses it is the start alone.
  std::vector<Vec2> path;
  Vec2 next_waypoint_m;  // path[1], or the start when there is nowhere safe to go
  int nodes = 0;         // tree size (0 for kDirect and the blocked statuses)
  int iterations = 0;

  bool reached() const { return status == PlanStatus::kDirect || status == PlanStatus::kPlanned; }
};

// One planner per robot, kept across frames for its cache. Not copyable (OMPL objects).
class ErrtPlanner {
 public:
  ErrtPlanner(const ErrtConfig& config, sim::wire::RandomStream stream);
  ~ErrtPlanner();
  ErrtPlanner(ErrtPlanner&&) noexcept;
  ErrtPlanner& operator=(ErrtPlanner&&) noexcept;
  ErrtPlanner(const ErrtPlanner&) = delete;
  ErrtPlanner& operator=(const ErrtPlanner&) = delete;

  PlanResult plan(Vec2 start_m, Vec2 goal_m, const ObstacleSet& obstacles);

  std::span<const Vec2> cache() const;
  void clear_cache();  // and the kept path
  const ErrtConfig& config() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Greedy shortcut: from path[0], jump to the farthest later point reachable by a free
// segment. A path of fewer than three points is returned as it is.
std::vector<Vec2> simplify_path(std::span<const Vec2> path, const ObstacleSet& obstacles);

}  // namespace stp::nav
