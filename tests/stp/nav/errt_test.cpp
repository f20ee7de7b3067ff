// ERRT queries on seeded fields (stp/nav/errt.h): collision-free paths, determinism, the
// blocked cases and the straight-line case.
#include "stp/nav/errt.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "stp/nav/detour.h"

#include "tests/stp/nav/field_builder.h"

namespace stp::nav {
namespace {

using sim::wire::RandomStream;

RandomStream stream(std::uint64_t seed = 7) {
  return RandomStream(seed, "errt-test");
}

// Independent of ObstacleSet::segment_free: every segment against every inflated circle and
// box, by distance, and every point inside the bounds.
void expect_clear(const PlanResult& r, const ObstacleSet& set, std::size_t first_segment = 0) {
  for (std::size_t i = first_segment; i + 1 < r.path.size(); ++i) {
    const Vec2 a = r.path[i], b = r.path[i + 1];
    for (const Circle& c : set.circles) {
      EXPECT_GE(segment_point_distance(a, b, c.centre_m), c.radius_m - 1e-9) << "segment " << i;
    }
    for (const Box& box : set.boxes) EXPECT_FALSE(segment_enters_box(a, b, box));
  }
  for (std::size_t i = first_segment; i < r.path.size(); ++i) {
    const Vec2 p = r.path[i];
    EXPECT_TRUE(p.x >= set.bounds.min_m.x && p.x <= set.bounds.max_m.x &&
                p.y >= set.bounds.min_m.y && p.y <= set.bounds.max_m.y);
  }
}

// A free point of the field, drawn from `rng`.
Vec2 free_point(const ObstacleSet& set, RandomStream& rng) {
  for (;;) {
    const Vec2 p{rng.uniform(set.bounds.min_m.x, set.bounds.max_m.x),
                 rng.uniform(set.bounds.min_m.y, set.bounds.max_m.y)};
    if (!set.blocked(p)) return p;
  }
}

TEST(ErrtTest, StraightLineWhenNothingIsInTheWay) {
  ErrtPlanner planner({}, stream());
  const PlanResult r = planner.plan({-1.0, 0.0}, {1.0, 0.5}, testing::empty_field());
  EXPECT_EQ(r.status, PlanStatus::kDirect);
  ASSERT_EQ(r.path.size(), 2u);
  EXPECT_EQ(r.next_waypoint_m, (Vec2{1.0, 0.5}));
}

TEST(ErrtTest, PathsAvoidEveryObstacleInRandomFields) {
  ErrtPlanner planner({}, stream());
  RandomStream rng(11, "errt-test-queries");
  int reached = 0, total = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    ObstacleSet set = testing::random_field(seed, 10);
    if (seed % 4 == 0) set.boxes.push_back(defense_area({}, -1, testing::kRobotRadius, 0.02));
    const Vec2 start = free_point(set, rng), goal = free_point(set, rng);
    const PlanResult r = planner.plan(start, goal, set);
    ++total;
    ASSERT_FALSE(r.path.empty());
    EXPECT_EQ(r.path.front(), start);
    EXPECT_FALSE(r.start_moved);
    expect_clear(r, set);
    if (r.reached()) {
      ++reached;
      EXPECT_EQ(r.path.back(), goal);
    } else {
      EXPECT_EQ(r.status, PlanStatus::kNoPath);  // a goal walled in by robots: possible
    }
  }
  EXPECT_GE(reached, total * 95 / 100);
}

TEST(ErrtTest, SameSeedSameInputsSamePath) {
  const ObstacleSet set = testing::crowded_field();
  ErrtPlanner a({}, stream(42)), b({}, stream(42));
  for (int frame = 0; frame < 5; ++frame) {  // the cache evolves identically too
    const PlanResult ra = a.plan({-1.2, 0.05}, {1.2, -0.05}, set);
    const PlanResult rb = b.plan({-1.2, 0.05}, {1.2, -0.05}, set);
    EXPECT_EQ(ra.status, PlanStatus::kPlanned);
    EXPECT_EQ(ra.path, rb.path);
    EXPECT_EQ(ra.nodes, rb.nodes);
  }
  ErrtPlanner c({}, stream(43));
  const PlanResult first_a = ErrtPlanner({}, stream(42)).plan({-1.2, 0.05}, {1.2, -0.05}, set);
  EXPECT_NE(c.plan({-1.2, 0.05}, {1.2, -0.05}, set).path, first_a.path);
}

TEST(ErrtTest, CacheMakesReplanningCheaper) {
  const ObstacleSet set = testing::crowded_field();
  ErrtPlanner planner({}, stream());
  const PlanResult cold = planner.plan({-1.2, 0.05}, {1.2, -0.05}, set);
  ASSERT_TRUE(cold.reached());
  EXPECT_FALSE(planner.cache().empty());
  int warm_nodes = 0;
  for (int i = 0; i < 20; ++i) {
    const PlanResult warm = planner.plan({-1.2, 0.05}, {1.2, -0.05}, set);
    ASSERT_TRUE(warm.reached());
    expect_clear(warm, set);
    warm_nodes += warm.nodes;
  }
  EXPECT_LT(warm_nodes / 20, cold.nodes + 1);
}

TEST(ErrtTest, GoalInsideARobotMovesToTheNearestFreePoint) {
  ObstacleSet set = testing::empty_field();
  set.circles.push_back(inflated_circle({0.5, 0.0}, 0.09, 0.09, 0.02));  // radius 0.2
  ErrtPlanner planner({}, stream());
  const PlanResult r = planner.plan({-1.0, 0.0}, {0.45, 0.0}, set);
  EXPECT_TRUE(r.reached());
  EXPECT_TRUE(r.goal_moved);
  EXPECT_NEAR(r.goal_m.x, 0.5 - 0.205, 1e-9);
  EXPECT_FALSE(set.blocked(r.goal_m));
  expect_clear(r, set);
}

TEST(ErrtTest, BlockedGoalIsAClearFailureWithAStopCommand) {
  ObstacleSet set = testing::empty_field();
  set.circles.push_back({{0.5, 0.0}, 0.5});
  ErrtConfig config;
  config.max_goal_shift_m = 0.3;
  ErrtPlanner planner(config, stream());
  const PlanResult r = planner.plan({-1.0, 0.0}, {0.5, 0.0}, set);
  EXPECT_EQ(r.status, PlanStatus::kGoalBlocked);
  EXPECT_EQ(r.next_waypoint_m, (Vec2{-1.0, 0.0}));  // stay
  config.move_blocked_goal = false;
  ErrtPlanner strict(config, stream());
  EXPECT_EQ(strict.plan({-1.0, 0.0}, {0.2, 0.0}, set).status, PlanStatus::kGoalBlocked);
}

TEST(ErrtTest, UnreachableGoalIsNoPathTowardTheNearestNode) {
  // A free goal fenced in by a ring of robots.
  ObstacleSet set = testing::empty_field();
  for (int k = 0; k < 12; ++k) {
    const double a = k * 2.0 * 3.141592653589793 / 12;
    set.circles.push_back({{0.6 + 0.3 * std::cos(a), 0.3 * std::sin(a)}, 0.12});
  }
  ErrtPlanner planner({}, stream());
  const PlanResult r = planner.plan({-1.0, 0.0}, {0.6, 0.0}, set);
  EXPECT_EQ(r.status, PlanStatus::kNoPath);
  expect_clear(r, set);
  EXPECT_LT((r.path.back() - Vec2{0.6, 0.0}).norm(), 0.6);  // got as near as the fence
}

TEST(ErrtTest, StartInsideARobotEscapesFirst) {
  ObstacleSet set = testing::crowded_field();
  const Vec2 start{-0.6, 0.1};  // inside the robot at (-0.6, 0)
  ErrtPlanner planner({}, stream());
  const PlanResult r = planner.plan(start, {1.2, 0.0}, set);
  EXPECT_TRUE(r.start_moved);
  EXPECT_TRUE(r.reached());
  ASSERT_GE(r.path.size(), 3u);
  EXPECT_EQ(r.path.front(), start);
  EXPECT_FALSE(set.blocked(r.path[1]));
  EXPECT_NEAR((r.path[1] - Vec2{-0.6, 0.0}).norm(), 0.2 + 0.005, 1e-9);
  EXPECT_EQ(r.next_waypoint_m, r.path[1]);
  expect_clear(r, set, 1);  // all but the escape move
}

TEST(ErrtTest, BuriedStartStays) {
  ObstacleSet set = testing::empty_field();
  set.circles.push_back({{0.0, 0.0}, 0.5});
  ErrtPlanner planner({}, stream());
  const PlanResult r = planner.plan({0.0, 0.0}, {1.0, 0.8}, set);
  EXPECT_EQ(r.status, PlanStatus::kStartBlocked);
  EXPECT_EQ(r.next_waypoint_m, (Vec2{0.0, 0.0}));
}

TEST(ErrtTest, SimplifyJumpsToTheFarthestReachablePoint) {
  const ObstacleSet set = testing::empty_field();
  const std::vector<Vec2> zigzag{{0, 0}, {0.1, 0.1}, {0.2, 0}, {0.3, 0.1}, {0.4, 0}};
  EXPECT_EQ(simplify_path(zigzag, set), (std::vector<Vec2>{{0, 0}, {0.4, 0}}));
}

// Two robots side by side across the way, the goal behind them: the shortest bends pass
// either outside pair member, equally long. Replanning each frame with the goal jittering by
// belief noise must not flip the side (the robot would stall between them).
TEST(ErrtTest, TheKeptPathHoldsItsSideAgainstNoise) {
  ObstacleSet set = testing::empty_field();
  set.circles.push_back(inflated_circle({0.0, 0.1}, 0.09, 0.09, 0.02));
  set.circles.push_back(inflated_circle({0.0, -0.1}, 0.09, 0.09, 0.02));
  ErrtPlanner planner({}, stream());
  RandomStream noise(3, "errt-test-noise");
  std::optional<bool> side;
  for (int frame = 0; frame < 30; ++frame) {
    const Vec2 goal{0.8 + noise.normal(0.0, 0.003), noise.normal(0.0, 0.003)};
    const PlanResult r = planner.plan({-0.8, 0.0}, goal, set);
    ASSERT_EQ(r.status, PlanStatus::kPlanned);
    expect_clear(r, set);
    const bool left = r.next_waypoint_m.y > 0.0;
    if (side) {
      EXPECT_EQ(*side, left) << "frame " << frame;
    }
    side = left;
  }
}

// A point robot that follows its plan frame after frame (6 cm a frame toward the next
// way-point) through random fields of robots gets there along a path close to the first
// plan's length: replanning neither swings out of the way nor dithers.
TEST(ErrtTest, FollowingThePlansFrameByFrameTakesAShortRoute) {
  ErrtPlanner planner({}, stream());
  RandomStream rng(23, "errt-test-follow");
  int trips = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const ObstacleSet set = testing::random_field(seed, 8);
    planner.clear_cache();
    const Vec2 start = free_point(set, rng), goal = free_point(set, rng);
    if (set.segment_free(start, goal)) continue;
    const PlanResult first = planner.plan(start, goal, set);
    if (!first.reached()) continue;
    double planned = 0.0;
    for (std::size_t i = 0; i + 1 < first.path.size(); ++i)
      planned += (first.path[i + 1] - first.path[i]).norm();
    Vec2 at = start;
    double travelled = 0.0;
    int frame = 0;
    for (; frame < 200 && (goal - at).norm() > 0.01; ++frame) {
      const Vec2 to = planner.plan(at, goal, set).next_waypoint_m - at;
      const Vec2 step = to.norm() > 0.06 ? to * (0.06 / to.norm()) : to;
      at = at + step;
      travelled += step.norm();
    }
    EXPECT_LT(frame, 200) << "seed " << seed;
    EXPECT_LE(travelled, 1.1 * planned + 0.02) << "seed " << seed;
    ++trips;
  }
  EXPECT_GE(trips, 10);
}

// Among random fields, the planned path is never much longer than the shortest single bend
// when one exists.
TEST(ErrtTest, PlannedPathsAreNoLongerThanTheBestSingleBend) {
  ErrtPlanner planner({}, stream());
  RandomStream rng(19, "errt-test-bends");
  int compared = 0;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    const ObstacleSet set = testing::random_field(seed, 6);
    planner.clear_cache();
    const Vec2 start = free_point(set, rng), goal = free_point(set, rng);
    if (set.segment_free(start, goal)) continue;
    const auto bend = shortest_detour(start, goal, set, planner.config().clear_m);
    if (!bend) continue;
    const PlanResult r = planner.plan(start, goal, set);
    ASSERT_TRUE(r.reached());
    double length = 0.0;
    for (std::size_t i = 0; i + 1 < r.path.size(); ++i)
      length += (r.path[i + 1] - r.path[i]).norm();
    EXPECT_LE(length, bend->length_m + 1e-9) << "seed " << seed;
    ++compared;
  }
  EXPECT_GE(compared, 20);
}

}  // namespace
}  // namespace stp::nav
