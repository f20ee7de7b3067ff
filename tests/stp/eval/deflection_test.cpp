// The deflection evaluation (stp/eval/deflection.cpp; paper Table 3 line 8 and section 4.3) on
// hand-drawn geometries: the score is the pass lane's aim score times the shot's times
// cos(turn / 2), computed here from atan and erf; an open teammate beats a covered one; sharp
// turns, blocked lanes and teammates at the ball give no answer.
#include "stp/eval/deflection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace stp::eval {
namespace {

const Segment kGoal{{1.4, -0.35}, {1.4, 0.35}};
constexpr double kSigma = 0.03;  // AimConfig's kick direction spread
constexpr double kRadius = 0.09 + 0.0215;

double aim_score(double width) {
  return std::erf(width / (2 * std::numbers::sqrt2 * kSigma));
}

TEST(DeflectionTest, StraightThroughScoresThePassAndTheShot) {
  // Ball at the origin, teammate 1 m ahead on the goal's axis: no turn.
  const auto d = deflection({0.0, 0.0}, {1.0, 0.0}, kGoal, {});
  ASSERT_TRUE(d);
  const double pass = aim_score(2 * std::atan(0.09 / 1.0));  // the reception segment's span
  const double shot = aim_score(2 * std::atan(0.35 / 0.4));  // the whole mouth from (1, 0)
  EXPECT_NEAR(d->pass_score, pass, 1e-9);
  EXPECT_NEAR(d->shot_score, shot, 1e-9);
  EXPECT_NEAR(d->angle_rad, 0.0, 1e-9);
  EXPECT_NEAR(d->turn_factor, 1.0, 1e-12);
  EXPECT_NEAR(d->score, pass * shot, 1e-9);
  EXPECT_NEAR(d->aim_m.x, 1.0, 1e-9);
  EXPECT_NEAR(d->aim_m.y, 0.0, 1e-9);
  EXPECT_NEAR(d->aim_half_width_rad, std::atan(0.09), 1e-9);
  EXPECT_NEAR(d->shot_target_m.x, 1.4, 1e-9);
  EXPECT_NEAR(d->shot_target_m.y, 0.0, 1e-9);
}

TEST(DeflectionTest, TheTurnCostsCosineOfHalfItsAngle) {
  // The pass comes in at 45 degrees; the shot leaves along +x to the mouth's centre.
  const Vec2 ball{0.6, -0.4}, mate{1.0, 0.0};
  const auto d = deflection(ball, mate, kGoal, {});
  ASSERT_TRUE(d);
  const double len = (mate - ball).norm();
  const double pass = aim_score(2 * std::atan(0.09 / len));
  const double shot = aim_score(2 * std::atan(0.35 / 0.4));
  EXPECT_NEAR(d->angle_rad, std::numbers::pi / 4, 1e-9);
  EXPECT_NEAR(d->turn_factor, std::cos(std::numbers::pi / 8), 1e-9);
  EXPECT_NEAR(d->score, pass * shot * std::cos(std::numbers::pi / 8), 1e-9);
}

TEST(DeflectionTest, ScoresAnOpenTeammateAboveACoveredOne) {
  const Vec2 ball{0.0, 0.0};
  const Vec2 open_mate{1.0, 0.4}, covered_mate{1.0, -0.4};
  // An opponent half-way along the lane to the covered teammate, its shadow leaving only the
  // lane's last 0.03 rad open (aim score erf(0.03 / 0.085) ~ 0.38 instead of ~ 1).
  const std::vector<Circle> obstacles{{{0.5357, -0.1249}, kRadius}};
  const auto open = deflection(ball, open_mate, kGoal, obstacles);
  const auto covered = deflection(ball, covered_mate, kGoal, obstacles);
  ASSERT_TRUE(open);
  const double covered_score = covered ? covered->score : 0.0;
  EXPECT_GT(open->score, covered_score + 0.3);
  // Fully on the lane it is no pass at all.
  const std::vector<Circle> on_lane{{{0.5, -0.2}, kRadius}};
  EXPECT_FALSE(deflection(ball, covered_mate, kGoal, on_lane));
}

TEST(DeflectionTest, NoAnswerForSharpTurnsShutGoalsOrATeammateAtTheBall) {
  // The pass runs along +y and the shot would go back down to the goal: turn > 90 degrees.
  EXPECT_FALSE(deflection({1.0, -1.0}, {1.0, 0.5}, kGoal, {}));
  // A robot right in front of the teammate shuts the goal from it.
  const std::vector<Circle> wall{{{1.15, 0.0}, kRadius}};
  EXPECT_FALSE(deflection({0.0, 0.0}, {1.0, 0.0}, kGoal, wall));
  EXPECT_FALSE(deflection({0.0, 0.0}, {0.2, 0.0}, kGoal, {}));  // nearer than min_pass_m
}

TEST(DeflectionTest, ReceptionSegmentLiesAcrossThePass) {
  const Segment s = reception_segment({0.0, 0.0}, {1.0, 1.0}, 0.09);
  EXPECT_NEAR((s.a - s.b).norm(), 0.18, 1e-12);
  EXPECT_NEAR((s.b - s.a).dot(Vec2{1.0, 1.0}), 0.0, 1e-12);
  EXPECT_NEAR(s.midpoint().x, 1.0, 1e-12);
  EXPECT_NEAR(s.midpoint().y, 1.0, 1e-12);
}

}  // namespace
}  // namespace stp::eval
