// The position_for_kick tactic (stp/tactics/position_for_kick.cpp; paper Table 2): 0.15 m behind
// the ball on the line from the aim (eval::aim at their goal) through the ball, facing the aim,
// around the ball without touching it; out of the circle while the 500 mm rule holds; success
// in the pose once the restart is ours to take; in a corner, a pose it can reach and kick from.
#include "stp/tactics/position_for_kick.h"

#include <gtest/gtest.h>

#include <cmath>

#include "active_scene.h"
#include "stp/eval/aim.h"
#include "stp/tactics/tactic_geometry.h"

namespace stp::tactics {
namespace {

using active_test::kShotRadius;
using active_test::Scene;
using skills::Machine;
using world::Restart;
using world::RunState;

TEST(PositionForKickTacticTest, StandsBehindTheBallOnTheLineFromTheAim) {
  Scene s({0.5, 0.3});
  s.own(1, {-0.5, 0.0});
  s.opponent(4, {1.3, 0.1});  // their goalie
  s.game(RunState::kRestartSetup, Restart::kIndirectFreeKick, true);
  PositionForKick t;
  EXPECT_EQ(t.name(), "position_for_kick");
  EXPECT_TRUE(t.active());
  const TacticOutput out = s.run(t, 1);
  const std::vector<eval::Circle> goalie{{{1.3, 0.1}, kShotRadius}};
  const auto aim = eval::aim({0.5, 0.3}, their_goal_mouth(s.belief), goalie);
  ASSERT_TRUE(aim);
  const Vec2 u = (aim->target_m - Vec2{0.5, 0.3}) / (aim->target_m - Vec2{0.5, 0.3}).norm();
  const Vec2 expected = Vec2{0.5, 0.3} - u * 0.15;
  EXPECT_EQ(out.request.machine, Machine::kPosition);
  EXPECT_NEAR(out.request.params.target_m.x, expected.x, 1e-12);
  EXPECT_NEAR(out.request.params.target_m.y, expected.y, 1e-12);
  EXPECT_NEAR(out.request.params.theta_rad, std::atan2(u.y, u.x), 1e-12);
  EXPECT_TRUE(out.request.params.avoid_ball);
  EXPECT_DOUBLE_EQ(out.request.params.ball_keep_out_m, 0.0);
  ASSERT_TRUE(out.debug.aim_m);
  EXPECT_EQ(*out.debug.aim_m, aim->target_m);
}

TEST(PositionForKickTacticTest, KeepsOutOfTheCircleDuringAStop) {
  Scene s({0.5, 0.3});
  s.own(1, {-0.5, 0.0});
  s.game(RunState::kStopped);
  PositionForKick t;
  const TacticOutput out = s.run(t, 1);
  EXPECT_NEAR((out.request.params.target_m - Vec2{0.5, 0.3}).norm(), 0.61, 1e-9);
  EXPECT_DOUBLE_EQ(out.request.params.ball_keep_out_m, 0.5);
}

TEST(PositionForKickTacticTest, SucceedsInItsPoseOnceTheRestartIsOursToTake) {
  Scene s({0.5, 0.0});
  s.own(1, {0.35, 0.0}, 0.0);  // 0.15 m behind, facing the open goal's centre
  PositionForKick t;
  s.game(RunState::kRestartSetup, Restart::kKickoff, true);
  EXPECT_EQ(s.run(t, 1).status, TacticStatus::kInProgress);  // a kickoff waits for ' '
  s.game(RunState::kRestartReady, Restart::kKickoff, true);
  EXPECT_EQ(s.run(t, 1).status, TacticStatus::kSucceeded);
  PositionForKick free_kick;
  s.game(RunState::kRestartSetup, Restart::kDirectFreeKick, true);
  EXPECT_EQ(s.run(free_kick, 1).status, TacticStatus::kSucceeded);  // no ' ' for free kicks
  PositionForKick theirs;
  s.game(RunState::kRestartSetup, Restart::kDirectFreeKick, false);
  EXPECT_EQ(s.run(theirs, 1).status, TacticStatus::kInProgress);
}

TEST(PositionForKickTacticTest, EstimatePrefersTheNearerRobot) {
  Scene s({0.5, 0.3});
  s.own(1, {0.2, 0.2});
  s.own(2, {-1.0, -0.9});
  PositionForKick t;
  EXPECT_LT(s.estimate(t, 1), s.estimate(t, 2));
}

TEST(PositionForKickTacticTest, InTheCornerItStandsWhereItCanKickFrom) {
  // The referee's free kick spot in the corner: the ball's edge 0.1 m from both walls. Behind
  // the ball on the line from their goal is outside the field; clamped inside, that pose would
  // overlap the ball (0.03 m from it) and never be reached. The kick banks off the side wall.
  const Vec2 ball{1.4 - 0.1215, 1.15 - 0.1215};
  Scene s(ball);
  s.own(1, {0.3, 0.3});
  s.game(RunState::kRestartReady, Restart::kDirectFreeKick, true);
  PositionForKick t;
  const TacticOutput out = s.run(t, 1);
  const Vec2 pose = out.request.params.target_m;
  EXPECT_NEAR((pose - ball).norm(), 0.15, 1e-9);
  // The robot's radius, the 0.02 m wall margin and 0.005 m for noise.
  EXPECT_LE(pose.x, 1.4 - 0.115 + 1e-9);
  EXPECT_LE(pose.y, 1.15 - 0.115 + 1e-9);
  // Facing from the pose through the ball, toward the side wall.
  const double through = active_test::heading(pose, ball);
  EXPECT_NEAR(out.request.params.theta_rad, through, 1e-9);
  EXPECT_GT(std::sin(through), 0.99);
  // Standing there it is ready: the play can step on to the kick.
  s.move_own(1, pose);
  s.belief.own[0].theta_rad = through;
  EXPECT_EQ(s.run(t, 1).status, TacticStatus::kSucceeded);
}

}  // namespace
}  // namespace stp::tactics
