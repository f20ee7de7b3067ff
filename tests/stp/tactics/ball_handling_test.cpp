// What the active tactics share (stp/tactics/ball_handling.cpp): when the laws let them touch
// the ball, the point behind the ball, the kicker's legal pose, the ball at a robot, and the
// kick watch's memory, and the one-touch kick of our restart near walls, corners, defense areas
// and robots (restart_kick).
#include "stp/tactics/ball_handling.h"

#include <gtest/gtest.h>

#include <cmath>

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

// The referee places a free kick's ball with its edge 0.1 m from every wall (sim/referee.h,
// placement_wall_margin_m): the centre 0.1215 m in, here in the corner at their end.
constexpr double kSpotX = 1.4 - 0.1215;
constexpr double kSpotY = 1.15 - 0.1215;

// Robot centre 0.09 + 0.02 (placement wall margin) + 0.005 (noise) from a wall where it stands
// and lines up.
bool pose_inside_walls(Vec2 p) {
  return std::abs(p.x) <= 1.4 - 0.115 + 1e-9 && std::abs(p.y) <= 1.15 - 0.115 + 1e-9;
}

TEST(RestartKickTest, AnOpenDirectionIsKeptAsItIs) {
  Scene s({0.0, kSpotY});  // at the side wall; the kick along the wall toward their end
  s.own(1, {-0.5, 0.5});
  const Vec2 want{1.0, 0.0};
  BallHandlingConfig c;
  ASSERT_TRUE(kick_approach_clear(s.belief, 1, {0.0, kSpotY}, want, 0.15, c));
  const auto k = restart_kick(s.belief, 1, {0.0, kSpotY}, want * 2.0, 0.15, c);
  ASSERT_TRUE(k);
  EXPECT_EQ(k->dir, want);
  EXPECT_DOUBLE_EQ(k->off_rad, 0.0);
  // Away from the wall at the goal's centre the kicker would have to stand 0.12 m beyond the
  // wall's margin, behind the ball: shut.
  const Vec2 away = Vec2{1.4, 0.0} - Vec2{0.0, kSpotY};
  EXPECT_FALSE(kick_approach_clear(s.belief, 1, {0.0, kSpotY}, away / away.norm(), 0.15, c));
}

TEST(RestartKickTest, InTheCornerTheKickBanksOffTheSideWallTowardTheGoal) {
  const Vec2 ball{kSpotX, kSpotY};
  Scene s(ball);
  s.own(1, {0.5, 0.5});
  BallHandlingConfig c;
  const Vec2 want = Vec2{1.4, 0.0} - ball;  // the goal's centre, along the end wall
  // Standing behind the ball on that line puts the robot outside the field.
  EXPECT_FALSE(kick_approach_clear(s.belief, 1, ball, want / want.norm(), 0.15, c));
  const auto k = restart_kick(s.belief, 1, ball, want, 0.15, c);
  ASSERT_TRUE(k);
  EXPECT_TRUE(kick_approach_clear(s.belief, 1, ball, k->dir, 0.15, c));
  // The staging point 0.2 m behind must be 0.115 m (radius, 0.02 m wall margin, 0.005 m for
  // noise) from the walls, at most 0.0065 m further out than the ball on either axis: the kick
  // goes into the corner's quadrant, between -asin(0.0065 / 0.2) = -1.9 degrees and
  // 91.9 degrees. The mirror image of the wanted -83.3 degrees, 83.3 degrees, is inside: it
  // meets the side wall after 0.1 / sin(83.3) m, long before the end wall, and its rebound runs
  // at the goal's centre. Within the search step.
  const double want_heading = std::atan2(want.y, want.x);
  EXPECT_NEAR(std::atan2(k->dir.y, k->dir.x), -want_heading, 0.05 + 1e-9);
  EXPECT_LE(k->off_rad, 0.05 + 1e-9);
  EXPECT_GT(k->dir.y, 0.99);
  EXPECT_LT(k->course.y, -0.99);
  EXPECT_TRUE(pose_inside_walls(ball - k->dir * 0.15));
  EXPECT_TRUE(pose_inside_walls(ball - k->dir * 0.2));
}

TEST(RestartKickTest, ADefenseAreaBehindTheBallTurnsTheKick) {
  // The ball 0.25 m in front of their defense area (its front edge at x = 1.15), the kick wanted
  // straight back toward our half: the kicker would line up 0.2 m behind it, at x = 1.1, inside
  // the area grown by the robot's radius and the 0.03 m defense margin (x > 1.03).
  const Vec2 ball{0.9, 0.3};
  Scene s(ball);
  s.own(1, {0.0, 0.0});
  BallHandlingConfig c;
  const Vec2 want{-1.0, 0.0};
  EXPECT_FALSE(kick_approach_clear(s.belief, 1, ball, want, 0.15, c));
  const auto k = restart_kick(s.belief, 1, ball, want, 0.15, c);
  ASSERT_TRUE(k);
  // Turned kicks must keep dir.x >= -0.65 (the staging point at x <= 1.03): straight back is
  // 49.5 degrees away, but a kick at the end wall just past their goal post (0.48 m off)
  // comes back almost straight: the course nearest the wanted one.
  EXPECT_GE(k->dir.x, -0.65 - 1e-9);
  EXPECT_LT(k->course.x, -0.95);
  EXPECT_GT(k->off_rad, 0.0);
  EXPECT_LT(k->off_rad, 0.5);
  for (double back : {0.0765, 0.15, 0.2}) {
    const Vec2 p = ball - k->dir * back;
    EXPECT_TRUE(p.x <= 1.4 - 0.25 - 0.12 + 1e-9 || std::abs(p.y) >= 0.5 + 0.12 - 1e-9) << back;
  }
}

TEST(RestartKickTest, ATurnedKickNeverCrossesOurDefenseArea) {
  // The ball 0.2 m in front of our defense area's corner, wanted along our goal line: every
  // direction near it runs through our defense area; a turned kick never does.
  const Vec2 ball{-1.4 + 0.25 + 0.2, 0.7};
  Scene s(ball);
  s.own(1, {0.0, 0.0});
  BallHandlingConfig c;
  const Vec2 want{-0.5, -1.0};
  ASSERT_TRUE(kick_approach_clear(s.belief, 1, ball, want / want.norm(), 0.15, c));
  // Open and straight: restart_kick keeps a wanted direction that is open as it is.
  EXPECT_DOUBLE_EQ(restart_kick(s.belief, 1, ball, want, 0.15, c)->off_rad, 0.0);
  // A robot behind it shuts it: the turned kick must miss our defense area.
  s.own(2, ball - want / want.norm() * 0.2);
  const auto k = restart_kick(s.belief, 1, ball, want, 0.15, c);
  ASSERT_TRUE(k);
  for (double d = 0.0; d < 1.0; d += 0.01) {
    const Vec2 p = ball + k->dir * d;
    if (std::abs(p.x) > 1.4 - 0.0215 || std::abs(p.y) > 1.15 - 0.0215) break;  // a bank
    EXPECT_FALSE(p.x < -1.4 + 0.25 + 0.0215 && std::abs(p.y) < 0.5 + 0.0215) << d;
  }
}

TEST(RestartKickTest, ARobotOnTheApproachShutsThatDirection) {
  const Vec2 ball{0.0, 0.0};
  Scene s(ball);
  s.own(1, {-0.5, 0.0});
  s.own(2, {-0.2, 0.0});  // a teammate 0.2 m behind the ball on the line from their goal
  BallHandlingConfig c;
  EXPECT_FALSE(kick_approach_clear(s.belief, 1, ball, {1.0, 0.0}, 0.15, c));
  EXPECT_TRUE(kick_approach_clear(s.belief, 2, ball, {1.0, 0.0}, 0.15, c));  // itself
  const auto k = restart_kick(s.belief, 1, ball, {1.0, 0.0}, 0.15, c);
  ASSERT_TRUE(k);
  // The robot's centre at 0.2 m behind must be 0.2 m (two radii and 0.02 m) from the teammate.
  EXPECT_GE((ball - k->dir * 0.2 - Vec2{-0.2, 0.0}).norm(), 0.2 - 1e-9);
  EXPECT_GT(k->off_rad, 0.0);
}

TEST(RestartKickTest, AKickIntoTheGoalMouthIsNoBank) {
  Scene s({kSpotX, 0.0});
  EXPECT_EQ(kick_course(s.belief, {kSpotX, 0.0}, {1.0, 0.0}, {}), (Vec2{1.0, 0.0}));
  // The same kick at the end wall beside the goal comes back.
  EXPECT_EQ(kick_course(s.belief, {kSpotX, 0.8}, {1.0, 0.0}, {}), (Vec2{-1.0, 0.0}));
  // Far from every wall it goes on.
  EXPECT_EQ(kick_course(s.belief, {0.0, 0.0}, {0.0, 1.0}, {}), (Vec2{0.0, 1.0}));
}

}  // namespace
}  // namespace stp::tactics
