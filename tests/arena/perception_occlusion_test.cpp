// Occlusion (paper section 6.3): yellow/0 drives onto a resting ball with its
// dribbler on and carries it. From above, the dribbler housing hides the held ball: neither
// team's vision finds it (pixel mode) and the detections mode hides it too. Both teams' trackers
// keep it on the holder's dribbler: yellow believes it on its own robot 0, within 3 cm of the
// robot's front while the robot drives and turns; blue believes it on that opponent, within 3 cm
// of the front while the opponent drives straight (blue does not know the opponent's heading,
// so it cannot follow the ball around a turn).
#include <gtest/gtest.h>

#include <cmath>

#include "perception_fixture.h"

namespace arena {
namespace {

using arena::testing::PerceptionRun;

constexpr std::string_view kCarry = R"({
  "name": "carry", "duration_s": 1.6, "config": {"radio": {"loss_rate": 0}},
  "ball": {"x": -0.75, "y": -0.5},
  "robots": [{"team": "yellow", "id": 0, "x": -1.0, "y": -0.5, "theta": 0},
             {"team": "blue", "id": 1, "x": 0.8, "y": 0.6, "theta": 3.14159}],
  "teams": {"yellow": "idle", "blue": "idle"},
  "events": [{"t": 0.0, "robot": "yellow/0", "command": {"vx": 0.4, "dribble": true}},
             {"t": 1.0, "robot": "yellow/0", "command": {"vx": 0.4, "omega": 1.0, "dribble": true}}]})";

constexpr double kGripS = 0.6;  // the robot reaches the ball at about 0.5 s
constexpr double kTurnS = 1.0;

struct Front {
  double x, y;
};

// The point where a held ball's centre is: the robot's front plus a ball radius.
Front dribbler_point(const Json& robot, double offset_m) {
  const double theta = robot.at("theta").get<double>();
  return {robot.at("x").get<double>() + offset_m * std::cos(theta),
          robot.at("y").get<double>() + offset_m * std::sin(theta)};
}

void expect_held(const PerceptionRun& run, const char* team, const char* side, bool until_turn) {
  const double offset = sim::RobotConfig{}.front_distance_m + sim::BallConfig{}.radius_m;
  int held_lines = 0;
  for (const Json& line : run.frames) {
    const double t = line.at("t").get<double>();
    if (t < kGripS || (until_turn && t > kTurnS)) continue;
    const Front front = dribbler_point(line.at("robots")[0], offset);
    ASSERT_LT(arena::testing::distance(line.at("ball"), front.x, front.y), 0.01)
        << "the simulated robot holds the ball at t = " << t;
    const Json& t_team = line.at("teams").at(team);
    EXPECT_EQ(t_team.at("vision").at("balls"), 0) << team << " sees the held ball at t = " << t;
    const Json& ball = t_team.at("belief").at("ball");
    ASSERT_FALSE(ball.is_null());
    EXPECT_FALSE(ball.at("seen").get<bool>());
    ASSERT_TRUE(ball.contains("on_dribbler_of")) << team << " at t = " << t;
    EXPECT_EQ(ball.at("on_dribbler_of").at("side"), side);
    EXPECT_LT(arena::testing::distance(ball, front.x, front.y), 0.03) << team << " at t = " << t;
    ++held_lines;
  }
  EXPECT_GE(held_lines, until_turn ? 10 : 25);
}

TEST(PerceptionOcclusionTest, BallOnADribblerIsHiddenAndKeptOnIt) {
  const PerceptionRun run =
      arena::testing::run_perceiving(arena::testing::scenario_from(kCarry), 1);
  // Seen while it lies free.
  EXPECT_EQ(run.frames.at(6).at("teams").at("yellow").at("vision").at("balls"), 1);
  expect_held(run, "yellow", "own", false);
  expect_held(run, "blue", "opponent", true);
  const Json& held_by = run.frames.back().at("teams").at("yellow").at("belief").at("ball");
  EXPECT_EQ(held_by.at("on_dribbler_of").at("id"), 0);
}

TEST(PerceptionOcclusionTest, DetectionsModeHidesTheHeldBallToo) {
  Scenario s = arena::testing::scenario_from(kCarry);
  s.perception.mode = PerceptionMode::kDetections;
  const PerceptionRun run = arena::testing::run_perceiving(s, 1);
  expect_held(run, "yellow", "own", false);
}

}  // namespace
}  // namespace arena
