// The walls in the ball's process model (stp/tracking/ball_walls.cpp) against hand-computed
// bounces on the default 2004 field: the side wall, the end wall beside a goal, a goal's mouth
// and back wall, and the Jacobian through a bounce.
#include "stp/tracking/ball_walls.h"

#include <gtest/gtest.h>

#include <cmath>

namespace stp::tracking {
namespace {

constexpr double kTickS = 1.0 / 240.0;

class BallWallsTest : public ::testing::Test {
 protected:
  WallStep step(Vec<4> x, BallPhaseEstimate phase, double dt_s) const {
    return advance_ball_in_walls(x, phase, dt_s, config, walls, kTickS);
  }
  BallFilterConfig config;
  // 2.8 x 2.3 m, goal 0.7 m wide and 0.18 m deep, ball radius 21.5 mm.
  BallWalls walls = ball_walls(sim::wire::FieldGeometry{}, 0.0215);
};

TEST_F(BallWallsTest, LinesAreOneBallRadiusInsideTheWallFaces) {
  EXPECT_DOUBLE_EQ(walls.side_y_m, 1.15 - 0.0215);
  EXPECT_DOUBLE_EQ(walls.end_x_m, 1.4 - 0.0215);
  EXPECT_DOUBLE_EQ(walls.mouth_y_m, 0.35);
  EXPECT_DOUBLE_EQ(walls.goal_side_y_m, 0.35 - 0.0215);
  EXPECT_DOUBLE_EQ(walls.goal_back_x_m, 1.4 + 0.18 - 0.0215);
}

TEST_F(BallWallsTest, ABallOnTheFieldThatReachesNoWallMovesAsWithoutWalls) {
  const Vec<4> x(0.2, -0.3, 1.5, 0.8);
  const BallPhaseEstimate rolling{BallPhase::kRolling, 0.0};
  const WallStep walled = step(x, rolling, 0.1);
  const BallStep free = advance_ball(x, rolling, 0.1, config);
  EXPECT_FALSE(walled.bounced);
  EXPECT_EQ(walled.step.x, free.x);
  EXPECT_EQ(walled.step.F, free.F);
}

TEST_F(BallWallsTest, RollingIntoTheSideWallItComesBackSlowerAndSliding) {
  // Rolling at 1 m/s from y = 1.10 toward the wall line at 1.1285: 28.5 mm, reached at
  // t1 = 0.028639 s (0.0285 = t - 0.175 t^2) at 1 - 0.35 t1 = 0.98998 m/s. It leaves at
  // 0.6 of that, 0.59399 m/s, and slides at 3.6 m/s^2 to 5/7 of it, 0.42428 m/s, which takes
  // 0.047142 s and 24.00 mm; in the 0.024219 s left it rolls 10.17 mm more, to 0.41580 m/s.
  // Back from the line: 34.17 mm, at y = 1.09433.
  const WallStep w = step(Vec<4>(0.0, 1.10, 0.0, 1.0), {BallPhase::kRolling, 0.0}, 0.1);
  EXPECT_TRUE(w.bounced);
  EXPECT_NEAR(w.bounce_after_s, 0.029167, 1e-6) << "the seventh tick";
  EXPECT_NEAR(w.step.x(1), 1.09433, 0.002);  // the tick's discretisation: under 2 mm
  EXPECT_NEAR(w.step.x(3), -0.41580, 0.01);
  EXPECT_DOUBLE_EQ(w.step.x(0), 0.0);
  EXPECT_DOUBLE_EQ(w.step.x(2), 0.0);
  EXPECT_EQ(w.step.phase.phase, BallPhase::kRolling);  // sliding ended within the step
}

TEST_F(BallWallsTest, TheSpeedAlongAWallIsKept) {
  // Toward the side wall at 45 degrees, 2 m/s: along x it keeps its speed but for friction on
  // the carpet, across it turns back at 0.6.
  const WallStep w = step(Vec<4>(0.0, 1.10, 1.4142, 1.4142), {BallPhase::kRolling, 0.0}, 0.034);
  ASSERT_TRUE(w.bounced);
  EXPECT_LT(w.step.x(3), 0.0);
  EXPECT_NEAR(-w.step.x(3) / w.step.x(2), 0.6, 0.03);
}

TEST_F(BallWallsTest, BesideTheGoalTheEndWallSendsItBack) {
  // At y = 0.6, outside the mouth (|y| < 0.35): the end wall at x = 1.3785. The line is
  // reached after 39.3 ms at 1.986 m/s; it leaves at 1.192 m/s and slides for the remaining
  // 60.7 ms at 3.6 m/s^2 (not yet down to 5/7): 0.973 m/s.
  const WallStep w = step(Vec<4>(1.3, 0.6, 2.0, 0.0), {BallPhase::kRolling, 0.0}, 0.1);
  EXPECT_TRUE(w.bounced);
  EXPECT_LT(w.step.x(0), 1.3785);
  EXPECT_NEAR(w.step.x(2), -0.973, 0.015);
}

TEST_F(BallWallsTest, BetweenThePostsItEntersTheGoalAndBouncesOffItsBackWall) {
  // From x = 1.3 at 2 m/s: past the goal line after 39 ms, and the back wall line at 1.5585
  // after about 0.130 s.
  const WallStep in = step(Vec<4>(1.3, 0.0, 2.0, 0.0), {BallPhase::kRolling, 0.0}, 0.1);
  EXPECT_FALSE(in.bounced);
  EXPECT_GT(in.step.x(0), 1.49);
  EXPECT_GT(in.step.x(2), 1.9);
  const WallStep back = step(Vec<4>(1.3, 0.0, 2.0, 0.0), {BallPhase::kRolling, 0.0}, 0.2);
  EXPECT_TRUE(back.bounced);
  EXPECT_NEAR(back.bounce_after_s, 0.133333, 0.005);
  EXPECT_LT(back.step.x(2), 0.0);
  EXPECT_LT(back.step.x(0), 1.5585);
  EXPECT_GT(back.step.x(0), 1.4);  // still inside the goal
}

TEST_F(BallWallsTest, JacobianThroughABounceMatchesFiniteDifferences) {
  // Rolling into the wall, and still sliding at the end of the step, so that the phase (held
  // fixed by F) does not switch between the perturbed runs.
  const Vec<4> x(0.3, 1.05, 0.5, 1.2);
  const BallPhaseEstimate rolling{BallPhase::kRolling, 0.0};
  const WallStep w = step(x, rolling, 0.1);
  ASSERT_TRUE(w.bounced);
  // The perturbations keep the bounce in the same tick, where the map is smooth.
  constexpr double h = 1e-7;
  for (int j = 0; j < 4; ++j) {
    Vec<4> plus = x, minus = x;
    plus(j) += h;
    minus(j) -= h;
    const Vec<4> d = (step(plus, rolling, 0.1).step.x - step(minus, rolling, 0.1).step.x) / (2 * h);
    for (int i = 0; i < 4; ++i) {
      EXPECT_NEAR(w.step.F(i, j), d(i), 0.02) << "F(" << i << ", " << j << ")";
    }
  }
}

TEST_F(BallWallsTest, AStateFarOutsideTheFieldIsMovedWithoutWalls) {
  // A bad estimate 0.5 m past the side wall is not mirrored a metre back onto the field.
  const Vec<4> x(0.0, 1.65, 0.0, 1.0);
  const WallStep w = step(x, {BallPhase::kRolling, 0.0}, 0.1);
  EXPECT_FALSE(w.bounced);
  EXPECT_GT(w.step.x(1), 1.65);
}

}  // namespace
}  // namespace stp::tracking
