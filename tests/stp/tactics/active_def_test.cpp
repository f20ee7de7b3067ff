// The active_def tactic (stp/tactics/active_def.cpp; paper Table 2): MoveBall with kKickIfWeCan
// toward the coordinate, or the clearing aim of clear.h without one; success after the kick; a
// moving ball met at the first point of its path the robot reaches in time; an opponent with the
// ball guarded from between it and our goal, then challenged, with hysteresis on each choice.
#include "stp/tactics/active_def.h"

#include <gtest/gtest.h>

#include <cmath>

#include "active_scene.h"
#include "stp/world/world_model.h"

namespace stp::tactics {
namespace {

using active_test::kOnFront;
using active_test::Scene;
using skills::KickMode;
using skills::Machine;
using skills::TacticKind;

TEST(ActiveDefTacticTest, KicksTowardTheCoordinateWhenLinedUp) {
  Scene s({-0.8, 0.3});
  s.own(1, {-1.0, 0.3});
  ActiveDef t(Coordinate{Coordinate::Origin::kAbsolute, {0.0, 1.0}});
  EXPECT_EQ(t.name(), "active_def");
  EXPECT_TRUE(t.active());
  const TacticOutput out = s.run(t, 1);
  EXPECT_EQ(out.request.machine, Machine::kMoveBall);
  EXPECT_EQ(out.request.params.tactic, TacticKind::kClear);
  EXPECT_EQ(out.request.params.kick, KickMode::kKickIfWeCan);
  EXPECT_EQ(out.request.params.target_m, (Vec2{0.0, 1.0}));
  EXPECT_DOUBLE_EQ(out.request.params.aim_tolerance_rad, 0.3);
  EXPECT_TRUE(out.request.params.avoid_our_defense_area);
}

TEST(ActiveDefTacticTest, WithoutACoordinateItClearsThroughTheOpenWay) {
  Scene s({-0.8, 0.3});
  s.own(1, {-1.0, 0.3});
  s.opponent(3, {-0.4, 0.3});
  ActiveDef t(std::nullopt);
  const TacticOutput out = s.run(t, 1);
  const auto expected = clear_aim(s.belief, 1, ClearConfig{}, std::nullopt);
  ASSERT_TRUE(expected);
  EXPECT_EQ(out.request.params.target_m, expected->target_m);
  EXPECT_NEAR(out.request.params.aim_tolerance_rad, expected->width_rad / 2 - 0.02, 1e-12);
}

TEST(ActiveDefTacticTest, SucceedsAfterTheKickAndWaitsDuringAStop) {
  Scene s({-1.0 + kOnFront, 0.3});
  s.own(1, {-1.0, 0.3});
  ActiveDef t(Coordinate{Coordinate::Origin::kAbsolute, {0.0, 1.0}});
  EXPECT_EQ(s.run(t, 1).status, TacticStatus::kInProgress);
  const Vec2 dir = (Vec2{0.0, 1.0} - Vec2{-0.7, 0.5}) / (Vec2{0.0, 1.0} - Vec2{-0.7, 0.5}).norm();
  s.ball_at({-0.7, 0.5}, dir * 3.5);
  EXPECT_EQ(s.run(t, 1).status, TacticStatus::kSucceeded);
  s.game(world::RunState::kStopped);
  ActiveDef w(std::nullopt);
  EXPECT_EQ(s.run(w, 1).request.machine, Machine::kPosition);
}

// The proximity the world model fills in, which the holder test reads.
void near(Scene& s) {
  s.belief.proximity = world::ball_proximity(s.belief);
}

TEST(ActiveDefTacticTest, InterceptMeetsTheBallAtTheFirstPointOfItsPathTheRobotReachesInTime) {
  // A ball rolling at 1.5 m/s from (0.6, 0.1) toward our goal; the robot stands off its line,
  // ahead of it.
  Scene s({0.6, 0.1});
  s.ball_at({0.6, 0.1}, {-1.5, 0.0});
  s.own(1, {-0.6, 0.3});
  const ActiveDefConfig config;
  const std::optional<Intercept> meet = intercept_point(s.belief, 1, config);
  ASSERT_TRUE(meet);
  // On the ball's path, the robot's centre on the path beyond the ball (front on the ball).
  EXPECT_NEAR(meet->ball_m.y, 0.1, 1e-9);
  EXPECT_NEAR(meet->robot_m.y, 0.1, 1e-9);
  EXPECT_NEAR(meet->ball_m.x - meet->robot_m.x, kOnFront, 1e-9);
  EXPECT_LT(meet->ball_m.x, 0.6);
  // The ball gets there at t_s by the rolling model, and the robot in time; a step earlier it
  // would not have.
  EXPECT_NEAR(0.6 - meet->ball_m.x, ball_travel_m(1.5, meet->t_s, 4.0), 1e-9);
  EXPECT_LE(time_to_reach(s.belief, 1, meet->robot_m) + config.intercept_margin_s, meet->t_s);
  const double earlier = meet->t_s - config.intercept_step_s;
  const Vec2 before{0.6 - ball_travel_m(1.5, earlier, 4.0) - kOnFront, 0.1};
  EXPECT_GT(time_to_reach(s.belief, 1, before) + config.intercept_margin_s, earlier);

  near(s);
  ActiveDef t(std::nullopt);
  const TacticOutput out = s.run(t, 1);
  EXPECT_EQ(t.mode(), ActiveDef::Mode::kIntercept);
  EXPECT_EQ(out.request.machine, Machine::kPosition);
  EXPECT_EQ(out.request.params.target_m, meet->robot_m);
  EXPECT_NEAR(out.request.params.theta_rad, 0.0, 1e-9);  // facing the oncoming ball
  // A still ball is nothing to intercept.
  s.ball_at({0.6, 0.1});
  EXPECT_FALSE(intercept_point(s.belief, 1, config));
}

TEST(ActiveDefTacticTest, GuardsBetweenTheHeldBallAndOurGoalThenClosesIn) {
  // Opponent 5 holds the ball at (-0.3, 0.4); our robot starts on the far side of it.
  Scene s({-0.3, 0.4});
  s.opponent(5, {-0.2, 0.4}).own(1, {0.3, -0.3});
  near(s);
  // A short challenge reach, so that only being goal-side starts one here.
  ActiveDefConfig config;
  config.challenge_m = 0.2;
  const Vec2 g = guard_point(s.belief, config);
  // guard_m from the ball on the line from the ball to our goal's centre (-1.4, 0).
  const Vec2 to_goal = Vec2{-1.4, 0.0} - Vec2{-0.3, 0.4};
  EXPECT_NEAR((g - s.belief.ball.pos_m).norm(), config.guard_m, 1e-9);
  EXPECT_NEAR(to_goal.cross(g - s.belief.ball.pos_m), 0.0, 1e-9);
  EXPECT_GT((g - s.belief.ball.pos_m).dot(to_goal), 0.0);

  ActiveDef t(std::nullopt, config);
  TacticOutput out = s.run(t, 1);
  EXPECT_EQ(t.mode(), ActiveDef::Mode::kGuard);
  EXPECT_EQ(out.request.machine, Machine::kPosition);
  EXPECT_EQ(out.request.params.target_m, g);
  EXPECT_TRUE(out.request.params.face_ball);
  // At the guard point it is goal-side: it closes in with MoveBall (GotoBall steals).
  s.move_own(1, g);
  near(s);
  out = s.run(t, 1);
  EXPECT_EQ(t.mode(), ActiveDef::Mode::kChallenge);
  EXPECT_EQ(out.request.machine, Machine::kMoveBall);
  // Hysteresis: 0.2 m off the line would not start a challenge, but it keeps one going.
  const Vec2 u = to_goal / to_goal.norm();
  const Vec2 off = g + Vec2{-u.y, u.x} * 0.2;
  s.move_own(1, off);
  near(s);
  s.run(t, 1);
  EXPECT_EQ(t.mode(), ActiveDef::Mode::kChallenge);
  ActiveDef fresh(std::nullopt, config);
  s.run(fresh, 1);
  EXPECT_EQ(fresh.mode(), ActiveDef::Mode::kGuard);
}

TEST(ActiveDefTacticTest, NearTheHolderItChallengesFromWhereverItIs) {
  // 0.4 m from the held ball on the far side from our goal: within challenge_m (0.5 m).
  Scene s({-0.3, 0.4});
  s.opponent(5, {-0.2, 0.4}).own(1, {0.1, 0.4});
  near(s);
  ActiveDef t(std::nullopt);
  EXPECT_EQ(s.run(t, 1).request.machine, Machine::kMoveBall);
  EXPECT_EQ(t.mode(), ActiveDef::Mode::kChallenge);
}

TEST(ActiveDefTacticTest, TheHolderIsKeptWithHysteresis) {
  Scene s({-0.3, 0.4});
  s.opponent(5, {-0.3 + 0.15, 0.4}).own(1, {0.6, -0.5});
  near(s);
  ActiveDef t(std::nullopt);
  s.run(t, 1);
  EXPECT_EQ(t.mode(), ActiveDef::Mode::kGuard);
  // 0.25 m from the ball: too far to become the holder, near enough to stay it.
  s.move_opponent(5, {-0.3 + 0.25, 0.4});
  near(s);
  s.run(t, 1);
  EXPECT_EQ(t.mode(), ActiveDef::Mode::kGuard);
  ActiveDef fresh(std::nullopt);
  s.run(fresh, 1);
  EXPECT_EQ(fresh.mode(), ActiveDef::Mode::kClear);
}

}  // namespace
}  // namespace stp::tactics
