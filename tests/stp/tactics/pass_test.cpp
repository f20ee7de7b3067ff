// The pass tactic (stp/tactics/pass.cpp; paper Table 2 and section 4.1) and its two-phase ball
// model: speeds after a distance computed by hand, a kick speed that brings the ball to the
// receiver at 1.25 m/s (checked against the simulator's own ball), the aim at the receiver's
// reception segment, the blocked lane, the missing receiver, success after the kick, stoppages;
// at our free kick: the pass when it is open, else a wait at the kick's pose and then a kick
// anyway, one touch, toward the open direction (in a corner, a bank).
#include "stp/tactics/pass.h"

#include <gtest/gtest.h>

#include <cmath>

#include "active_scene.h"
#include "sim/world.h"

namespace stp::tactics {
namespace {

using active_test::kOnFront;
using active_test::kPi;
using active_test::Scene;
using skills::KickMode;
using skills::Machine;
using skills::TacticKind;

TEST(BallModelTest, SlidesThenRollsAsTheTwoPhaseModelSays) {
  // Kicked at 2 m/s it slides (4 - 4 * 25/49) / 7.2 = 0.2721 m down to 10/7 m/s, then rolls.
  EXPECT_NEAR(ball_speed_after(2.0, 0.1), std::sqrt(4.0 - 2 * 3.6 * 0.1), 1e-12);
  const double slide = (4.0 - 4.0 * 25.0 / 49.0) / 7.2;
  EXPECT_NEAR(ball_speed_after(2.0, 1.0), std::sqrt(4.0 * 25.0 / 49.0 - 0.7 * (1.0 - slide)),
              1e-12);
  EXPECT_NEAR(ball_speed_after(2.0, 1.0), 1.23746, 1e-5);
  EXPECT_EQ(ball_speed_after(1.0, 5.0), 0.0);  // it stops first
}

TEST(BallModelTest, KickSpeedForArrivalInvertsTheModelAndIsCapped) {
  // 2 m, rolling at arrival: v0^2 = (1.25^2 + 2 * 0.35 * 2) / (25/49 + 24/49 * 0.35 / 3.6).
  EXPECT_NEAR(kick_speed_for_arrival(2.0, 1.25, 4.0),
              std::sqrt((1.5625 + 1.4) / (25.0 / 49.0 + 24.0 / 49.0 * 0.35 / 3.6)), 1e-12);
  for (double d : {0.05, 0.2, 0.5, 1.0, 2.0, 3.0}) {
    EXPECT_NEAR(ball_speed_after(kick_speed_for_arrival(d, 1.25, 4.0), d), 1.25, 1e-9) << d;
  }
  EXPECT_DOUBLE_EQ(kick_speed_for_arrival(30.0, 1.25, 4.0), 4.0);
}

TEST(BallModelTest, TheSimulatedBallArrivesAtTheSpeedThePassAskedFor) {
  sim::WorldConfig config;
  config.radio.loss_rate = 0.0;
  sim::World world(config, 1);
  const Vec2 start{-1.0, -0.5};
  const Vec2 dir = Vec2{2.0, 1.0} / Vec2{2.0, 1.0}.norm();  // a lane clear of the robots
  const double distance = 1.5;
  world.place_ball(start, dir * kick_speed_for_arrival(distance, 1.25, 4.0));
  world.start_running();
  double arrival = -1.0;
  for (int i = 0; i < world.rate().ticks(5.0) && arrival < 0; ++i) {
    world.step();
    const auto ball = world.truth().ball;
    if ((ball.pos_m - start).norm() >= distance) arrival = ball.vel_mps.norm();
  }
  EXPECT_NEAR(arrival, 1.25, 0.1);
}

Scene pass_scene() {
  Scene s({0.0, 0.0});
  s.own(1, {-0.15, 0.0});
  s.own(2, {1.5, 0.5});
  s.bind(3, 2);  // `pass 3`: role 3 is robot 2
  return s;
}

TEST(PassTacticTest, AimsAtTheReceiverAndKicksForASoftArrival) {
  Scene s = pass_scene();
  Pass t(RoleRef{3});
  EXPECT_EQ(t.name(), "pass");
  EXPECT_TRUE(t.active());
  const TacticOutput out = s.run(t, 1);
  EXPECT_EQ(out.request.machine, Machine::kMoveBall);
  EXPECT_EQ(out.request.params.tactic, TacticKind::kPass);
  EXPECT_EQ(out.request.params.kick, KickMode::kKickIfWeCan);
  EXPECT_NEAR(out.request.params.target_m.x, 1.5, 1e-9);  // the open segment's centre
  EXPECT_NEAR(out.request.params.target_m.y, 0.5, 1e-9);
  // 1.5811 m to the receiver less its front and the ball's radius: v0 = 2.1597 m/s, and the
  // ball arrives between 1 and 1.5 m/s.
  const double travel = Vec2{1.5, 0.5}.norm() - kOnFront;
  EXPECT_NEAR(out.request.params.kick_speed_mps, 2.159662, 1e-5);
  const double arrival = ball_speed_after(out.request.params.kick_speed_mps, travel);
  EXPECT_GT(arrival, 1.0);
  EXPECT_LT(arrival, 1.5);
  // The Kick skill's tolerance: half the segment's span (atan(0.09 / 1.5811)) less 0.02.
  EXPECT_NEAR(out.request.params.aim_tolerance_rad, std::atan(0.09 / Vec2{1.5, 0.5}.norm()) - 0.02,
              1e-9);
  EXPECT_EQ(out.status, TacticStatus::kInProgress);
}

TEST(PassTacticTest, ObstacleOnOneSideOfTheLaneMovesTheAimToTheOtherSide) {
  Scene s = pass_scene();
  // An opponent just below the lane's centre line, half-way: the open part is the upper end.
  s.opponent(4, {0.75, 0.25 - 0.12});
  Pass t(RoleRef{3});
  const TacticOutput out = s.run(t, 1);
  ASSERT_EQ(out.request.machine, Machine::kMoveBall);
  const Vec2 across = Vec2{-0.5, 1.5} / Vec2{-0.5, 1.5}.norm();  // toward +y of the pass
  const double side = (out.request.params.target_m - Vec2{1.5, 0.5}).dot(across);
  EXPECT_GT(side, 0.0);
  EXPECT_LE(side, 0.09 + 1e-9);
}

TEST(PassTacticTest, BlockedLaneKeepsTheBallFacingTheReceiver) {
  Scene s = pass_scene();
  s.opponent(4, {0.75, 0.25});  // on the lane
  Pass t(RoleRef{3});
  const TacticOutput out = s.run(t, 1);
  EXPECT_EQ(out.request.machine, Machine::kDribbleToPoint);
  EXPECT_EQ(out.request.params.kick, KickMode::kNoKick);
  EXPECT_EQ(out.request.params.target_m, (Vec2{0.0, 0.0}));
  EXPECT_NEAR(out.request.params.theta_rad, std::atan2(0.5, 1.5), 1e-12);
  EXPECT_EQ(out.debug.note, "lane blocked");
}

TEST(PassTacticTest, AReceiverOnItsWayIsWaitedForThenPassedToAnyway) {
  Scene s = pass_scene();
  s.belief.own[1].vel_mps = {0.0, 1.0};  // robot 2 still running to its spot
  Pass t(RoleRef{3});
  TacticOutput out = s.run(t, 1);
  EXPECT_EQ(out.request.machine, Machine::kDribbleToPoint);
  EXPECT_EQ(out.request.params.kick, KickMode::kNoKick);
  EXPECT_EQ(out.debug.note, "wait for receiver");
  // 0.5 s later it still runs: still waiting; at 0.6 s of open lane the pass goes anyway.
  s.belief.time = sim::wire::Time{120};
  EXPECT_EQ(s.run(t, 1).debug.note, "wait for receiver");
  s.belief.time = sim::wire::Time{144};
  out = s.run(t, 1);
  EXPECT_EQ(out.request.machine, Machine::kMoveBall);
  EXPECT_EQ(out.request.params.kick, KickMode::kKickIfWeCan);
  // Once decided, the kick stays decided while the lane is open.
  s.belief.time = sim::wire::Time{152};
  EXPECT_EQ(s.run(t, 1).request.machine, Machine::kMoveBall);
  // A receiver that has stopped is passed to at once.
  Scene still = pass_scene();
  Pass u(RoleRef{3});
  EXPECT_EQ(still.run(u, 1).request.machine, Machine::kMoveBall);
}

TEST(PassTacticTest, WithoutAReceiverItWaitsBehindTheBall) {
  Scene s = pass_scene();
  Pass t(RoleRef{2});  // role 2 is bound to nobody
  const TacticOutput out = s.run(t, 1);
  EXPECT_EQ(out.request.machine, Machine::kPosition);
  EXPECT_EQ(out.debug.note, "no receiver");
  EXPECT_TRUE(out.request.params.avoid_ball);
}

TEST(PassTacticTest, SucceedsWhenTheBallHeadsForTheReceiverAfterTheKick) {
  Scene s = pass_scene();
  s.ball_at({-0.15 + kOnFront, 0.0});
  s.move_own(1, {-0.15, 0.0});
  Pass t(RoleRef{3});
  EXPECT_EQ(s.run(t, 1).status, TacticStatus::kInProgress);
  const Vec2 dir = Vec2{1.5, 0.5} / Vec2{1.5, 0.5}.norm();
  s.ball_at(dir * 0.2, dir * 2.0);
  EXPECT_EQ(s.run(t, 1).status, TacticStatus::kSucceeded);

  Scene w = pass_scene();
  w.ball_at({-0.15 + kOnFront, 0.0});
  Pass wrong(RoleRef{3});
  w.run(wrong, 1);
  w.ball_at({0.2, -0.1}, {2.0, -1.0});  // kicked, but not toward the receiver
  EXPECT_EQ(w.run(wrong, 1).status, TacticStatus::kInProgress);
}

TEST(PassTacticTest, WaitsDuringAStopAndPrefersTheNearerRobot) {
  Scene s = pass_scene();
  s.own(3, {-1.0, -0.8});
  Pass t(RoleRef{3});
  EXPECT_LT(s.estimate(t, 1), s.estimate(t, 3));
  s.game(world::RunState::kStopped);
  const TacticOutput out = s.run(t, 1);
  EXPECT_EQ(out.request.machine, Machine::kPosition);
  EXPECT_GE(out.request.params.target_m.norm(), 0.61 - 1e-9);
  EXPECT_DOUBLE_EQ(out.request.params.ball_keep_out_m, 0.5);
}

// Our free kick in the corner (the ball's edge 0.1 m from both walls), the kicker at the pose
// position_for_kick gave it, the receiver 0.7 m down the side wall with an opponent on the lane.
Scene corner_free_kick() {
  const Vec2 ball{1.4 - 0.1215, 1.15 - 0.1215};
  Scene s(ball);
  s.own(1, ball - Vec2{0.0, 0.15}, kPi / 2);
  s.own(2, {0.58, 1.0285});
  s.opponent(4, {0.9, 1.0});
  s.bind(2, 2);
  s.game(world::RunState::kRestartReady, world::Restart::kDirectFreeKick, true);
  s.belief.game.since = sim::wire::Time{1000};
  s.belief.time = s.belief.game.since;
  return s;
}

TEST(PassTacticTest, AtOurFreeKickWithNoLaneItWaitsThenKicksAnyway) {
  Scene s = corner_free_kick();
  const Vec2 ball = s.belief.ball.pos_m;
  Pass t(RoleRef{2});
  PassConfig defaults;
  const double wait_s = defaults.handling.restart.wait_s;
  // Before the wait is over it stands off the ball at the pose of its kick: no touch.
  s.belief.time = s.belief.game.since + s.belief.rate.ticks(wait_s - 0.5);
  TacticOutput out = s.run(t, 1);
  EXPECT_EQ(out.request.machine, Machine::kPosition);
  EXPECT_TRUE(out.request.params.avoid_ball);
  EXPECT_EQ(out.debug.note, "wait for lane");
  EXPECT_NEAR((out.request.params.target_m - ball).norm(), defaults.handling.approach_m, 1e-9);
  // Then it kicks: MoveBall, kick on, never a dribble, at least min_kick_mps, along a direction
  // it can take with one touch; with the goal shut from the corner, into the side wall.
  s.belief.time = s.belief.game.since + s.belief.rate.ticks(wait_s + 0.1);
  out = s.run(t, 1);
  EXPECT_EQ(out.request.machine, Machine::kMoveBall);
  EXPECT_EQ(out.request.params.kick, KickMode::kKickIfWeCan);
  EXPECT_GE(out.request.params.kick_speed_mps, defaults.handling.restart.min_kick_mps);
  const Vec2 d = out.request.params.target_m - ball;
  EXPECT_TRUE(kick_approach_clear(s.belief, 1, ball, d / d.norm(), 0.15, defaults.handling));
  EXPECT_EQ(out.debug.note, "restart kick");
  // The choice is kept: the lane opening now does not turn it into a pass.
  s.move_opponent(4, {0.0, -0.5});
  EXPECT_EQ(s.run(t, 1).debug.note, "restart kick");
}

TEST(PassTacticTest, AtOurFreeKickAnOpenKickableLaneIsPassedAtOnce) {
  Scene s(Vec2{0.0, 1.15 - 0.1215});  // at the side wall; the receiver along it
  s.own(1, {-0.15, 1.0285}, 0.0);
  s.own(2, {0.8, 1.0285});
  s.bind(2, 2);
  s.game(world::RunState::kRestartReady, world::Restart::kDirectFreeKick, true);
  Pass t(RoleRef{2});
  const TacticOutput out = s.run(t, 1);
  EXPECT_EQ(out.request.machine, Machine::kMoveBall);
  EXPECT_EQ(out.request.params.kick, KickMode::kKickIfWeCan);
  EXPECT_EQ(out.debug.note, "restart pass");
  EXPECT_NEAR(out.request.params.target_m.y, 1.0285, 0.05);  // at the receiver
}

}  // namespace
}  // namespace stp::tactics
