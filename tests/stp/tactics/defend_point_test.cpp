// The defend_point tactic (stp/tactics/defend_point.cpp, paper Table 2 and section 5.2.3):
// on the line from the guarded point to the ball, as far out as max allows while keeping the
// stand-off (robot radius + ball radius + 0.05 m = 0.1615 m) from the ball, min when there is no
// room in front, facing the ball, and out of our defense area.
#include "stp/tactics/defend_point.h"

#include <gtest/gtest.h>

#include <cmath>

namespace stp::tactics {
namespace {

constexpr double kTol = 1e-9;
constexpr double kStandOff = 0.09 + 0.0215 + 0.05;

world::Belief belief(Vec2 ball) {
  world::Belief b;
  b.game.run = world::RunState::kRunning;
  b.ball.valid = true;
  b.ball.pos_m = ball;
  world::OwnRobot me;
  me.id = 1;
  me.pos_m = {0.8, 0.8};
  b.own.push_back(me);
  world::OwnRobot other;
  other.id = 2;
  other.pos_m = {-0.5, -0.4};
  b.own.push_back(other);
  return b;
}

TacticOutput run(DefendPoint& t, const world::Belief& b) {
  RoleBindings roles;
  sim::wire::RandomStream rng(1, "test");
  return t.run(TacticContext{b, 1, roles, rng});
}

const Coordinate kGuarded{Coordinate::Origin::kAbsolute, {-0.5, -0.5}};

TEST(DefendPointTacticTest, FarBallPutsTheDefenderAtMaxOnTheLineToTheBall) {
  DefendPoint t(kGuarded, 0.1, 0.6);
  EXPECT_EQ(t.name(), "defend_point");
  const TacticOutput out = run(t, belief({0.5, 0.5}));
  // The ball is sqrt(2) m away along (1, 1): 0.6 m out along that diagonal.
  const double s = 0.6 / std::sqrt(2.0);
  EXPECT_NEAR(out.request.params.target_m.x, -0.5 + s, kTol);
  EXPECT_NEAR(out.request.params.target_m.y, -0.5 + s, kTol);
  EXPECT_EQ(out.request.machine, skills::Machine::kBlock);
  EXPECT_TRUE(out.request.params.face_ball);
  EXPECT_NEAR(out.request.params.theta_rad, std::atan2(1.0, 1.0), kTol);
}

TEST(DefendPointTacticTest, NearerBallLeavesTheStandOffInFront) {
  DefendPoint t(kGuarded, 0.1, 0.6);
  // The ball 0.5 m away along (0.6, 0.8): radius 0.5 - 0.1615.
  const Vec2 target = run(t, belief({-0.2, -0.1})).request.params.target_m;
  const double r = 0.5 - kStandOff;
  EXPECT_NEAR(target.x, -0.5 + 0.6 * r, kTol);
  EXPECT_NEAR(target.y, -0.5 + 0.8 * r, kTol);
}

TEST(DefendPointTacticTest, NoRoomInFrontHoldsMin) {
  DefendPoint t(kGuarded, 0.1, 0.6);
  // The ball 0.25 m away along (0.6, 0.8): 0.25 - 0.1615 < min, so min on the same line.
  const Vec2 target = run(t, belief({-0.35, -0.3})).request.params.target_m;
  EXPECT_NEAR(target.x, -0.5 + 0.6 * 0.1, kTol);
  EXPECT_NEAR(target.y, -0.5 + 0.8 * 0.1, kTol);
}

TEST(DefendPointTacticTest, AGoalPostGuardStaysOutOfOurDefenseArea) {
  // Table 5's `defend_point {-1400 250} 0 700`: with the ball at (-1.0, 0.25) the point
  // 0.4 - 0.1615 m out is inside the area; the nearest grown edge is its front, x = -1.0.
  DefendPoint t({Coordinate::Origin::kAbsolute, {-1.4, 0.25}}, 0.0, 0.7);
  const Vec2 target = run(t, belief({-1.0, 0.25})).request.params.target_m;
  EXPECT_NEAR(target.x, -1.0, kTol);
  EXPECT_NEAR(target.y, 0.25, kTol);
}

TEST(DefendPointTacticTest, EstimatePrefersTheNearerRobot) {
  const DefendPoint t(kGuarded, 0.1, 0.6);
  const world::Belief b = belief({0.5, 0.5});
  RoleBindings roles;
  sim::wire::RandomStream rng(1, "test");
  EXPECT_LT(t.estimated_time_s(TacticContext{b, 2, roles, rng}),
            t.estimated_time_s(TacticContext{b, 1, roles, rng}));
}

}  // namespace
}  // namespace stp::tactics
