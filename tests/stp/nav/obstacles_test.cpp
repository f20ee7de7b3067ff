// Exact point and segment tests of the obstacle set (stp/nav/obstacles.h).
#include "stp/nav/obstacles.h"

#include <gtest/gtest.h>

#include "tests/stp/nav/field_builder.h"

namespace stp::nav {
namespace {

TEST(ObstaclesTest, SegmentCircleIsExact) {
  const Circle c{{0.0, 0.0}, 0.2};
  EXPECT_TRUE(segment_enters_circle({-1.0, 0.19}, {1.0, 0.19}, c));
  EXPECT_FALSE(segment_enters_circle({-1.0, 0.2}, {1.0, 0.2}, c));  // tangent: free
  EXPECT_FALSE(segment_enters_circle({0.3, 0.0}, {1.0, 0.0}, c));   // ends short of it
  EXPECT_TRUE(segment_enters_circle({0.0, 0.0}, {0.0, 0.0}, c));    // a point inside
}

TEST(ObstaclesTest, SegmentBoxIsExact) {
  const Box b{{0.0, 0.0}, {1.0, 0.5}};
  EXPECT_TRUE(segment_enters_box({-1.0, 0.25}, {2.0, 0.25}, b));
  EXPECT_TRUE(segment_enters_box({-0.5, 1.0}, {1.0, -0.2}, b));  // cuts a corner
  EXPECT_FALSE(segment_enters_box({-1.0, 0.5}, {2.0, 0.5}, b));  // along an edge
  EXPECT_FALSE(segment_enters_box({-1.0, 1.0}, {0.0, 2.0}, b));
  EXPECT_TRUE(segment_enters_box({0.2, 0.2}, {0.3, 0.3}, b));  // wholly inside
}

TEST(ObstaclesTest, BoundsAreWalls) {
  const ObstacleSet set = testing::empty_field();
  EXPECT_FALSE(set.blocked({1.3, 1.0}));
  EXPECT_TRUE(set.blocked({1.35, 0.0}));
  EXPECT_FALSE(set.segment_free({0.0, 0.0}, {1.4, 0.0}));
}

TEST(ObstaclesTest, NearestFreeLeavesByTheShortestWay) {
  ObstacleSet set = testing::empty_field();
  set.circles.push_back({{0.0, 0.0}, 0.2});
  const auto p = set.nearest_free({0.15, 0.0}, 0.3, 0.005);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->x, 0.205, 1e-12);
  EXPECT_NEAR(p->y, 0.0, 1e-12);
  // Pushed out of one circle into a neighbour, then out of both.
  set.circles.push_back({{0.35, 0.0}, 0.2});
  const auto q = set.nearest_free({0.15, 0.0}, 0.5, 0.005);
  ASSERT_TRUE(q);
  EXPECT_FALSE(set.blocked(*q));
  EXPECT_FALSE(set.nearest_free({0.0, 0.0}, 0.1, 0.005));  // too deep for the allowed shift
}

TEST(ObstaclesTest, SlideVelocityDropsOnlyTheWayDeeperIn) {
  ObstacleSet set;
  set.bounds = {{-1.0, -1.0}, {1.0, 1.0}};
  set.circles.push_back({{0.0, 0.0}, 0.2});
  // Inside the circle, 0.1 to its right: the push toward its centre goes, the rest stays.
  const Vec2 v = slide_velocity(set, {0.1, 0.0}, {-1.0, 0.5});
  EXPECT_NEAR(v.x, 0.0, 1e-12);
  EXPECT_NEAR(v.y, 0.5, 1e-12);
  EXPECT_NEAR(slide_velocity(set, {0.1, 0.0}, {1.0, 0.5}).x, 1.0, 1e-12);  // out: kept
  // Outside the circle: untouched; past the bounds: no further out.
  EXPECT_NEAR(slide_velocity(set, {0.5, 0.0}, {-1.0, 0.0}).x, -1.0, 1e-12);
  const Vec2 past = slide_velocity(set, {0.5, 1.02}, {0.3, 0.4});
  EXPECT_NEAR(past.y, 0.0, 1e-12);
  EXPECT_NEAR(past.x, 0.3, 1e-12);
  // Inside a box: not deeper through its nearest face.
  set.boxes.push_back({{0.6, -0.2}, {1.2, 0.2}});
  EXPECT_NEAR(slide_velocity(set, {0.62, 0.0}, {0.5, 0.1}).x, 0.0, 1e-12);
}

TEST(ObstaclesTest, DefenseAreaCoversTheAreaGrownByOurRadius) {
  const sim::wire::FieldGeometry field;
  const Box own = defense_area(field, -1, 0.09, 0.0);
  ObstacleSet set = testing::empty_field();
  set.boxes.push_back(own);
  EXPECT_TRUE(set.blocked({-1.2, 0.0}));
  EXPECT_TRUE(set.blocked({-1.4 + 0.25 + 0.08, 0.5 + 0.08}));
  EXPECT_FALSE(set.blocked({-1.4 + 0.25 + 0.1, 0.0}));
  EXPECT_FALSE(set.blocked({1.2, 0.0}));  // the other end is free
}

}  // namespace
}  // namespace stp::nav
