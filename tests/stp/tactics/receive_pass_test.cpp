// The receive_pass tactic (stp/tactics/receive_pass.cpp; paper Tables 2 and 8): it holds its
// place before the pass, meets a coming ball at its projection on the ball's line, succeeds with
// the ball at the robot, fails once the ball is past it, and collects a pass that stopped short.
#include "stp/tactics/receive_pass.h"

#include <gtest/gtest.h>

#include <cmath>

#include "active_scene.h"

namespace stp::tactics {
namespace {

using active_test::kOnFront;
using active_test::kPi;
using active_test::Scene;
using skills::Machine;

Scene receiver_scene() {
  Scene s({0.0, 0.0});
  s.own(1, {-0.15, 0.0});
  s.own(2, {1.0, 0.2}, kPi);
  return s;
}

TEST(ReceivePassTacticTest, BeforeThePassItHoldsWhereItStartedFacingTheBall) {
  Scene s = receiver_scene();
  ReceivePass t;
  EXPECT_EQ(t.name(), "receive_pass");
  EXPECT_TRUE(t.active());
  TacticOutput out = s.run(t, 2);
  EXPECT_EQ(out.request.machine, Machine::kPosition);
  // On the front edge of their defense area grown by the placement margin (x = 1.0, to rounding).
  EXPECT_NEAR((out.request.params.target_m - Vec2{1.0, 0.2}).norm(), 0.0, 1e-9);
  EXPECT_TRUE(out.request.params.face_ball);
  EXPECT_EQ(out.status, TacticStatus::kInProgress);
  s.move_own(2, {1.03, 0.18});  // drifted: it goes back, the passer aims there
  out = s.run(t, 2);
  // On the front edge of their defense area grown by the placement margin (x = 1.0, to rounding).
  EXPECT_NEAR((out.request.params.target_m - Vec2{1.0, 0.2}).norm(), 0.0, 1e-9);
  EXPECT_FALSE(t.ball_coming());
}

TEST(ReceivePassTacticTest, MeetsTheComingBallAtItsProjectionOnTheBallsLine) {
  Scene s = receiver_scene();
  ReceivePass t;
  s.run(t, 2);
  const Vec2 v{2.0, 0.3};
  s.ball_at({0.1, 0.0}, v);
  const TacticOutput out = s.run(t, 2);
  EXPECT_TRUE(t.ball_coming());
  EXPECT_EQ(out.request.machine, Machine::kReceive);
  const Vec2 u = v / v.norm();
  const Vec2 target = out.request.params.target_m;
  // On the line: no offset across it; at the projection of the robot's front (its centre less
  // the 0.0965 m to the plate and the ball's centre): that much less far along it.
  EXPECT_NEAR(u.cross(target - Vec2{0.1, 0.0}), 0.0, 1e-12);
  EXPECT_NEAR((target - Vec2{0.1, 0.0}).dot(u), (Vec2{1.0, 0.2} - Vec2{0.1, 0.0}).dot(u) - kOnFront,
              1e-12);
  EXPECT_NEAR(out.request.params.theta_rad, std::atan2(-v.y, -v.x), 1e-12);  // facing the ball
}

TEST(ReceivePassTacticTest, ARobotWithItsFrontOnTheLineKeepsItsMeetingPoint) {
  Scene s = receiver_scene();
  ReceivePass t;
  s.ball_at({0.0, 0.2}, {2.0, 0.0});
  const Vec2 first = s.run(t, 2).request.params.target_m;
  EXPECT_NEAR(first.x, 1.0 - kOnFront, 1e-12);
  // Standing where the Receive machine puts it (its front at the point, facing the ball), the
  // robot is given the same point again: it does not run ahead of the ball.
  s.move_own(2, first + Vec2{kOnFront, 0.0});
  s.ball_at({0.2, 0.2}, {1.9, 0.0});
  const Vec2 again = s.run(t, 2).request.params.target_m;
  EXPECT_NEAR(again.x, first.x, 1e-12);
  EXPECT_NEAR(again.y, first.y, 1e-12);
}

TEST(ReceivePassTacticTest, ABallGoingElsewhereIsNoPass) {
  Scene s = receiver_scene();
  ReceivePass t;
  s.ball_at({0.1, 0.0}, {-2.0, 0.0});  // away
  EXPECT_EQ(s.run(t, 2).request.machine, Machine::kPosition);
  s.ball_at({0.1, 0.0}, {0.0, 2.0});  // across, passing 0.9 m from the robot
  EXPECT_EQ(s.run(t, 2).request.machine, Machine::kPosition);
  s.ball_at({0.1, 0.0}, {0.3, 0.0});  // toward it, but a dribble, not a pass
  EXPECT_EQ(s.run(t, 2).request.machine, Machine::kPosition);
}

TEST(ReceivePassTacticTest, SucceedsWithTheBallAtTheRobot) {
  Scene s = receiver_scene();
  ReceivePass t;
  s.ball_at({1.0 - kOnFront, 0.2}, {2.0, 0.0});  // arriving fast: not yet received
  EXPECT_EQ(s.run(t, 2).status, TacticStatus::kInProgress);
  s.ball_at({1.0 - kOnFront, 0.2}, {0.1, 0.0});  // trapped
  EXPECT_EQ(s.run(t, 2).status, TacticStatus::kSucceeded);
  s.ball_at({0.5, 0.5}, {});
  s.belief.ball.on_dribbler_of = tracking::RobotRef{tracking::Side::kOwn, 2};
  EXPECT_EQ(s.run(t, 2).status, TacticStatus::kSucceeded);  // occluded on the dribbler
}

TEST(ReceivePassTacticTest, FailsOnceTheBallIsPastIt) {
  Scene s = receiver_scene();
  ReceivePass t;
  s.ball_at({0.0, 0.2}, {2.0, 0.0});
  EXPECT_EQ(s.run(t, 2).status, TacticStatus::kInProgress);
  s.ball_at({1.2, 0.2}, {1.8, 0.0});  // 0.2 m past: still within passed_m (0.25 m)
  EXPECT_EQ(s.run(t, 2).status, TacticStatus::kInProgress);
  s.ball_at({1.3, 0.2}, {1.8, 0.0});
  EXPECT_EQ(s.run(t, 2).status, TacticStatus::kFailed);
}

TEST(ReceivePassTacticTest, APassThatStopsShortIsCollected) {
  Scene s = receiver_scene();
  ReceivePass t;
  s.ball_at({0.0, 0.2}, {1.0, 0.0});
  s.run(t, 2);
  s.ball_at({0.5, 0.2}, {0.1, 0.0});
  const TacticOutput out = s.run(t, 2);
  EXPECT_EQ(out.request.machine, Machine::kMoveBall);
  EXPECT_EQ(out.request.params.kick, skills::KickMode::kNoKick);
  EXPECT_EQ(out.debug.note, "collect");
}

TEST(ReceivePassTacticTest, EstimatePrefersTheRobotNearerTheBallsLine) {
  Scene s = receiver_scene();
  s.own(3, {1.0, 0.9});
  ReceivePass t;
  s.ball_at({0.0, 0.0}, {2.0, 0.0});
  EXPECT_LT(s.estimate(t, 2), s.estimate(t, 3));
}

TEST(ReceivePassTacticTest, HoldsOutsideTheCircleDuringAStop) {
  Scene s({0.0, 0.0});
  s.own(2, {0.3, 0.0});
  ReceivePass t;
  s.game(world::RunState::kStopped);
  const TacticOutput out = s.run(t, 2);
  EXPECT_EQ(out.request.machine, Machine::kPosition);
  EXPECT_NEAR(out.request.params.target_m.norm(), 0.61, 1e-9);
  EXPECT_DOUBLE_EQ(out.request.params.ball_keep_out_m, 0.5);
}

}  // namespace
}  // namespace stp::tactics
