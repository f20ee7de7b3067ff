// Lane defense (stp/eval/defend_lane.cpp, paper section 4.3): the defender stays on the lane,
// at the point nearest the ball while it is still, and toward its crossing as it comes.
#include "stp/eval/defend_lane.h"

#include <gtest/gtest.h>

#include <cmath>

namespace stp::eval {
namespace {

constexpr double kTol = 1e-12;
const Segment kLane{{-0.5, -0.5}, {0.5, 0.5}};

BallState ball_at(Vec2 pos, Vec2 vel = {}) {
  BallState b;
  b.pos_m = pos;
  b.vel_mps = vel;
  b.pos_cov_m2 = {1e-6, 0.0, 1e-6};
  b.vel_cov_m2ps2 = {1e-4, 0.0, 1e-4};
  return b;
}

TEST(DefendLaneTest, StillBallGivesTheLanesNearestPoint) {
  const auto d = defend_lane(kLane, ball_at({-0.2, 0.6}), {});
  ASSERT_TRUE(d);
  EXPECT_FALSE(d->blend.intercept);
  EXPECT_NEAR(d->target_m.x, 0.2, kTol);
  EXPECT_NEAR(d->target_m.y, 0.2, kTol);
  const double sigma = 0.25 * std::sqrt(2.0);
  EXPECT_NEAR(d->blend.static_kick.variance_m2, sigma * sigma, kTol);
}

TEST(DefendLaneTest, StillBallBeyondAnEndGivesThatEnd) {
  const auto d = defend_lane(kLane, ball_at({1.0, 2.0}), {});
  ASSERT_TRUE(d);
  EXPECT_NEAR(d->target_m.x, 0.5, kTol);
  EXPECT_NEAR(d->target_m.y, 0.5, kTol);
}

TEST(DefendLaneTest, MovingBallPullsTheTargetAlongTheLaneTowardItsCrossing) {
  // From (-0.2, 0.6) straight down: it crosses the lane at (-0.2, -0.2).
  const auto still = defend_lane(kLane, ball_at({-0.2, 0.6}), {});
  const auto moving = defend_lane(kLane, ball_at({-0.2, 0.6}, {0.0, -3.0}), {});
  ASSERT_TRUE(still && moving && moving->blend.intercept);
  const Vec2 t = moving->target_m;
  EXPECT_NEAR((kLane.b - kLane.a).cross(t - kLane.a), 0.0, kTol);  // on the lane's line
  EXPECT_GE(t.x, -0.5);
  EXPECT_LE(t.x, 0.5);
  EXPECT_LT(t.x, still->target_m.x);
  EXPECT_GT(t.x, -0.2);
  EXPECT_NEAR(moving->blend.intercept->mean_m, 0.3 * std::sqrt(2.0), 1e-9);
  EXPECT_GT(moving->blend.intercept_weight, 0.5);
}

TEST(DefendLaneTest, DegenerateLaneGivesNothing) {
  EXPECT_FALSE(defend_lane({{0.1, 0.1}, {0.1, 0.1}}, ball_at({0.0, 0.0}), {}));
}

}  // namespace
}  // namespace stp::eval
