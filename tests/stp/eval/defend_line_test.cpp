// Line defense (stp/eval/defend_line.cpp, paper section 4.3): a still ball puts the defender
// where blocking either end takes equal time; a ball rolling toward the line pulls it, more the
// faster the ball, toward the predicted crossing.
#include "stp/eval/defend_line.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace stp::eval {
namespace {

constexpr double kTol = 1e-12;
// Our goal mouth at x = -1.4, from its left post (seen from the field) to its right.
const Segment kGoal{{-1.4, 0.35}, {-1.4, -0.35}};

BallState still_ball(Vec2 pos) {
  BallState b;
  b.pos_m = pos;
  b.pos_cov_m2 = {1e-6, 0.0, 1e-6};
  b.vel_cov_m2ps2 = {1e-4, 0.0, 1e-4};
  return b;
}

TEST(DefendLineTest, StillCentredBallPutsTheDefenderOnTheGoalsCentre) {
  const auto d = defend_line(kGoal, 0.0, still_ball({0.0, 0.0}), {});
  ASSERT_TRUE(d);
  EXPECT_EQ(d->line, kGoal);
  EXPECT_FALSE(d->blend.intercept);
  EXPECT_EQ(d->blend.intercept_weight, 0.0);
  EXPECT_NEAR(d->target_m.x, -1.4, kTol);
  EXPECT_NEAR(d->target_m.y, 0.0, kTol);
}

TEST(DefendLineTest, StillBallToTheSideEqualisesTheTimesToBlockEitherEnd) {
  const Vec2 ball{-0.4, 0.5};
  const auto d = defend_line(kGoal, 0.0, still_ball(ball), {});
  ASSERT_TRUE(d);
  // By hand: the robot (0.09 m) blocks the shot at post i from R / sin(theta_i) inside it,
  // and stands where its distances to those points are in the ratio of the ball's.
  const Vec2 s1 = ball - kGoal.a, s2 = ball - kGoal.b;
  const double o1 = 0.09 * s1.norm() / s1.x, o2 = 0.09 * s2.norm() / s2.x;
  const Vec2 q1{-1.4, 0.35 - o1}, q2{-1.4, -0.35 + o2};
  const double d1 = (ball - q1).norm(), d2 = (ball - q2).norm();
  const double y = q1.y - (q1.y - q2.y) * d1 / (d1 + d2);
  EXPECT_NEAR(d->target_m.x, -1.4, kTol);
  EXPECT_NEAR(d->target_m.y, y, kTol);
  EXPECT_GT(d->target_m.y, 0.0);
  const double sigma = 0.25 * (q1.y - q2.y);
  EXPECT_NEAR(d->blend.static_kick.variance_m2, sigma * sigma, kTol);
}

TEST(DefendLineTest, StillBallIsFollowedLaterally) {
  double last = -1.0;
  for (double y = -0.8; y <= 0.8; y += 0.1) {
    const auto d = defend_line(kGoal, 0.0, still_ball({-0.5, y}), {});
    ASSERT_TRUE(d);
    EXPECT_GT(d->target_m.y, last) << y;
    EXPECT_LE(std::abs(d->target_m.y), 0.35);
    last = d->target_m.y;
  }
}

TEST(DefendLineTest, FasterBallTowardTheLinePullsTheDefenderToTheCrossing) {
  const Vec2 ball{-0.4, 0.3};
  const Vec2 crossing{-1.4, -0.2};
  const Vec2 dir = (crossing - ball) / (crossing - ball).norm();
  const double static_y = defend_line(kGoal, 0.0, still_ball(ball), {})->target_m.y;
  double last_y = static_y, last_weight = 0.0;
  int intercepting = 0;
  for (double speed = 0.2; speed <= 6.0; speed += 0.2) {
    BallState b = still_ball(ball);
    b.vel_mps = dir * speed;
    const auto d = defend_line(kGoal, 0.0, b, {});
    ASSERT_TRUE(d);
    EXPECT_LE(d->target_m.y, last_y + kTol) << speed;
    EXPECT_GE(d->blend.intercept_weight, last_weight) << speed;
    EXPECT_GE(d->target_m.y, crossing.y) << speed;
    if (d->blend.intercept) {
      ++intercepting;
      EXPECT_NEAR(d->blend.intercept->mean_m, 0.35 - crossing.y, 1e-9);
      EXPECT_LT(d->target_m.y, last_y) << speed;  // strictly, once the ball reaches the line
    } else {
      EXPECT_NEAR(d->target_m.y, static_y, kTol) << speed;  // stops short: nothing to intercept
    }
    last_y = d->target_m.y;
    last_weight = d->blend.intercept_weight;
  }
  EXPECT_GT(intercepting, 20);
  EXPECT_GT(last_weight, 0.95);
  EXPECT_NEAR(last_y, crossing.y, 0.02);
}

TEST(DefendLineTest, BlendIsTheProductOfTheTwoGaussians) {
  const Vec2 ball{-0.4, 0.3};
  const Vec2 crossing{-1.4, -0.2};
  const double path = (crossing - ball).norm();
  const double speed = 2.0;
  BallState b = still_ball(ball);
  b.vel_mps = (crossing - ball) * (speed / path);
  const auto d = defend_line(kGoal, 0.0, b, {});
  ASSERT_TRUE(d);
  // Rolling at 0.35 m/s^2: t = 2 D / (v + sqrt(v^2 - 2 a D)); along the goal (direction -y)
  // the variance is 1e-6 + t^2 (1e-4 + 0.1^2).
  const double t = 2 * path / (speed + std::sqrt(speed * speed - 2 * 0.35 * path));
  const double vi = 1e-6 + t * t * (1e-4 + 0.01);
  ASSERT_TRUE(d->blend.intercept);
  EXPECT_NEAR(d->blend.intercept->variance_m2, vi, kTol);
  const LineGaussian s = d->blend.static_kick;
  const double mean = (s.mean_m * vi + 0.55 * s.variance_m2) / (s.variance_m2 + vi);
  EXPECT_NEAR(d->blend.blended.mean_m, mean, kTol);
  EXPECT_NEAR(d->target_m.y, 0.35 - mean, kTol);
  EXPECT_NEAR(d->blend.intercept_weight, s.variance_m2 / (s.variance_m2 + vi), kTol);
}

TEST(DefendLineTest, BallMovingAwayOrAnObstacleInItsPathWeakensTheInterception) {
  const Vec2 ball{-0.4, 0.3};
  BallState away = still_ball(ball);
  away.vel_mps = {2.0, -0.5};
  EXPECT_FALSE(defend_line(kGoal, 0.0, away, {})->blend.intercept);

  BallState shot = still_ball(ball);
  shot.vel_mps = Vec2{-1.0, -0.5} * 2.0;
  const auto clear = defend_line(kGoal, 0.0, shot, {});
  // A robot on the path also shadows part of the goal (moving the static part), so only the
  // interception variances are compared.
  const std::vector<Circle> in_path{{{-0.8, 0.1}, 0.05}};
  const auto blocked = defend_line(kGoal, 0.0, shot, in_path);
  ASSERT_TRUE(clear && blocked && clear->blend.intercept && blocked->blend.intercept);
  EXPECT_GT(blocked->blend.intercept->variance_m2, clear->blend.intercept->variance_m2);
}

TEST(DefendLineTest, AnotherDefenderShiftsTheStaticPartToTheOpenSide) {
  // A goalie covering the upper part of the goal leaves the lower part to this defender.
  const std::vector<Circle> goalie{{{-1.3, 0.15}, 0.09 + 0.0215}};
  const BallState ball = still_ball({0.0, 0.0});
  const auto d = defend_line(kGoal, 0.0, ball, goalie);
  ASSERT_TRUE(d);
  const auto open = aim(ball.pos_m, kGoal, goalie);
  ASSERT_TRUE(open);
  EXPECT_NEAR(d->line.a.y, -1.4 * std::tan(open->interval.lo_rad), 1e-9);
  EXPECT_GT(d->line.a.y, 0.0);  // the goalie's shadow edge
  EXPECT_NEAR(d->line.b.y, -0.35, 1e-9);
  EXPECT_LT(d->target_m.y, -0.05);
}

TEST(DefendLineTest, DefenseLineInFrontOfTheGoalLiesBetweenTheShotLines) {
  const Vec2 ball{0.0, 0.4};
  const auto d = defend_line(kGoal, 0.3, still_ball(ball), {});
  ASSERT_TRUE(d);
  // 0.3 m in front of the goal: 1.1 / 1.4 of the way from the ball to each post.
  const double k = 1.1 / 1.4;
  EXPECT_NEAR(d->line.a.x, -1.1, kTol);
  EXPECT_NEAR(d->line.a.y, 0.4 + (0.35 - 0.4) * k, kTol);
  EXPECT_NEAR(d->line.b.y, 0.4 + (-0.35 - 0.4) * k, kTol);
  EXPECT_NEAR(d->target_m.x, -1.1, kTol);
  EXPECT_LT(d->target_m.y, d->line.a.y);
  EXPECT_GT(d->target_m.y, d->line.b.y);
}

TEST(DefendLineTest, DegenerateSegmentGivesNothing) {
  EXPECT_FALSE(defend_line({{-1.4, 0.0}, {-1.4, 0.0}}, 0.0, still_ball({0.0, 0.0}), {}));
}

TEST(DefendLineTest, DefenseDistanceShrinksFromMaxToMinAsTheBallMovesToTheSide) {
  EXPECT_NEAR(defense_distance(kGoal, {0.0, 0.0}, 0.2, 0.5, 0.1), 0.5, kTol);
  // 45 degrees off the perpendicular: min + cos(45) (max - min).
  EXPECT_NEAR(defense_distance(kGoal, {-0.4, 1.0}, 0.2, 0.5, 0.1), 0.2 + std::sqrt(0.5) * 0.3,
              kTol);
  // Never past the ball (less the clearance), never under min.
  EXPECT_NEAR(defense_distance(kGoal, {-1.0, 0.0}, 0.2, 0.5, 0.1), 0.3, kTol);
  EXPECT_NEAR(defense_distance(kGoal, {-1.3, 0.0}, 0.2, 0.5, 0.1), 0.2, kTol);
}

}  // namespace
}  // namespace stp::eval
