// The ball's process model (stp/tracking/ball_motion.cpp): it follows the simulator's
// tick-by-tick two-phase kinematics, and its Jacobian is that of the step.
#include "stp/tracking/ball_motion.h"

#include <gtest/gtest.h>

#include "tests/stp/tracking/synthetic_stream.h"

namespace stp::tracking {
namespace {

using sim::wire::Vec2;
using testing::TruthBall;

Vec<4> state_of(const TruthBall& b) {
  return {b.pos_m.x, b.pos_m.y, b.vel_mps.x, b.vel_mps.y};
}

TEST(BallMotionTest, FrameStepsFollowTheSimulatorsTwoPhaseKinematics) {
  const BallFilterConfig config;
  TruthBall truth;
  truth.kick({2.4, -1.8});  // 3 m/s
  BallPhaseEstimate phase{BallPhase::kSliding, 3.0};
  for (int frame = 0; frame < 300; ++frame) {
    // From the truth's state every frame, so each step is judged on its own.
    const Vec<4> x = state_of(truth);
    const BallStep step = advance_ball(x, phase, 8 * testing::kTickS, config);
    for (int k = 0; k < 8; ++k) truth.tick();
    // The continuous model and the tick-wise integration differ by under speed * tick / 2.
    EXPECT_NEAR(step.x(0), truth.pos_m.x, 1e-3) << frame;
    EXPECT_NEAR(step.x(1), truth.pos_m.y, 1e-3) << frame;
    EXPECT_NEAR(step.x(2), truth.vel_mps.x, 1e-9) << frame;
    EXPECT_NEAR(step.x(3), truth.vel_mps.y, 1e-9) << frame;
    phase = step.phase;
  }
  EXPECT_EQ(phase.phase, BallPhase::kRolling);
}

TEST(BallMotionTest, OneLongStepStopsWhereTheSimulatorsBallStops) {
  const BallFilterConfig config;
  TruthBall truth;
  truth.kick({3.0, 0.0});
  const BallStep step = advance_ball(state_of(truth), {BallPhase::kSliding, 3.0}, 30.0, config);
  const Vec2 stop = truth.stop_point();
  // Sliding 0.61 m, then rolling 6.56 m: 7.17 m in all.
  EXPECT_NEAR(stop.x, 7.17, 0.01);
  EXPECT_NEAR(step.x(0), stop.x, 0.01);
  EXPECT_EQ(step.x(2), 0.0);
  EXPECT_EQ(step.x(3), 0.0);
}

TEST(BallMotionTest, JacobianMatchesCentralDifferences) {
  const BallFilterConfig config;
  struct Case {
    Vec<4> x;
    BallPhaseEstimate phase;
    double dt;
  };
  const Case cases[] = {
      {{0.1, 0.2, 2.0, -1.0}, {BallPhase::kSliding, 3.0}, 1.0 / 30},  // slides throughout
      {{0.1, 0.2, 1.7, -1.2}, {BallPhase::kSliding, 2.9}, 1.0 / 30},  // switches to rolling
      {{-0.3, 0.0, 0.6, 0.8}, {BallPhase::kRolling, 0.0}, 1.0 / 30},  // rolls
      {{-0.3, 0.0, 0.6, 0.8}, {BallPhase::kRolling, 0.0}, 0.5},       // rolls, longer
  };
  for (const Case& c : cases) {
    const BallStep step = advance_ball(c.x, c.phase, c.dt, config);
    for (int j = 0; j < 4; ++j) {
      constexpr double kEps = 1e-6;
      Vec<4> hi = c.x, lo = c.x;
      hi(j) += kEps;
      lo(j) -= kEps;
      const Vec<4> column =
          (advance_ball(hi, c.phase, c.dt, config).x - advance_ball(lo, c.phase, c.dt, config).x) /
          (2 * kEps);
      for (int i = 0; i < 4; ++i) EXPECT_NEAR(step.F(i, j), column(i), 1e-6) << i << "," << j;
    }
  }
}

TEST(BallMotionTest, ABallComingToRestKeepsTheConstantVelocityJacobian) {
  const BallFilterConfig config;
  const Vec<4> x(0.0, 0.0, 0.01, 0.0);  // stops within 30 ms
  const BallStep step = advance_ball(x, {BallPhase::kRolling, 0.0}, 1.0 / 30, config);
  EXPECT_EQ(step.x(2), 0.0);
  EXPECT_NEAR(step.x(0), 0.01 * 0.01 / (2 * 0.35), 1e-12);
  EXPECT_EQ(step.F(0, 2), 1.0 / 30);
  EXPECT_EQ(step.F(2, 2), 1.0);

  const BallStep rest = advance_ball(Vec<4>(1.0, 2.0, 0.0, 0.0), {}, 1.0 / 30, config);
  EXPECT_EQ(rest.x, Vec<4>(1.0, 2.0, 0.0, 0.0));
}

}  // namespace
}  // namespace stp::tracking
