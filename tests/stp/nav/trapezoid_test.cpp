// One-axis profile times against the analytic trapezoid and triangle (stp/nav/trapezoid.h).
#include "stp/nav/trapezoid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace stp::nav {
namespace {

constexpr AxisLimits kRobot{2.0, 3.0};

TEST(TrapezoidTest, LongMoveFromRestIsATrapezoid) {
  for (double d : {1.5, 2.0, 2.8}) {  // vmax^2 / amax = 1.33 m
    EXPECT_NEAR(time_to_rest_at_target(d, 0.0, kRobot), d / 2.0 + 2.0 / 3.0, 1e-9) << d;
    EXPECT_NEAR(time_to_rest_at_target(-d, 0.0, kRobot), d / 2.0 + 2.0 / 3.0, 1e-9) << d;
  }
}

TEST(TrapezoidTest, ShortMoveFromRestIsATriangle) {
  for (double d : {0.05, 0.3, 1.0}) {
    EXPECT_NEAR(time_to_rest_at_target(d, 0.0, kRobot), 2.0 * std::sqrt(d / 3.0), 1e-9) << d;
  }
}

TEST(TrapezoidTest, MovingAwayTurnsAroundFirst) {
  // 1 m/s away: stops in 1/3 s after 1/6 m, then a triangle over d + 1/6 m.
  const double d = 0.5;
  EXPECT_NEAR(time_to_rest_at_target(d, -1.0, kRobot),
              1.0 / 3.0 + 2.0 * std::sqrt((d + 1.0 / 6.0) / 3.0), 1e-9);
}

TEST(TrapezoidTest, TooFastToStopOvershootsAndComesBack) {
  // 2 m/s with 0.1 m to go: stops 2/3 m on, 0.5667 m past the target.
  const double back = 4.0 / 6.0 - 0.1;
  EXPECT_NEAR(time_to_rest_at_target(0.1, 2.0, kRobot), 2.0 / 3.0 + 2.0 * std::sqrt(back / 3.0),
              1e-9);
}

TEST(TrapezoidTest, AtRestOnTargetTakesNoTime) {
  EXPECT_EQ(time_to_rest_at_target(0.0, 0.0, kRobot), 0.0);
  EXPECT_TRUE(std::isinf(time_to_rest_at_target(0.1, 0.0, AxisLimits{0.0, 0.0})));
}

// Commands held for one period on an axis that follows them within its acceleration limit:
// the arrival time matches the analytic profile within 2 % (plus one period of the
// discretisation) and the axis stops without overshoot.
TEST(TrapezoidTest, IntegratedCommandsArriveInTheAnalyticTime) {
  constexpr double dt = 1.0 / 30.0;
  constexpr int kSub = 8;
  for (double d : {0.2, 0.8, 2.5}) {
    const double analytic = time_to_rest_at_target(d, 0.0, kRobot);
    double x = 0.0, v = 0.0, max_x = 0.0, arrived = -1.0;
    for (int frame = 0; frame < 300; ++frame) {
      const double cmd = next_velocity(d - x, v, kRobot, dt);
      for (int k = 0; k < kSub; ++k) {
        const double h = dt / kSub;
        v += std::clamp(cmd - v, -kRobot.max_accel * h, kRobot.max_accel * h);
        x += v * h;
      }
      max_x = std::max(max_x, x);
      if (arrived < 0.0 && std::abs(d - x) < 0.005 && std::abs(v) < 0.05)
        arrived = (frame + 1) * dt;
    }
    EXPECT_NEAR(x, d, 0.005) << d;
    EXPECT_LT(max_x - d, 0.005) << d;
    ASSERT_GT(arrived, 0.0) << d;
    EXPECT_NEAR(arrived, analytic, 0.02 * analytic + dt) << d;  // frames are dt apart
  }
}

}  // namespace
}  // namespace stp::nav
