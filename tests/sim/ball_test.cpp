// The ball's two-phase model (sim/ball.cpp): distance and time to stop match the analytic
// slide-then-roll solution, and the switch to rolling happens at 5/7 of the start speed.
#include "sim/ball.h"

#include <gtest/gtest.h>

#include "sim_fixture.h"

namespace sim {
namespace {

struct StopPrediction {
  double distance_m;
  double time_s;
};

StopPrediction two_phase_stop(const BallConfig& c, double v0) {
  const double v1 = c.roll_ratio * v0;
  const double slide_d = (v0 * v0 - v1 * v1) / (2 * c.slide_decel_mps2);
  const double slide_t = (v0 - v1) / c.slide_decel_mps2;
  return {slide_d + v1 * v1 / (2 * c.roll_decel_mps2), slide_t + v1 / c.roll_decel_mps2};
}

class BallTest : public ::testing::TestWithParam<double> {};

TEST_P(BallTest, SlidesThenRollsAndStopsWhereTheModelSays) {
  const WorldConfig config = testing::lossless_config();
  World world(config, 1);
  const double v0 = GetParam();
  const wire::Vec2 start{-1.0, -0.5};
  const wire::Vec2 dir = wire::Vec2{2.0, 1.0} / wire::Vec2{2.0, 1.0}.norm();
  world.place_ball(start, dir * v0);
  world.start_running();

  double stop_time = -1.0;
  for (int i = 0; i < world.rate().ticks(10.0) && stop_time < 0; ++i) {
    world.step();
    if (world.ball().phase() == BallPhase::kStopped) stop_time = world.rate().seconds(world.now());
  }
  const StopPrediction expected = two_phase_stop(config.ball, v0);
  const double travelled = (world.truth().ball.pos_m - start).norm();
  EXPECT_NEAR(travelled, expected.distance_m, 0.03 * expected.distance_m);
  EXPECT_NEAR(stop_time, expected.time_s, 0.03 * expected.time_s);
}

INSTANTIATE_TEST_SUITE_P(Speeds, BallTest, ::testing::Values(0.5, 1.0, 1.5));

TEST(BallPhaseTest, SwitchesToRollingAtFiveSeventhsOfTheStartSpeed) {
  World world(testing::lossless_config(), 1);
  world.place_ball({-1.0, 0.0}, {1.4, 0.0});
  world.start_running();
  EXPECT_EQ(world.ball().phase(), BallPhase::kSliding);
  double speed_at_switch = 0.0;
  while (world.ball().phase() == BallPhase::kSliding) {
    world.step();
    speed_at_switch = world.truth().ball.vel_mps.norm();
  }
  EXPECT_EQ(world.ball().phase(), BallPhase::kRolling);
  EXPECT_NEAR(speed_at_switch, 1.4 * 5.0 / 7.0, 3.6 / world.rate().hz + 1e-6);
}

TEST(BallPhaseTest, BouncesOffAWallWithTheConfiguredRestitutionAndSlidesAgain) {
  World world(testing::lossless_config(), 1);
  // Ball heading at the side wall at y = +1.15, starting close so friction barely matters.
  world.place_ball({0.0, 1.0}, {0.0, 2.0});
  world.start_running();
  double before = 0.0;
  while (world.truth().ball.vel_mps.y > 0) {
    before = world.truth().ball.vel_mps.y;
    world.step();
  }
  const double after = -world.truth().ball.vel_mps.y;
  EXPECT_NEAR(after / before, 0.6, 0.05);
  EXPECT_EQ(world.ball().phase(), BallPhase::kSliding);
  EXPECT_NEAR(world.ball().slide_start_speed_mps(), after, 3.6 / world.rate().hz + 1e-3);
}

}  // namespace
}  // namespace sim
