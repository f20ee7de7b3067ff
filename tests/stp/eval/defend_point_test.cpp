// Point defense (stp/eval/defend_point.cpp, paper section 4.3): on the line from the guarded
// point to the threat, at the requested distance.
#include "stp/eval/defend_point.h"

#include <gtest/gtest.h>

namespace stp::eval {
namespace {

constexpr double kTol = 1e-12;
const Vec2 kGoalCentre{-1.4, 0.0};

TEST(DefendPointTest, StandsAtMaxDistanceOnTheBallLine) {
  const Vec2 ball{-0.2, 0.9};  // 1.5 m away: 0.8 along x, 0.6 along y per metre
  const auto d = defend_point(kGoalCentre, ball, 0.2, 0.5);
  ASSERT_TRUE(d);
  EXPECT_NEAR(d->radius_m, 0.5, kTol);
  EXPECT_NEAR(d->target_m.x, -1.4 + 0.5 * 0.8, kTol);
  EXPECT_NEAR(d->target_m.y, 0.5 * 0.6, kTol);
  EXPECT_NEAR((ball - kGoalCentre).cross(d->target_m - kGoalCentre), 0.0, kTol);
}

TEST(DefendPointTest, KeepsItsStandOffFromANearBall) {
  const Vec2 ball{-1.0, 0.0};
  const auto d = defend_point(kGoalCentre, ball, 0.2, 0.5, 0.1);
  ASSERT_TRUE(d);
  EXPECT_NEAR(d->radius_m, 0.3, kTol);
  EXPECT_NEAR(d->target_m.x, -1.1, kTol);
  EXPECT_NEAR(d->target_m.y, 0.0, kTol);
}

TEST(DefendPointTest, NoRoomOrNoDirectionGivesNothing) {
  EXPECT_FALSE(defend_point(kGoalCentre, {-1.3, 0.0}, 0.2, 0.5, 0.0));
  EXPECT_FALSE(defend_point(kGoalCentre, {-1.15, 0.0}, 0.2, 0.5, 0.1));
  EXPECT_FALSE(defend_point(kGoalCentre, kGoalCentre, 0.0, 0.5));
}

}  // namespace
}  // namespace stp::eval
