// One-way-point detours (stp/nav/detour.h): the bend around one obstacle is free and nearly as
// short as the true shortest path, boxes are passed at their corners, and a segment that no
// single bend can clear gives nothing (the tree's case).
#include "stp/nav/detour.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/stp/nav/field_builder.h"

namespace stp::nav {
namespace {

// The shortest path of a point around one circle of radius r between a and b, both at
// distance d from the centre on opposite sides: two tangents and the arc between them.
double around_circle(double d, double r) {
  const double tangent = std::sqrt(d * d - r * r);
  const double arc = r * (3.141592653589793 - 2.0 * std::acos(r / d));
  return 2.0 * tangent + arc;
}

TEST(DetourTest, OneRobotInTheWayIsPassedCloseToTheShortestPath) {
  ObstacleSet set = testing::empty_field();
  set.circles.push_back(inflated_circle({0.0, 0.0}, 0.09, 0.09, 0.02));  // radius 0.2
  const auto d = shortest_detour({-0.8, 0.0}, {0.8, 0.0}, set, 0.005);
  ASSERT_TRUE(d.has_value());
  EXPECT_TRUE(set.segment_free({-0.8, 0.0}, d->waypoint_m));
  EXPECT_TRUE(set.segment_free(d->waypoint_m, {0.8, 0.0}));
  // A single bend cannot follow the arc, but on a robot's scale it is within a few per cent.
  EXPECT_LE(d->length_m, 1.03 * around_circle(0.8, 0.205));
  EXPECT_GT(d->length_m, around_circle(0.8, 0.2));
}

TEST(DetourTest, TheBendIsOnTheSideWithRoom) {
  ObstacleSet set = testing::empty_field();
  set.circles.push_back(inflated_circle({0.0, 0.05}, 0.09, 0.09, 0.02));
  // Overlapping the first: no gap between them, so the -y way round is much longer.
  set.circles.push_back(inflated_circle({0.0, -0.3}, 0.09, 0.09, 0.02));
  const auto d = shortest_detour({-0.8, 0.0}, {0.8, 0.0}, set, 0.005);
  ASSERT_TRUE(d.has_value());
  EXPECT_GT(d->waypoint_m.y, 0.2);
}

TEST(DetourTest, ADefenseAreaIsPassedAtItsCorner) {
  ObstacleSet set = testing::empty_field();
  set.boxes.push_back(defense_area({}, -1, testing::kRobotRadius, 0.05));
  const Box& box = set.boxes.back();
  // From beside the goal across the area's corner to the field.
  const auto d = shortest_detour({-1.2, 0.9}, {-0.8, -0.3}, set, 0.005);
  ASSERT_TRUE(d.has_value());
  EXPECT_NEAR(d->waypoint_m.x, box.max_m.x + 0.005, 1e-12);
  EXPECT_NEAR(d->waypoint_m.y, box.max_m.y + 0.005, 1e-12);
  // Across the whole area needs two bends: not a single one.
  EXPECT_FALSE(shortest_detour({-1.2, 0.9}, {-1.2, -0.9}, set, 0.005).has_value());
}

TEST(DetourTest, AWallOfRobotsNeedsTheTree) {
  ObstacleSet set = testing::empty_field();
  for (double y = -1.0; y <= 1.0; y += 0.3)
    set.circles.push_back(inflated_circle({0.0, y}, 0.09, 0.09, 0.02));
  set.circles.push_back(inflated_circle({0.3, 0.0}, 0.09, 0.09, 0.02));
  EXPECT_FALSE(shortest_detour({-0.8, 0.0}, {0.8, 0.0}, set, 0.005).has_value());
}

TEST(DetourTest, AStartInsideTheObstacleHasNoTangent) {
  ObstacleSet set = testing::empty_field();
  set.circles.push_back({{0.0, 0.0}, 0.3});
  EXPECT_FALSE(shortest_detour({-0.1, 0.0}, {0.8, 0.0}, set, 0.005).has_value());
}

}  // namespace
}  // namespace stp::nav
