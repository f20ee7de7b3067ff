// Latency: with 100 ms from capture to delivery, the newest frame a team
// has at a frame line's time t was taken at t - 0.1 s; the team's tracking predicts the ball
// forward to t. For a ball rolling at about 1 m/s the prediction must be within 20 mm of the
// truth at t, where the last detection alone would be about 100 mm behind.
#include <gtest/gtest.h>

#include <cmath>

#include "perception_fixture.h"

namespace arena {
namespace {

// 1.6 m/s: it slides to 5/7 of that (1.14 m/s) within 0.13 s, then rolls, slowing at 0.35 m/s^2.
constexpr std::string_view kRoll = R"({
  "name": "latency", "duration_s": 1.0,
  "config": {"camera": {"latency_s": 0.1}},
  "ball": {"x": -1.2, "y": 0.1, "vx": 1.6},
  "teams": {"yellow": "idle"}})";

double speed(const Json& ball) {
  return std::hypot(ball.at("vx").get<double>(), ball.at("vy").get<double>());
}

TEST(PerceptionLatencyTest, PredictedBallRollingAt1MpsWithin20MillimetresAt100Ms) {
  const Scenario s = arena::testing::scenario_from(kRoll);
  ASSERT_EQ(sim::wire::TickRate{s.config.physics.physics_hz}.ticks(s.config.camera.latency_s), 24);
  const arena::testing::PerceptionRun run = arena::testing::run_perceiving(s, 1);
  int judged = 0;
  for (std::size_t i = 3; i < run.frames.size(); ++i) {
    const Json& line = run.frames[i];
    const Json& truth = line.at("ball");
    if (line.at("t").get<double>() < 0.35 || std::abs(speed(truth) - 1.0) > 0.1) continue;
    const Json& belief = line.at("teams").at("yellow").at("belief").at("ball");
    ASSERT_FALSE(belief.is_null());
    ASSERT_TRUE(belief.at("seen").get<bool>());
    const double x = truth.at("x").get<double>(), y = truth.at("y").get<double>();
    EXPECT_LT(arena::testing::distance(belief, x, y), 0.020) << "t = " << line.at("t");
    // The frame used was captured three frame lines (0.1 s) earlier: without the prediction the
    // belief would be as far behind as the ball went since.
    EXPECT_GT(arena::testing::distance(run.frames[i - 3].at("ball"), x, y), 0.085);
    ++judged;
  }
  EXPECT_GE(judged, 12) << "frame lines with the ball rolling at 0.9 to 1.1 m/s";
}

}  // namespace
}  // namespace arena
