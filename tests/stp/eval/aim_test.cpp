// Aim evaluation (stp/eval/aim.cpp, paper section 4.3): on hand-drawn geometries the open
// angles, the chosen target and the hysteresis match values computed here with atan2 and asin.
#include "stp/eval/aim.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace stp::eval {
namespace {

constexpr double kTol = 1e-9;
// A goal mouth 700 mm wide, 1 m in front of the kicker at the origin.
const Segment kGoal{{1.0, 0.35}, {1.0, -0.35}};
const Vec2 kKicker{0.0, 0.0};

// The shadow of a disc seen from the origin: its centre's angle -+ asin(r / d).
double shadow_lo(Circle c) {
  return std::atan2(c.centre_m.y, c.centre_m.x) - std::asin(c.radius_m / c.centre_m.norm());
}
double shadow_hi(Circle c) {
  return std::atan2(c.centre_m.y, c.centre_m.x) + std::asin(c.radius_m / c.centre_m.norm());
}

TEST(AimTest, NoObstacleGivesTheWholeGoalAndItsCentre) {
  const AimConfig config;
  const auto r = aim(kKicker, kGoal, {}, config);
  ASSERT_TRUE(r);
  const double half = std::atan(0.35);
  EXPECT_NEAR(r->interval.lo_rad, -half, kTol);
  EXPECT_NEAR(r->interval.hi_rad, half, kTol);
  EXPECT_NEAR(r->width_rad, 2 * half, kTol);
  EXPECT_NEAR(r->span_rad, 2 * half, kTol);
  EXPECT_NEAR(r->direction_rad, 0.0, kTol);
  EXPECT_NEAR(r->target_m.x, 1.0, kTol);
  EXPECT_NEAR(r->target_m.y, 0.0, kTol);
  EXPECT_NEAR(r->score, std::erf(2 * half / (2 * std::numbers::sqrt2 * 0.03)), kTol);
  EXPECT_FALSE(r->kept_previous);
}

TEST(AimTest, OneObstacleInFrontLeavesTwoIntervalsAndTheLargerIsChosen) {
  const Circle robot{{0.6, 0.08}, 0.05};
  const std::vector<Circle> obstacles{robot};
  const double half = std::atan(0.35);
  const auto open = open_intervals(kKicker, kGoal, obstacles);
  ASSERT_EQ(open.size(), 2u);
  EXPECT_NEAR(open[0].lo_rad, -half, kTol);
  EXPECT_NEAR(open[0].hi_rad, shadow_lo(robot), kTol);
  EXPECT_NEAR(open[1].lo_rad, shadow_hi(robot), kTol);
  EXPECT_NEAR(open[1].hi_rad, half, kTol);

  const auto r = aim(kKicker, kGoal, obstacles);
  ASSERT_TRUE(r);
  const double centre = 0.5 * (-half + shadow_lo(robot));
  EXPECT_NEAR(r->direction_rad, centre, kTol);
  EXPECT_NEAR(r->width_rad, shadow_lo(robot) + half, kTol);
  EXPECT_NEAR(r->target_m.x, 1.0, kTol);
  EXPECT_NEAR(r->target_m.y, std::tan(centre), kTol);
  EXPECT_NEAR(r->width_rad / r->span_rad, (shadow_lo(robot) + half) / (2 * half), kTol);
}

TEST(AimTest, SeveralObstaclesAreClippedMergedAndSwept) {
  const Circle a{{0.5, -0.2}, 0.09};                // covers the lower post
  const Circle b{{0.7, 0.1}, 0.09};                 // overlaps c's shadow
  const Circle c{{0.62, 0.16}, 0.05};               // leaves a sliver at the upper post
  const Circle d{{0.4, 0.3}, 0.06};                 // shadows only directions outside the goal
  const std::vector<Circle> obstacles{d, c, a, b};  // order of the input does not matter
  const auto open = open_intervals(kKicker, kGoal, obstacles);
  ASSERT_EQ(open.size(), 2u);
  EXPECT_NEAR(open[0].lo_rad, shadow_hi(a), kTol);
  EXPECT_NEAR(open[0].hi_rad, shadow_lo(b), kTol);
  EXPECT_NEAR(open[1].lo_rad, shadow_hi(c), kTol);
  EXPECT_NEAR(open[1].hi_rad, std::atan(0.35), kTol);
  const auto r = aim(kKicker, kGoal, obstacles);
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->direction_rad, 0.5 * (shadow_hi(a) + shadow_lo(b)), kTol);
}

TEST(AimTest, FullyBlockedGoalGivesNothing) {
  const std::vector<Circle> wall{{{0.3, 0.0}, 0.2}};
  EXPECT_TRUE(open_intervals(kKicker, kGoal, wall).empty());
  EXPECT_FALSE(aim(kKicker, kGoal, wall));
}

TEST(AimTest, DegenerateGeometriesGiveNothing) {
  // An obstacle covering the kicker blocks every ray.
  const std::vector<Circle> on_kicker{{{0.05, 0.0}, 0.09}};
  EXPECT_FALSE(aim(kKicker, kGoal, on_kicker));
  // A kicker on the goal's line, beside it or on it, sees no angular span.
  EXPECT_FALSE(aim({1.0, 1.0}, kGoal, {}));
  EXPECT_FALSE(aim({1.0, 0.1}, kGoal, {}));
  EXPECT_FALSE(aim({1.0, 0.35}, kGoal, {}));
}

TEST(AimTest, ObstaclesBehindTheKickerOrBeyondTheGoalBlockNothing) {
  const std::vector<Circle> behind{{{-0.3, 0.0}, 0.2}};
  const std::vector<Circle> in_goal_box{{{1.15, 0.0}, 0.09}};
  for (const auto& obstacles : {behind, in_goal_box}) {
    const auto r = aim(kKicker, kGoal, obstacles);
    ASSERT_TRUE(r);
    EXPECT_NEAR(r->width_rad, 2 * std::atan(0.35), kTol);
  }
  // A robot straddling the goal line still blocks.
  const std::vector<Circle> on_line{{{1.05, 0.0}, 0.09}};
  EXPECT_EQ(open_intervals(kKicker, kGoal, on_line).size(), 2u);
}

TEST(AimTest, GoalBehindThePiSeamKeepsOneInterval) {
  // Our goal seen by an opponent attacking -x: the span straddles +-pi.
  const Segment goal{{-1.0, -0.35}, {-1.0, 0.35}};
  const auto r = aim(kKicker, goal, {});
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->interval.lo_rad, std::numbers::pi - std::atan(0.35), kTol);
  EXPECT_NEAR(r->interval.hi_rad, std::numbers::pi + std::atan(0.35), kTol);
  EXPECT_NEAR(std::abs(r->direction_rad), std::numbers::pi, kTol);
  EXPECT_NEAR(r->target_m.x, -1.0, kTol);
  EXPECT_NEAR(r->target_m.y, 0.0, kTol);
}

TEST(AimTest, HysteresisKeepsAStillOpenSlightlyNarrowerChoice) {
  const Circle robot{{0.6, 0.01}, 0.05};
  const std::vector<Circle> obstacles{robot};
  const double half = std::atan(0.35);
  const double lower = shadow_lo(robot) + half, upper = half - shadow_hi(robot);
  ASSERT_GT(lower, upper);
  ASSERT_LT(lower - upper, AimConfig{}.hysteresis_rad);

  const auto fresh = aim(kKicker, kGoal, obstacles);
  ASSERT_TRUE(fresh);
  EXPECT_NEAR(fresh->width_rad, lower, kTol);
  EXPECT_FALSE(fresh->kept_previous);

  const auto kept = aim(kKicker, kGoal, obstacles, {}, Vec2{1.0, 0.2});
  ASSERT_TRUE(kept);
  EXPECT_TRUE(kept->kept_previous);
  EXPECT_NEAR(kept->width_rad, upper, kTol);
  EXPECT_NEAR(kept->direction_rad, 0.5 * (shadow_hi(robot) + half), kTol);

  // Without the margin the wider interval wins again.
  AimConfig strict;
  strict.hysteresis_rad = 0.0;
  EXPECT_NEAR(aim(kKicker, kGoal, obstacles, strict, Vec2{1.0, 0.2})->width_rad, lower, kTol);
}

TEST(AimTest, HysteresisDropsAClosedOrMuchNarrowerChoice) {
  // A second robot closes the direction of the previous target.
  const Circle robot{{0.6, 0.01}, 0.05};
  const Circle closer{{0.8, 0.2}, 0.1};
  const std::vector<Circle> closed{robot, closer};
  const auto r = aim(kKicker, kGoal, closed, {}, Vec2{1.0, 0.2});
  ASSERT_TRUE(r);
  EXPECT_FALSE(r->kept_previous);
  EXPECT_NEAR(r->width_rad, shadow_lo(robot) + std::atan(0.35), kTol);

  // Still open but narrower than the best by more than the margin.
  const std::vector<Circle> offset{{{0.6, 0.08}, 0.05}};
  const auto wide = aim(kKicker, kGoal, offset, {}, Vec2{1.0, 0.28});
  ASSERT_TRUE(wide);
  EXPECT_FALSE(wide->kept_previous);
  EXPECT_LT(wide->direction_rad, 0.0);
}

TEST(AimTest, EqualIntervalsAreBrokenTowardTheFirstCounterClockwise) {
  const std::vector<Circle> centred{{{0.6, 0.0}, 0.05}};
  const auto r = aim(kKicker, kGoal, centred);
  ASSERT_TRUE(r);
  EXPECT_LT(r->direction_rad, 0.0);
  EXPECT_EQ(*r, *aim(kKicker, kGoal, centred));
}

}  // namespace
}  // namespace stp::eval
