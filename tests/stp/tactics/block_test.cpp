// The block tactic (stp/tactics/block.cpp, paper Table 2, Tables 7 and 8): the line defense of
// our goal mouth at eval::defense_distance in [min, max], shifted one robot radius along the
// defense line to the side_pref side, facing the ball, out of our defense area.
#include "stp/tactics/block.h"

#include <gtest/gtest.h>

namespace stp::tactics {
namespace {

constexpr double kTol = 1e-9;

world::Belief belief(Vec2 ball) {
  world::Belief b;
  b.game.run = world::RunState::kRunning;
  b.ball.valid = true;
  b.ball.pos_m = ball;
  world::OwnRobot me;
  me.id = 1;
  me.pos_m = {0.0, 0.8};
  b.own.push_back(me);
  world::OwnRobot goalie;  // teammates do not shadow the goal for the block
  goalie.id = 0;
  goalie.pos_m = {-1.29, 0.05};
  b.own.push_back(goalie);
  return b;
}

Vec2 target(Block& t, const world::Belief& b) {
  RoleBindings roles;
  sim::wire::RandomStream rng(1, "test");
  const TacticOutput out = t.run(TacticContext{b, 1, roles, rng});
  EXPECT_EQ(out.request.machine, skills::Machine::kBlock);
  EXPECT_TRUE(out.request.params.face_ball);
  return out.request.params.target_m;
}

TEST(BlockTacticTest, CentredBallPutsTheBlockerOnTheShotLineWithoutSidePreference) {
  Block t(0.5, 0.5, 0);
  EXPECT_EQ(t.name(), "block");
  EXPECT_FALSE(t.active());
  const Vec2 p = target(t, belief({0.0, 0.0}));
  EXPECT_NEAR(p.x, -0.9, kTol);
  EXPECT_NEAR(p.y, 0.0, kTol);
}

TEST(BlockTacticTest, SidePreferenceShiftsOneRobotRadiusToThatSide) {
  // The defense line at x = -0.9 runs along y, so the shift is a pure 0.09 m in y.
  Block minus(0.5, 0.5, -1), plus(0.5, 0.5, +1);
  const Vec2 m = target(minus, belief({0.0, 0.0})), p = target(plus, belief({0.0, 0.0}));
  EXPECT_NEAR(m.x, -0.9, kTol);
  EXPECT_NEAR(m.y, -0.09, kTol);
  EXPECT_NEAR(p.x, -0.9, kTol);
  EXPECT_NEAR(p.y, 0.09, kTol);
}

TEST(BlockTacticTest, DistanceIsMaxStraightInFrontAndStaysInRange) {
  // Tables 7 and 8: `block 320 900 -1`.
  Block t(0.32, 0.9, -1);
  EXPECT_NEAR(target(t, belief({0.0, 0.0})).x, -1.4 + 0.9, kTol);
  // From the side the distance shrinks to min, 0.32 m (x = -1.08): that is inside the grown
  // defense area, whose edge the blocker keeps.
  const Vec2 side = target(t, belief({-1.2, 0.8}));
  EXPECT_TRUE(side.x >= -1.03 - kTol || side.y >= 0.62 - kTol);
  EXPECT_GT(side.y, 0.0);  // still on the ball's side
}

}  // namespace
}  // namespace stp::tactics
