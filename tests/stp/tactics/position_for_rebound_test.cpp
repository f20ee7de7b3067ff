// The position_for_rebound tactic (stp/tactics/position_for_rebound.cpp, paper Table 2 and
// section 4.3): the sampled target near the rebound spot on the ball's shot line 0.6 m out
// from their goal, never in the shot's own path, open to the goal.
#include "stp/tactics/position_for_rebound.h"

#include <gtest/gtest.h>

#include <cmath>

namespace stp::tactics {
namespace {

constexpr int kMe = 2;

world::Belief belief(Vec2 ball) {
  world::Belief b;
  b.game.run = world::RunState::kRunning;
  b.ball.valid = true;
  b.ball.pos_m = ball;
  world::OwnRobot me;
  me.id = kMe;
  me.pos_m = {0.0, 0.9};
  b.own.push_back(me);
  return b;
}

Vec2 target(PositionForRebound& t, const world::Belief& b, std::uint64_t seed) {
  RoleBindings roles;
  sim::wire::RandomStream rng(seed, "decisions");
  return t.run(TacticContext{b, kMe, roles, rng}).request.params.target_m;
}

TEST(PositionForReboundTacticTest, WaitsBesideTheShotLineNearTheReboundSpot) {
  // The ball at (0.4, 0): the shot to (1.4, 0) rebounds around r = (0.8, 0). A disc of 0.3 m
  // around r: the target is off the shot's path (|y| > 0.09 + 0.0215) yet near r.
  const world::Belief b = belief({0.4, 0.0});
  for (std::uint64_t seed = 1; seed < 6; ++seed) {
    PositionForRebound t(Region{CircleArea{{Coordinate::Origin::kAbsolute, {0.8, 0.0}}, 0.3}});
    const Vec2 p = target(t, b, seed);
    EXPECT_GT(std::abs(p.y), 0.1115) << seed;
    EXPECT_LT((p - Vec2{0.8, 0.0}).norm(), 0.3) << seed;
  }
}

TEST(PositionForReboundTacticTest, ChoosesThePointOfTheRegionNearestTheReboundSpot) {
  // A strip along x at y = 0.3: every point sees the whole goal open, so the value is the
  // Gaussian around r = (0.8, 0) alone, highest at x = 0.8; 50 samples of a 1 m strip find it
  // within a few centimetres.
  const world::Belief b = belief({0.4, 0.0});
  for (std::uint64_t seed = 1; seed < 6; ++seed) {
    PositionForRebound t(Region{RectArea{{Coordinate::Origin::kAbsolute, {0.2, 0.3}},
                                         {Coordinate::Origin::kAbsolute, {1.2, 0.3}},
                                         0.02}});
    EXPECT_NEAR(target(t, b, seed).x, 0.8, 0.08) << seed;
  }
  EXPECT_EQ(PositionForRebound(Region{}).name(), "position_for_rebound");
}

}  // namespace
}  // namespace stp::tactics
