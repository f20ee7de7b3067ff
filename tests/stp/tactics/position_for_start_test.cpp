// The position_for_start tactic (stp/tactics/position_for_start.cpp; paper Table 2): the pose as
// given, around the ball without touching it, the 500 mm circle only when the game says so, and
// success once in the pose with the restart ours to take.
#include "stp/tactics/position_for_start.h"

#include <gtest/gtest.h>

#include "active_scene.h"

namespace stp::tactics {
namespace {

using active_test::Scene;
using skills::Machine;
using world::Restart;
using world::RunState;

TEST(PositionForStartTacticTest, GoesToItsPoseNearTheBallAtOurKickoff) {
  Scene s({0.0, 0.0});
  s.own(1, {-0.8, 0.4});
  s.game(RunState::kRestartSetup, Restart::kKickoff, true);
  PositionForStart t({Coordinate::Origin::kAbsolute, {-0.2, 0.0}}, 0.0);
  EXPECT_EQ(t.name(), "position_for_start");
  EXPECT_TRUE(t.active());
  const TacticOutput out = s.run(t, 1);
  EXPECT_EQ(out.request.machine, Machine::kPosition);
  EXPECT_EQ(out.request.params.target_m, (Vec2{-0.2, 0.0}));  // inside 0.5 m: allowed, ours
  EXPECT_DOUBLE_EQ(out.request.params.theta_rad, 0.0);
  EXPECT_FALSE(out.request.params.face_ball);
  EXPECT_TRUE(out.request.params.avoid_ball);
  EXPECT_DOUBLE_EQ(out.request.params.ball_keep_out_m, 0.0);
  EXPECT_EQ(out.status, TacticStatus::kInProgress);  // not there yet
}

TEST(PositionForStartTacticTest, KeepsTheCircleAtTheirRestartAndDuringAStop) {
  Scene s({0.0, 0.0});
  s.own(1, {-0.8, 0.4});
  PositionForStart t({Coordinate::Origin::kAbsolute, {-0.2, 0.0}}, 0.0);
  for (const RunState run : {RunState::kStopped, RunState::kRestartSetup}) {
    s.game(run, run == RunState::kStopped ? Restart::kNone : Restart::kKickoff, false);
    const TacticOutput out = s.run(t, 1);
    EXPECT_NEAR(out.request.params.target_m.x, -0.61, 1e-9);  // straight out from the ball
    EXPECT_NEAR(out.request.params.target_m.y, 0.0, 1e-9);
    EXPECT_DOUBLE_EQ(out.request.params.ball_keep_out_m, 0.5);
  }
}

TEST(PositionForStartTacticTest, SucceedsInItsPoseOnceTheRestartIsReady) {
  Scene s({0.0, 0.0});
  s.own(1, {-0.2, 0.01}, 0.05);
  PositionForStart t({Coordinate::Origin::kAbsolute, {-0.2, 0.0}}, 0.0);
  s.game(RunState::kRestartSetup, Restart::kKickoff, true);
  EXPECT_EQ(s.run(t, 1).status, TacticStatus::kInProgress);  // in place, waiting for ' '
  s.game(RunState::kRestartReady, Restart::kKickoff, true);
  EXPECT_EQ(s.run(t, 1).status, TacticStatus::kSucceeded);
  s.move_own(1, {-0.5, 0.3});
  EXPECT_EQ(s.run(t, 1).status, TacticStatus::kInProgress);  // ready, but not in place
  s.game(RunState::kRunning);
  EXPECT_EQ(s.run(t, 1).status, TacticStatus::kSucceeded);  // the game has started anyway
}

TEST(PositionForStartTacticTest, EstimatePrefersTheNearerRobot) {
  Scene s({0.0, 0.0});
  s.own(1, {-0.3, 0.1});
  s.own(2, {-1.0, -0.9});
  PositionForStart t({Coordinate::Origin::kAbsolute, {-0.2, 0.0}}, 0.0);
  EXPECT_LT(s.estimate(t, 1), s.estimate(t, 2));
}

}  // namespace
}  // namespace stp::tactics
