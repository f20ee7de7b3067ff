// The receive_deflection tactic (stp/tactics/receive_deflection.cpp; paper Table 2, Fig. 5):
// receive_pass with the deflection's aim point on their goal (eval::aim from where the robot
// meets the ball), facing between ball and goal while it waits, and success when the ball
// leaves it toward the goal.
#include "stp/tactics/receive_deflection.h"

#include <gtest/gtest.h>

#include <cmath>

#include "active_scene.h"
#include "sim/wire/angle.h"
#include "stp/eval/aim.h"
#include "stp/tactics/tactic_geometry.h"

namespace stp::tactics {
namespace {

using active_test::kShotRadius;
using active_test::Scene;
using skills::Machine;

Scene deflector_scene() {
  Scene s({0.0, 0.5});
  s.own(1, {-0.15, 0.5});
  s.own(2, {1.0, 0.5});
  return s;
}

TEST(ReceiveDeflectionTacticTest, TellsTheReceiveMachineWhereTheGoalIsOpen) {
  Scene s = deflector_scene();
  s.opponent(7, {1.33, 0.25});  // their goalie, covering the +y side seen from the robot
  ReceiveDeflection t;
  EXPECT_EQ(t.name(), "receive_deflection");
  EXPECT_TRUE(t.active());
  s.ball_at({0.0, 0.5}, {2.0, 0.0});
  const TacticOutput out = s.run(t, 2);
  EXPECT_EQ(out.request.machine, Machine::kReceive);
  // On the ball's line where the robot's front meets it.
  EXPECT_NEAR(out.request.params.target_m.x, 1.0 - active_test::kOnFront, 1e-12);
  EXPECT_NEAR(out.request.params.target_m.y, 0.5, 1e-12);
  ASSERT_TRUE(out.request.params.deflect_to_m);
  const std::vector<eval::Circle> goalie{{{1.33, 0.25}, kShotRadius}};
  const auto expected = eval::aim(out.request.params.target_m, their_goal_mouth(s.belief), goalie);
  ASSERT_TRUE(expected);
  EXPECT_NEAR(out.request.params.deflect_to_m->x, expected->target_m.x, 1e-12);
  EXPECT_NEAR(out.request.params.deflect_to_m->y, expected->target_m.y, 1e-12);
  EXPECT_LT(out.request.params.deflect_to_m->y, 0.0);  // beside the goalie, on the -y side
}

TEST(ReceiveDeflectionTacticTest, WaitsFacingHalfWayBetweenBallAndGoal) {
  Scene s = deflector_scene();
  ReceiveDeflection t;
  const TacticOutput out = s.run(t, 2);
  EXPECT_EQ(out.request.machine, Machine::kPosition);
  EXPECT_FALSE(out.request.params.face_ball);
  ASSERT_TRUE(out.request.params.deflect_to_m);
  const double to_ball = active_test::heading({1.0, 0.5}, {0.0, 0.5});  // pi
  const double to_goal = active_test::heading({1.0, 0.5}, *out.request.params.deflect_to_m);
  // Half-way from pi (the ball) toward the goal's direction (about -0.73 rad), going through
  // -pi/2: about -1.94 rad.
  const double expected =
      sim::wire::wrap_angle(to_ball + sim::wire::wrap_angle(to_goal - to_ball) / 2);
  EXPECT_NEAR(out.request.params.theta_rad, expected, 1e-12);
  EXPECT_LT(out.request.params.theta_rad, -1.5);
}

TEST(ReceiveDeflectionTacticTest, SucceedsWhenTheBallLeavesItTowardTheGoal) {
  Scene s = deflector_scene();
  ReceiveDeflection t;
  s.ball_at({0.9, 0.5}, {2.0, 0.0});  // arriving fast: in reach, not received
  EXPECT_EQ(s.run(t, 2).status, TacticStatus::kInProgress);
  s.ball_at({1.15, 0.35}, {1.5, -1.2});  // redirected down toward the open goal
  const TacticOutput out = s.run(t, 2);
  EXPECT_EQ(out.status, TacticStatus::kSucceeded);
  EXPECT_EQ(out.debug.note, "deflected");
}

}  // namespace
}  // namespace stp::tactics
