// The mark tactic (stp/tactics/mark.cpp, paper Table 2 and Table 8): 2.5 robot radii
// (0.225 m) from the bound opponent's centre toward the ball, our goal, their goal, or the
// point of our goal the opponent would aim at; holding its place without an opponent; the
// stop distance in stoppages.
#include "stp/tactics/mark.h"

#include <gtest/gtest.h>

#include <cmath>

namespace stp::tactics {
namespace {

constexpr double kTol = 1e-9;
constexpr double kMarkDistance = 2.5 * 0.09;
constexpr int kTrack = 7;

world::Belief belief(Vec2 ball, Vec2 opponent) {
  world::Belief b;
  b.game.run = world::RunState::kRunning;
  b.ball.valid = true;
  b.ball.pos_m = ball;
  world::OwnRobot me;
  me.id = 1;
  me.pos_m = {0.2, -0.9};
  b.own.push_back(me);
  world::Opponent o;
  o.track_id = kTrack;
  o.pos_m = opponent;
  b.opponents.push_back(o);
  return b;
}

RoleBindings bound() {
  RoleBindings r;
  r.opponent_track = {kTrack};
  return r;
}

TacticOutput run(Mark& t, const world::Belief& b, const RoleBindings& roles = bound()) {
  sim::wire::RandomStream rng(1, "test");
  return t.run(TacticContext{b, 1, roles, rng});
}

TEST(MarkTacticTest, FromBallStandsBetweenTheOpponentAndTheBall) {
  Mark t({0}, MarkMode::kBall);
  EXPECT_EQ(t.name(), "mark");
  const TacticOutput out = run(t, belief({-0.5, 0.0}, {0.5, 0.0}));
  EXPECT_EQ(out.request.machine, skills::Machine::kPosition);
  EXPECT_NEAR(out.request.params.target_m.x, 0.5 - kMarkDistance, kTol);
  EXPECT_NEAR(out.request.params.target_m.y, 0.0, kTol);
  EXPECT_TRUE(out.request.params.face_ball);
}

TEST(MarkTacticTest, FromOurGoalStandsOnTheLineToOurGoalsCentre) {
  Mark t({0}, MarkMode::kOurGoal);
  const Vec2 opp{-0.4, 0.6};
  const Vec2 p = run(t, belief({0.5, 0.5}, opp)).request.params.target_m;
  // Toward (-1.4, 0): along (-1, -0.6) / |(-1, -0.6)|.
  const Vec2 v = Vec2{-1.0, -0.6} / std::sqrt(1.36);
  EXPECT_NEAR(p.x, opp.x + v.x * kMarkDistance, kTol);
  EXPECT_NEAR(p.y, opp.y + v.y * kMarkDistance, kTol);
}

TEST(MarkTacticTest, FromTheirGoalStandsOnTheLineToTheirGoal) {
  Mark t({0}, MarkMode::kTheirGoal);
  const Vec2 p = run(t, belief({-0.5, 0.5}, {0.4, 0.0})).request.params.target_m;
  EXPECT_NEAR(p.x, 0.4 + kMarkDistance, kTol);
  EXPECT_NEAR(p.y, 0.0, kTol);
}

TEST(MarkTacticTest, FromShotStandsOnTheOpponentsAimAtOurGoal) {
  Mark t({0}, MarkMode::kShot);
  world::Belief b = belief({0.0, 0.5}, {-0.5, 0.0});
  // A clear goal: the opponent aims at its centre.
  TacticOutput out = run(t, b);
  EXPECT_NEAR(out.request.params.target_m.x, -0.5 - kMarkDistance, kTol);
  EXPECT_NEAR(out.request.params.target_m.y, 0.0, kTol);
  // Our goalie covering the upper part: the aim, and the marker, move to the lower part,
  // still 0.225 m from the opponent on the line to the aim.
  world::OwnRobot goalie;
  goalie.id = 0;
  goalie.pos_m = {-1.29, 0.15};
  b.own.push_back(goalie);
  Mark fresh({0}, MarkMode::kShot);
  out = run(fresh, b);
  ASSERT_TRUE(out.debug.aim_m);
  const Vec2 aim = *out.debug.aim_m;
  EXPECT_NEAR(aim.x, -1.4, kTol);
  EXPECT_LT(aim.y, -0.05);
  const Vec2 p = out.request.params.target_m;
  const Vec2 opp{-0.5, 0.0};
  EXPECT_NEAR((p - opp).norm(), kMarkDistance, kTol);
  EXPECT_NEAR((p - opp).cross(aim - opp), 0.0, kTol);  // on the line to the aim
}

TEST(MarkTacticTest, WithoutABoundOpponentHoldsItsPlace) {
  Mark t({1}, MarkMode::kBall);  // opponent role 1 is not bound
  const TacticOutput out = run(t, belief({0.0, 0.0}, {0.5, 0.0}));
  EXPECT_EQ(out.request.params.target_m, (Vec2{0.2, -0.9}));
  EXPECT_TRUE(out.request.params.face_ball);
  EXPECT_EQ(out.debug.note, "no opponent");
}

TEST(MarkTacticTest, StoppageKeepsItOutOfTheBallsCircle) {
  Mark t({0}, MarkMode::kBall);
  world::Belief b = belief({0.0, 0.0}, {0.3, 0.0});
  b.game.run = world::RunState::kStopped;
  const Vec2 p = run(t, b).request.params.target_m;
  // 0.075 m from the ball on its line to the opponent; pushed straight out to 0.61 m.
  EXPECT_NEAR(p.x, 0.61, kTol);
  EXPECT_NEAR(p.y, 0.0, kTol);
}

TEST(MarkTacticTest, EstimatePrefersTheNearerRobot) {
  const Mark t({0}, MarkMode::kBall);
  world::Belief b = belief({-0.5, 0.0}, {0.5, 0.0});
  world::OwnRobot near;
  near.id = 2;
  near.pos_m = {0.3, 0.1};
  b.own.push_back(near);
  const RoleBindings roles = bound();
  sim::wire::RandomStream rng(1, "test");
  EXPECT_LT(t.estimated_time_s(TacticContext{b, 2, roles, rng}),
            t.estimated_time_s(TacticContext{b, 1, roles, rng}));
}

}  // namespace
}  // namespace stp::tactics
