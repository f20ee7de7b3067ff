// The clear tactic (stp/tactics/clear.cpp; paper Table 2): MoveBall with kKickAnywhere at full
// speed through the widest open way to their goal line; the aim goes around robots in the way;
// success once the ball is away up the field.
#include "stp/tactics/clear.h"

#include <gtest/gtest.h>

#include <cmath>

#include "active_scene.h"

namespace stp::tactics {
namespace {

using active_test::kOnFront;
using active_test::Scene;
using skills::KickMode;
using skills::Machine;
using skills::TacticKind;

TEST(ClearTacticTest, KicksAnywhereThroughTheFarLine) {
  Scene s({-0.8, 0.0});
  s.own(1, {-0.95, 0.0});
  Clear t;
  EXPECT_EQ(t.name(), "clear");
  EXPECT_TRUE(t.active());
  const eval::Segment line = clear_line(s.belief, ClearConfig{});
  EXPECT_NEAR(line.a.x, 1.4, 1e-12);
  EXPECT_NEAR(line.a.y, -1.05, 1e-12);
  EXPECT_NEAR(line.b.x, 1.4, 1e-12);
  EXPECT_NEAR(line.b.y, 1.05, 1e-12);
  const TacticOutput out = s.run(t, 1);
  EXPECT_EQ(out.request.machine, Machine::kMoveBall);
  EXPECT_EQ(out.request.params.tactic, TacticKind::kClear);
  EXPECT_EQ(out.request.params.kick, KickMode::kKickAnywhere);
  EXPECT_DOUBLE_EQ(out.request.params.kick_speed_mps, 4.0);
  // Nothing in the way, the ball on the axis: the line's middle.
  EXPECT_NEAR(out.request.params.target_m.x, 1.4, 1e-12);
  EXPECT_NEAR(out.request.params.target_m.y, 0.0, 1e-9);
  // The whole line seen from the ball is 2 atan(1.05 / 2.2) wide.
  EXPECT_NEAR(out.request.params.aim_tolerance_rad, std::atan(1.05 / 2.2) - 0.02, 1e-9);
}

TEST(ClearTacticTest, GoesAroundTheRobotsInTheWay) {
  Scene s({-0.8, 0.0});
  s.own(1, {-0.95, 0.0});
  s.opponent(3, {-0.4, 0.0});
  s.opponent(4, {-0.4, 0.25});
  Clear t;
  const TacticOutput out = s.run(t, 1);
  // Their shadows cover the middle and the +y side near it: the widest gap is on -y.
  EXPECT_LT(out.request.params.target_m.y, -0.3);
  EXPECT_EQ(out.debug.note, "clear");
}

TEST(ClearTacticTest, SucceedsOnceTheBallIsAwayUpTheField) {
  Scene s({-0.95 + kOnFront, 0.0});
  s.own(1, {-0.95, 0.0});
  Clear t;
  EXPECT_EQ(s.run(t, 1).status, TacticStatus::kInProgress);
  s.ball_at({-0.6, 0.1}, {3.0, 0.9});  // not at the aim, but up the field: a clear
  EXPECT_EQ(s.run(t, 1).status, TacticStatus::kSucceeded);

  Scene back({-0.95 + kOnFront, 0.0});
  back.own(1, {-0.95, 0.0});
  Clear b;
  back.run(b, 1);
  back.ball_at({-0.9, 0.4}, {0.0, 3.0});  // glanced off sideways
  EXPECT_EQ(back.run(b, 1).status, TacticStatus::kInProgress);
}

TEST(ClearTacticTest, WaitsDuringTheirRestartAndPrefersTheNearerRobot) {
  Scene s({-0.8, 0.0});
  s.own(1, {-0.95, 0.0});
  s.own(2, {0.5, 0.9});
  Clear t;
  EXPECT_LT(s.estimate(t, 1), s.estimate(t, 2));
  s.game(world::RunState::kRestartReady, world::Restart::kDirectFreeKick, false);
  const TacticOutput out = s.run(t, 1);
  EXPECT_EQ(out.request.machine, Machine::kPosition);
  EXPECT_GE((out.request.params.target_m - Vec2{-0.8, 0.0}).norm(), 0.61 - 1e-9);
}

}  // namespace
}  // namespace stp::tactics
