// What the active tactics share (stp/tactics/ball_handling.cpp): when the laws let them touch
// the ball, the point behind the ball, the kicker's legal pose, the ball at a robot, and the
// kick watch's memory.
#include "stp/tactics/ball_handling.h"

#include <gtest/gtest.h>

#include "active_scene.h"

namespace stp::tactics {
namespace {

using active_test::kOnFront;
using active_test::Scene;
using world::Restart;
using world::RunState;

TEST(BallHandlingTest, MayTouchTheBallAsTheLawsAndTheRefBoxSay) {
  const auto game = [](RunState run, Restart restart, bool ours) {
    world::GameState g;
    g.run = run;
    g.restart = restart;
    g.restart_ours = ours;
    return g;
  };
  EXPECT_TRUE(may_touch_ball(game(RunState::kRunning, Restart::kNone, false)));
  EXPECT_TRUE(may_touch_ball(game(RunState::kHalted, Restart::kNone, false)));
  EXPECT_FALSE(may_touch_ball(game(RunState::kStopped, Restart::kNone, false)));
  EXPECT_FALSE(may_touch_ball(game(RunState::kRestartSetup, Restart::kKickoff, true)));
  EXPECT_FALSE(may_touch_ball(game(RunState::kRestartSetup, Restart::kPenalty, true)));
  EXPECT_TRUE(may_touch_ball(game(RunState::kRestartSetup, Restart::kDirectFreeKick, true)));
  EXPECT_TRUE(may_touch_ball(game(RunState::kRestartSetup, Restart::kIndirectFreeKick, true)));
  EXPECT_FALSE(may_touch_ball(game(RunState::kRestartSetup, Restart::kDirectFreeKick, false)));
  EXPECT_TRUE(may_touch_ball(game(RunState::kRestartReady, Restart::kKickoff, true)));
  EXPECT_FALSE(may_touch_ball(game(RunState::kRestartReady, Restart::kKickoff, false)));
  EXPECT_TRUE(restart_ready(game(RunState::kRestartReady, Restart::kPenalty, true)));
  EXPECT_FALSE(restart_ready(game(RunState::kRestartSetup, Restart::kPenalty, true)));
  EXPECT_FALSE(restart_ready(game(RunState::kHalted, Restart::kNone, false)));
}

TEST(BallHandlingTest, BehindTheBallIsOnTheLineFromTheAim) {
  const Vec2 p = behind_ball({0.2, 0.1}, {1.0, 0.7}, 0.15);
  EXPECT_NEAR(p.x, 0.2 - 0.15 * 0.8, 1e-12);
  EXPECT_NEAR(p.y, 0.1 - 0.15 * 0.6, 1e-12);
  const Vec2 q = behind_ball({0.2, 0.1}, {0.2, 0.1}, 0.15);  // no aim: toward our goal
  EXPECT_NEAR(q.x, 0.05, 1e-12);
  EXPECT_NEAR(q.y, 0.1, 1e-12);
}

TEST(BallHandlingTest, TheKickersPoseStaysInsideTheWalls) {
  Scene s({0.0, 1.12});  // against the +y wall; kicking down the field toward -y
  const KickerPose pose = kicker_pose(s.belief, {0.0, 1.12}, {0.0, 0.0}, 0.15, {});
  EXPECT_NEAR(pose.pos_m.y, 1.15 - 0.09 - 0.02, 1e-12);
  EXPECT_NEAR(pose.theta_rad, -active_test::kPi / 2, 1e-12);
}

TEST(BallHandlingTest, TheBallIsAtARobotOnItsFrontOrOnItsDribbler) {
  Scene s({kOnFront, 0.0});
  s.own(1, {0.0, 0.0});
  const world::OwnRobot& r = s.belief.own[0];
  EXPECT_TRUE(ball_at_robot(s.belief, r, {}));
  s.ball_at({kOnFront, 0.0}, {0.8, 0.0});  // passing by fast
  EXPECT_FALSE(ball_at_robot(s.belief, r, {}));
  s.ball_at({0.5, 0.0});
  EXPECT_FALSE(ball_at_robot(s.belief, r, {}));
  s.belief.ball.on_dribbler_of = tracking::RobotRef{tracking::Side::kOpponent, 1};
  EXPECT_FALSE(ball_at_robot(s.belief, r, {}));  // their robot 1, not ours
  s.belief.ball.on_dribbler_of = tracking::RobotRef{tracking::Side::kOwn, 1};
  EXPECT_TRUE(ball_at_robot(s.belief, r, {}));
}

TEST(BallHandlingTest, TheKickWatchForgetsAVisitToTheBallAfterItsMemory) {
  Scene s({kOnFront, 0.0});
  s.own(1, {0.0, 0.0});
  KickWatch watch;
  const world::OwnRobot& r = s.belief.own[0];
  EXPECT_FALSE(watch.update(s.belief, r, {1.4, 0.0}, 0.1));
  EXPECT_TRUE(watch.was_near());
  s.ball_at({0.4, 0.0}, {0.3, 0.0});  // rolling off slowly: no kick
  for (int i = 0; i < 15; ++i) EXPECT_FALSE(watch.update(s.belief, r, {1.4, 0.0}, 0.1));
  s.ball_at({0.6, 0.0}, {3.0, 0.0});  // 16 frames (0.53 s) after the robot had it
  EXPECT_FALSE(watch.update(s.belief, r, {1.4, 0.0}, 0.1));
  EXPECT_FALSE(watch.was_near());

  KickWatch fresh;
  s.ball_at({kOnFront, 0.0});
  fresh.update(s.belief, r, {1.4, 0.0}, 0.1);
  s.ball_at({0.6, 0.0}, {3.0, 0.0});
  EXPECT_TRUE(fresh.update(s.belief, r, {1.4, 0.0}, 0.1));
  s.ball_at({0.9, 0.5}, {0.0, 0.0});
  EXPECT_TRUE(fresh.update(s.belief, r, {1.4, 0.0}, 0.1));  // latched
}

}  // namespace
}  // namespace stp::tactics
