// The automatic referee inside sim::World with real physics: goals scored by a rolling ball,
// a ball pinned at the wall by a robot, touches in the defense area, and the latency with
// which RefBox characters reach the teams (TickEvents).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "sim/wire/angle.h"
#include "sim/world.h"
#include "sim_fixture.h"

namespace sim {
namespace {

using wire::RefereeCommand;
using wire::TeamColour;
using wire::Time;
using wire::Vec2;

// The RefBox characters that reached the teams, with the tick they arrived.
struct Delivered {
  std::vector<std::pair<Time, RefereeCommand>> commands;

  void step(World& w) {
    const TickEvents ev = w.step();
    for (RefereeCommand c : ev.referee) commands.emplace_back(w.now(), c);
  }
  std::string chars() const {
    std::string s;
    for (const auto& [t, c] : commands) s += wire::to_char(c);
    return s;
  }
  Time tick_of(RefereeCommand c) const {
    for (const auto& [t, cmd] : commands) {
      if (cmd == c) return t;
    }
    return Time{-1};
  }
};

const RefereeEvent* find_event(const World& w, const std::string& kind) {
  for (const RefereeEvent& e : w.referee().events()) {
    if (e.kind == kind) return &e;
  }
  return nullptr;
}

TEST(RefereeWorldTest, BallRolledIntoGoalScoresAndRestartsAtCentre) {
  const WorldConfig config = testing::lossless_config();
  World w(config, 7);
  w.start_running();
  w.place_ball({0.8, 0.05}, {2.5, 0.0});
  Delivered d;
  while (w.referee().score().yellow == 0 && w.now() < Time{3 * 240}) d.step(w);
  ASSERT_EQ(w.referee().score(), (Score{1, 0}));  // the +x goal is blue's in the first half
  EXPECT_EQ(w.truth().ball.pos_m, (Vec2{0.0, 0.0}));
  EXPECT_EQ(w.truth().ball.vel_mps, (Vec2{0.0, 0.0}));
  EXPECT_EQ(w.referee().phase(), GamePhase::kStopped);

  for (int i = 0; i < 3 * 240; ++i) d.step(w);
  EXPECT_EQ(d.chars(), "gSK ");
  EXPECT_EQ(w.referee().phase(), GamePhase::kRestartReady);
  EXPECT_EQ(w.truth().ball.pos_m, (Vec2{0.0, 0.0}));  // nobody kicked it yet
}

// Every character reaches the teams exactly latency ticks after the referee issued it: the
// goal and 'S' at the goal's tick, the kickoff and ' ' at their events' ticks, and an operator
// command at the tick it was injected.
TEST(RefereeWorldTest, CommandsReachTeamsExactlyLatencyTicksAfterIssue) {
  for (double latency_s : {0.1, 0.05}) {
    WorldConfig config = testing::lossless_config();
    config.referee.latency_s = latency_s;
    const std::int64_t latency = wire::TickRate{config.physics.physics_hz}.ticks(latency_s);
    World w(config, 3);
    w.start_running();
    w.place_ball({1.0, 0.0}, {2.0, 0.0});
    Delivered d;
    for (int i = 0; i < 3 * 240; ++i) d.step(w);
    const RefereeEvent* goal = find_event(w, "goal");
    const RefereeEvent* kickoff = find_event(w, "kickoff");
    const RefereeEvent* ready = find_event(w, "ready");
    ASSERT_TRUE(goal && kickoff && ready);
    ASSERT_EQ(d.chars(), "gSK ");
    EXPECT_EQ(d.commands[0].first, goal->time + latency) << latency_s;
    EXPECT_EQ(d.commands[1].first, goal->time + latency);
    EXPECT_EQ(d.commands[2].first, kickoff->time + latency);
    EXPECT_EQ(d.commands[3].first, ready->time + latency);

    const Time injected = w.now();
    w.inject_referee(RefereeCommand::kHalt);
    for (int i = 0; i < latency + 5; ++i) d.step(w);
    EXPECT_EQ(d.tick_of(RefereeCommand::kHalt), injected + latency);
  }
}

// A blue robot pushes the ball into the side wall and keeps it pinned there: after
// stuck_time_s the referee stops the game, puts the ball clear of the wall and gives yellow
// the free kick.
TEST(RefereeWorldTest, BallPinnedAtWallByRobotGivesFreeKickToOpponents) {
  const WorldConfig config = testing::lossless_config();
  World w(config, 11);
  const double up = std::numbers::pi / 2;
  w.place_robot(TeamColour::kBlue, 2, {0.3, 0.85}, up);
  w.place_ball(testing::ball_on_front(config, {0.3, 0.85}, up), {});
  w.start_running();
  const wire::RadioPacket push{.robot_id = 2, .vx_mps = 0.3};
  Delivered d;
  while (w.referee().phase() == GamePhase::kRunning && w.now() < Time{8 * 240}) {
    if (w.now().tick % w.camera_period_ticks() == 0) w.send_radio(TeamColour::kBlue, {push});
    d.step(w);
  }
  ASSERT_EQ(w.referee().phase(), GamePhase::kStopped);
  EXPECT_GT(w.now(), Time{3 * 240});  // not before the ball had been still for stuck_time_s
  EXPECT_EQ(w.referee().last_touch(), TeamColour::kBlue);
  const RefereeEvent* e = find_event(w, "free_kick");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->team, TeamColour::kYellow);
  const Vec2 ball = w.truth().ball.pos_m;
  // Box2D keeps positions in float: 1e-6 m is its rounding, not a placement error.
  EXPECT_NEAR(ball.y, config.field.half_width() - 0.1 - config.ball.radius_m, 1e-6);
  EXPECT_NEAR(ball.x, 0.3, 0.03);

  w.place_robot(TeamColour::kBlue, 2, {0.3, 0.3}, up);  // the team backs off during the stop
  for (int i = 0; i < 2 * 240; ++i) d.step(w);
  EXPECT_EQ(d.chars(), "Sf");
  EXPECT_EQ(w.referee().phase(), GamePhase::kRestartReady);
  EXPECT_NEAR(w.truth().ball.pos_m.y, ball.y, 1e-6);  // it waits on its spot
}

// A blue robot drives into the ball lying in blue's own defense area: a penalty for yellow
// unless the robot is blue's goalie.
Delivered push_ball_in_own_defense_area(int blue_id, World& w) {
  const double up = std::numbers::pi / 2;
  w.place_robot(TeamColour::kBlue, blue_id, {1.2, -0.3}, up);
  w.place_ball({1.2, 0.0}, {});
  w.start_running();
  const wire::RadioPacket push{.robot_id = blue_id, .vx_mps = 0.5};
  Delivered d;
  while (!w.referee().last_touch() && w.now() < Time{3 * 240}) {
    if (w.now().tick % w.camera_period_ticks() == 0) w.send_radio(TeamColour::kBlue, {push});
    d.step(w);
  }
  for (int i = 0; i < 12; ++i) d.step(w);  // a few ticks after the touch, watchdog stops it
  return d;
}

TEST(RefereeWorldTest, DefenderTouchingBallInOwnDefenseAreaGivesPenalty) {
  const WorldConfig config = testing::lossless_config();
  World w(config, 5);
  const Delivered d = push_ball_in_own_defense_area(2, w);
  EXPECT_EQ(w.referee().last_touch(), TeamColour::kBlue);
  EXPECT_EQ(w.referee().phase(), GamePhase::kStopped);
  EXPECT_NEAR(w.truth().ball.pos_m.x, config.field.penalty_mark(1).x, 1e-6);
  EXPECT_NEAR(w.truth().ball.pos_m.y, 0.0, 1e-6);
  const RefereeEvent* e = find_event(w, "penalty");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->team, TeamColour::kYellow);
  EXPECT_NE(e->detail.find("blue/2"), std::string::npos);

  Delivered later = d;
  w.place_robot(TeamColour::kBlue, 2, {1.2, -0.3}, 0.0);
  for (int i = 0; i < 2 * 240; ++i) later.step(w);
  EXPECT_EQ(later.chars().substr(0, 2), "Sp");
}

TEST(RefereeWorldTest, GoalieTouchingBallInOwnDefenseAreaIsNoFoul) {
  World w(testing::lossless_config(), 5);
  const Delivered d = push_ball_in_own_defense_area(w.config().referee.goalie_id_blue, w);
  EXPECT_EQ(w.referee().last_touch(), TeamColour::kBlue);
  EXPECT_EQ(w.referee().phase(), GamePhase::kRunning);
  EXPECT_EQ(find_event(w, "penalty"), nullptr);
  EXPECT_EQ(d.chars(), "");
}

// At half time the handlers carry the robots and the ball to the other side: each to the spot
// mirrored through the centre, turned half round, at rest, so every robot stands where it stood
// relative to its own goal when the second half's kickoff is prepared.
TEST(RefereeWorldTest, HalfTimeMirrorsEveryRobotThroughTheCentre) {
  WorldConfig config = testing::lossless_config();
  config.referee.half_duration_s = 1.0;
  config.referee.half_time_break_s = 1.0;
  World w(config, 7);
  w.place_robot(TeamColour::kYellow, 1, {-0.7, 0.4}, 0.3);
  w.place_robot(TeamColour::kBlue, 2, {0.5, -0.8}, 2.0);
  w.start_running();
  w.place_ball({-0.2, 0.6}, {});
  Delivered d;
  Time half_time{-1};
  std::vector<RobotTruth> before;
  Vec2 ball_before;
  while (w.now() < Time{3 * 240} && half_time < Time{0}) {
    before = w.truth().robots;
    ball_before = w.truth().ball.pos_m;
    w.step();
    if (w.referee().phase() == GamePhase::kHalfTime) half_time = w.now();
  }
  ASSERT_GE(half_time, Time{0});
  const WorldTruth after = w.truth();
  ASSERT_EQ(after.robots.size(), before.size());
  for (std::size_t i = 0; i < before.size(); ++i) {
    EXPECT_NEAR(after.robots[i].pos_m.x, -before[i].pos_m.x, 0.01);
    EXPECT_NEAR(after.robots[i].pos_m.y, -before[i].pos_m.y, 0.01);
    EXPECT_NEAR(std::abs(wire::wrap_angle(after.robots[i].theta_rad - before[i].theta_rad)),
                std::numbers::pi, 0.05);
    EXPECT_LT(after.robots[i].vel_mps.norm(), 1e-9);
  }
  EXPECT_NEAR(after.ball.pos_m.x, -ball_before.x, 0.01);
  EXPECT_NEAR(after.ball.pos_m.y, -ball_before.y, 0.01);
}

}  // namespace
}  // namespace sim
