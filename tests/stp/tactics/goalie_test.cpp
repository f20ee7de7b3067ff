// The goalie tactic (stp/tactics/goalie.cpp, paper Table 2 and section 4.3): the line defense
// of our goal mouth 0.11 m in front of the goal line, inside the mouth's span, following the
// ball's side and intercepting a fast shot; marking the clear (kick kKickAnywhere, the hold
// point kept as target_m for the Goalie machine, the aim through the halfway line in the
// overlay) when the ball stops in our defense area; the stop distance except at their penalty.
#include "stp/tactics/goalie.h"

#include <gtest/gtest.h>

#include <cmath>

namespace stp::tactics {
namespace {

constexpr double kTol = 1e-9;
constexpr double kLineX = -1.4 + 0.11;

world::Belief belief(Vec2 ball, Vec2 vel = {}) {
  world::Belief b;
  b.game.run = world::RunState::kRunning;
  b.ball.valid = true;
  b.ball.pos_m = ball;
  b.ball.vel_mps = vel;
  b.ball.pos_cov_m2 = {1e-6, 0.0, 1e-6};
  b.ball.vel_cov_m2ps2 = {1e-4, 0.0, 1e-4};
  world::OwnRobot me;
  me.id = 0;
  me.pos_m = {-1.3, 0.0};
  b.own.push_back(me);
  return b;
}

TacticOutput run(Goalie& t, const world::Belief& b) {
  RoleBindings roles;
  sim::wire::RandomStream rng(1, "test");
  return t.run(TacticContext{b, 0, roles, rng});
}

TEST(GoalieTacticTest, CentredBallPutsItOnTheGoalsCentre) {
  Goalie t;
  EXPECT_EQ(t.name(), "goalie");
  const TacticOutput out = run(t, belief({0.0, 0.0}));
  EXPECT_EQ(out.request.machine, skills::Machine::kGoalie);
  EXPECT_EQ(out.request.params.tactic, skills::TacticKind::kGoalie);
  EXPECT_EQ(out.request.params.kick, skills::KickMode::kNoKick);
  EXPECT_FALSE(out.request.params.avoid_our_defense_area);
  EXPECT_TRUE(out.request.params.face_ball);
  EXPECT_NEAR(out.request.params.target_m.x, kLineX, kTol);
  EXPECT_NEAR(out.request.params.target_m.y, 0.0, kTol);
}

TEST(GoalieTacticTest, StillBallToTheSideEqualisesTheTimesToEitherPost) {
  Goalie t;
  const Vec2 ball{-0.5, 0.5};
  const Vec2 p = run(t, belief(ball)).request.params.target_m;
  // By hand: the ball 0.9 m out, the line 0.11 m: shots to the posts (-1.4, -+0.35) cross it
  // (0.9 - 0.11) / 0.9 of the way; the robot blocks each from R / sin(theta) inside it and
  // stands where its distances to those points are in the ratio of the ball's.
  const double k = (0.9 - 0.11) / 0.9;
  const Vec2 p1 = ball + (Vec2{-1.4, -0.35} - ball) * k, p2 = ball + (Vec2{-1.4, 0.35} - ball) * k;
  const auto inset = [&](Vec2 q) {
    const Vec2 s = ball - q;
    return 0.09 * s.norm() / s.x;
  };
  const Vec2 q1{kLineX, p1.y + inset(p1)}, q2{kLineX, p2.y - inset(p2)};
  const double d1 = (ball - q1).norm(), d2 = (ball - q2).norm();
  EXPECT_NEAR(p.x, kLineX, kTol);
  EXPECT_NEAR(p.y, q1.y + (q2.y - q1.y) * d1 / (d1 + d2), kTol);
}

TEST(GoalieTacticTest, FollowsTheBallsSideInsideTheMouth) {
  Goalie t;
  double last = -1.0;
  for (double y = -1.0; y <= 1.0001; y += 0.25) {
    const Vec2 p = run(t, belief({-0.6, y})).request.params.target_m;
    EXPECT_GT(p.y, last) << y;
    EXPECT_LE(std::abs(p.y), 0.35) << y;
    EXPECT_GT(p.x, -1.4) << y;  // in front of the goal line
    EXPECT_TRUE(belief({0, 0}).field.in_defense_area(p, -1)) << y;
    last = p.y;
  }
  // Level with the goal line at the side: clamped to the near post.
  EXPECT_NEAR(run(t, belief({-1.35, 1.0})).request.params.target_m.y, 0.35, 1e-6);
}

TEST(GoalieTacticTest, FastShotPullsItOntoTheShotsCrossing) {
  Goalie t;
  const Vec2 ball{-0.5, 0.0};
  const Vec2 dir = Vec2{-0.9, -0.3} / std::sqrt(0.9);
  // The shot crosses x = -1.29 at y = -0.3 * 0.79 / 0.9.
  const double crossing = -0.3 * 0.79 / 0.9;
  const double slow = run(t, belief(ball, dir * 0.3)).request.params.target_m.y;
  const double fast = run(t, belief(ball, dir * 4.0)).request.params.target_m.y;
  EXPECT_NEAR(slow, 0.0, 1e-6);  // stops before the goal: guard, do not chase
  // The product of the Gaussians keeps a few percent of the static point (about 1 cm here),
  // well inside the 0.09 m the robot's body covers either side of its centre.
  EXPECT_NEAR(fast, crossing, 0.02);
  EXPECT_LT(fast, 0.9 * crossing);
}

TEST(GoalieTacticTest, ClearsASlowBallInOurDefenseArea) {
  Goalie t;
  world::Belief b = belief({-1.25, 0.1});
  const TacticOutput out = run(t, b);
  EXPECT_EQ(out.request.machine, skills::Machine::kGoalie);
  EXPECT_EQ(out.request.params.kick, skills::KickMode::kKickAnywhere);
  // target_m stays the point the Goalie machine's Block skill holds: on the goalie's line.
  EXPECT_NEAR(out.request.params.target_m.x, kLineX, kTol);
  EXPECT_LE(std::abs(out.request.params.target_m.y), 0.35);
  // The clearing aim is a point of the halfway line.
  ASSERT_TRUE(out.debug.aim_m);
  const Vec2 aim = *out.debug.aim_m;
  EXPECT_NEAR(aim.x, 0.0, kTol);
  EXPECT_LE(std::abs(aim.y), 1.15);
  // An opponent straight up the field: the clear goes round it.
  world::Opponent o;
  o.track_id = 3;
  o.pos_m = {-0.6, 0.1};
  b.opponents.push_back(o);
  Goalie fresh;
  const Vec2 around = *run(fresh, b).debug.aim_m;
  const double dir = std::atan2(around.y - 0.1, around.x + 1.25);
  EXPECT_GT(std::abs(dir), std::asin(0.1115 / 0.65));  // outside the opponent's shadow
}

TEST(GoalieTacticTest, ClearingHoldsUntilTheBallIsClearlyOut) {
  Goalie t;
  ASSERT_EQ(run(t, belief({-1.25, 0.1})).request.params.kick, skills::KickMode::kKickAnywhere);
  // 3 cm in front of the area, moving 0.4 m/s: still clearing (margin 0.13, leave at 0.6 m/s),
  // and 12 cm in front, still.
  EXPECT_EQ(run(t, belief({-1.12, 0.1}, {0.4, 0.0})).request.params.kick,
            skills::KickMode::kKickAnywhere);
  EXPECT_EQ(run(t, belief({-1.03, 0.1})).request.params.kick, skills::KickMode::kKickAnywhere);
  // Out by 0.15 m: back to blocking; and a fresh goalie would not start clearing 12 cm out,
  // nor 3 cm out with the ball rolling.
  EXPECT_EQ(run(t, belief({-1.0, 0.1})).request.params.kick, skills::KickMode::kNoKick);
  Goalie fresh;
  EXPECT_EQ(run(fresh, belief({-1.03, 0.1})).request.params.kick, skills::KickMode::kNoKick);
  EXPECT_EQ(run(fresh, belief({-1.12, 0.1}, {0.4, 0.0})).request.params.kick,
            skills::KickMode::kNoKick);
  // Inside the area but rolling at 0.4 m/s: not stopped, no clearing yet.
  EXPECT_EQ(run(fresh, belief({-1.25, 0.1}, {0.4, 0.0})).request.params.kick,
            skills::KickMode::kNoKick);
}

// A still ball just outside the area's line is kept clear of by the field robots (the
// navigator's goalie_ball_margin_m, 0.10 m): the goalie clears it, or nobody touches it.
TEST(GoalieTacticTest, ClearsAStillBallJustOutsideTheArea) {
  Goalie t;
  EXPECT_EQ(run(t, belief({-1.13, -0.23})).request.params.kick, skills::KickMode::kKickAnywhere);
  Goalie beside;
  EXPECT_EQ(run(beside, belief({-1.3, 0.535})).request.params.kick,
            skills::KickMode::kKickAnywhere);
  Goalie at_the_end_wall;  // 9 cm beside the area, where no field robot reaches it
  EXPECT_EQ(run(at_the_end_wall, belief({-1.37, -0.59})).request.params.kick,
            skills::KickMode::kKickAnywhere);
  Goalie farther;
  EXPECT_EQ(run(farther, belief({-1.03, -0.23})).request.params.kick, skills::KickMode::kNoKick);
}

TEST(GoalieTacticTest, NoClearingWhileTheGameIsStopped) {
  Goalie t;
  world::Belief b = belief({-1.25, 0.1});
  b.game.run = world::RunState::kStopped;
  const TacticOutput out = run(t, b);
  EXPECT_EQ(out.request.params.kick, skills::KickMode::kNoKick);
  EXPECT_GE((out.request.params.target_m - b.ball.pos_m).norm(), 0.61 - kTol);
  EXPECT_EQ(out.request.params.ball_keep_out_m, 0.5);
}

TEST(GoalieTacticTest, StaysOnItsLineAtTheirPenalty) {
  Goalie t;
  world::Belief b = belief({-0.95, 0.0});  // our penalty mark
  b.game.run = world::RunState::kRestartSetup;
  b.game.restart = world::Restart::kPenalty;
  b.game.restart_ours = false;
  const TacticOutput out = run(t, b);
  EXPECT_NEAR(out.request.params.target_m.x, kLineX, kTol);
  EXPECT_NEAR(out.request.params.target_m.y, 0.0, kTol);
  EXPECT_EQ(out.request.params.ball_keep_out_m, 0.0);
}

TEST(GoalieTacticTest, EstimatePrefersTheNearerRobot) {
  const Goalie t;
  world::Belief b = belief({0.0, 0.0});
  world::OwnRobot far;
  far.id = 4;
  far.pos_m = {0.5, 0.5};
  b.own.push_back(far);
  RoleBindings roles;
  sim::wire::RandomStream rng(1, "test");
  EXPECT_LT(t.estimated_time_s(TacticContext{b, 0, roles, rng}),
            t.estimated_time_s(TacticContext{b, 4, roles, rng}));
}

}  // namespace
}  // namespace stp::tactics
