// The charge_ball tactic (stp/tactics/charge_ball.cpp; paper Table 2): MoveBall with
// TacticKind::kCharge straight at their goal's centre, kicking if lined up within the whole
// mouth; success after the kick.
#include "stp/tactics/charge_ball.h"

#include <gtest/gtest.h>

#include <cmath>

#include "active_scene.h"

namespace stp::tactics {
namespace {

using active_test::kOnFront;
using active_test::Scene;

TEST(ChargeBallTacticTest, DrivesThroughTheBallAtTheGoalsCentre) {
  Scene s({0.4, 0.3});
  s.own(1, {0.1, 0.3});
  s.opponent(3, {1.0, 0.0});  // no aim evaluation: it charges all the same
  ChargeBall t;
  EXPECT_EQ(t.name(), "charge_ball");
  EXPECT_TRUE(t.active());
  const TacticOutput out = s.run(t, 1);
  EXPECT_EQ(out.request.machine, skills::Machine::kMoveBall);
  EXPECT_EQ(out.request.params.tactic, skills::TacticKind::kCharge);
  EXPECT_EQ(out.request.params.kick, skills::KickMode::kKickIfWeCan);
  EXPECT_EQ(out.request.params.target_m, (Vec2{1.4, 0.0}));
  // The mouth from (0.4, 0.3): from atan2(-0.65, 1) to atan2(0.05, 1); half of it less 0.02.
  const double span = std::atan2(0.05, 1.0) - std::atan2(-0.65, 1.0);
  EXPECT_NEAR(out.request.params.aim_tolerance_rad, span / 2 - 0.02, 1e-12);
  EXPECT_DOUBLE_EQ(out.request.params.kick_speed_mps, 4.0);
}

TEST(ChargeBallTacticTest, SucceedsOnceTheBallFliesAtTheGoal) {
  Scene s({0.1 + kOnFront, 0.3});
  s.own(1, {0.1, 0.3});
  ChargeBall t;
  EXPECT_EQ(s.run(t, 1).status, TacticStatus::kInProgress);
  s.ball_at({0.5, 0.2}, {3.6, -0.4});
  EXPECT_EQ(s.run(t, 1).status, TacticStatus::kSucceeded);
}

TEST(ChargeBallTacticTest, WaitsDuringAStopAndPrefersTheNearerRobot) {
  Scene s({0.4, 0.3});
  s.own(1, {0.1, 0.3});
  s.own(2, {-1.0, -0.5});
  ChargeBall t;
  EXPECT_LT(s.estimate(t, 1), s.estimate(t, 2));
  s.game(world::RunState::kStopped);
  EXPECT_EQ(s.run(t, 1).request.machine, skills::Machine::kPosition);
}

}  // namespace
}  // namespace stp::tactics
