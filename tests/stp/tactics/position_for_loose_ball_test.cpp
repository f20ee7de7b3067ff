// The position_for_loose_ball tactic (stp/tactics/position_for_loose_ball.cpp, paper Table 2
// and section 4.3): the ball's position half a second ahead at the rolling deceleration, the
// sampled target near it, away from opponents where the region keeps it from the ball, and out
// of our defense area.
#include "stp/tactics/position_for_loose_ball.h"

#include <gtest/gtest.h>

#include <cmath>

namespace stp::tactics {
namespace {

constexpr double kTol = 1e-12;
constexpr int kMe = 2;

world::Belief belief(Vec2 ball, Vec2 vel = {}) {
  world::Belief b;
  b.game.run = world::RunState::kRunning;
  b.ball.valid = true;
  b.ball.pos_m = ball;
  b.ball.vel_mps = vel;
  world::OwnRobot me;
  me.id = kMe;
  me.pos_m = {0.0, 0.9};
  b.own.push_back(me);
  return b;
}

Vec2 target(PositionForLooseBall& t, const world::Belief& b, std::uint64_t seed) {
  RoleBindings roles;
  sim::wire::RandomStream rng(seed, "decisions");
  return t.run(TacticContext{b, kMe, roles, rng}).request.params.target_m;
}

TEST(PositionForLooseBallTacticTest, BallAheadRollsAndStops) {
  // 1 m/s for 0.5 s at 0.35 m/s^2: 0.5 - 0.35 * 0.25 / 2 = 0.45625 m.
  const Vec2 a = PositionForLooseBall::ball_ahead({0.0, 0.0}, {1.0, 0.0}, 0.5, 0.35);
  EXPECT_NEAR(a.x, 0.45625, kTol);
  EXPECT_NEAR(a.y, 0.0, kTol);
  // 0.1 m/s stops after 0.29 s, v^2 / 2a = 0.01 / 0.7 m along its direction (0.6, 0.8).
  const Vec2 s = PositionForLooseBall::ball_ahead({1.0, 1.0}, {0.06, 0.08}, 0.5, 0.35);
  EXPECT_NEAR(s.x, 1.0 + 0.6 * 0.01 / 0.7, kTol);
  EXPECT_NEAR(s.y, 1.0 + 0.8 * 0.01 / 0.7, kTol);
}

TEST(PositionForLooseBallTacticTest, GoesNearWhereTheBallWillBe) {
  // Without opponents the value is minus the distance to the ball's spot, so the target is the
  // sample nearest it: of 50 uniform in a 0.5 m disc, one is within 0.2 m but for a chance of
  // 0.84^50 (about 2e-4).
  const world::Belief b = belief({0.0, 0.0}, {1.0, 0.0});
  for (std::uint64_t seed = 1; seed < 6; ++seed) {
    PositionForLooseBall t(Region{CircleArea{{Coordinate::Origin::kAbsolute, {0.5, 0.0}}, 0.5}});
    EXPECT_LT((target(t, b, seed) - Vec2{0.45625, 0.0}).norm(), 0.2) << seed;
  }
}

TEST(PositionForLooseBallTacticTest, AwayFromAnOpponentWhenTheBallIsOutOfReach) {
  // The strip x = 0, y in [-0.5, 0.5] and the ball at (0.5, 0): every point is about as far
  // from the ball; an opponent at (0.2, 0.3) makes the lower half better (by hand the value
  // peaks near y = -0.15).
  world::Belief b = belief({0.5, 0.0});
  world::Opponent o;
  o.track_id = 4;
  o.pos_m = {0.2, 0.3};
  b.opponents.push_back(o);
  for (std::uint64_t seed = 1; seed < 6; ++seed) {
    PositionForLooseBall t(Region{RectArea{{Coordinate::Origin::kAbsolute, {0.0, -0.5}},
                                           {Coordinate::Origin::kAbsolute, {0.0, 0.5}},
                                           0.02}});
    EXPECT_LT(target(t, b, seed).y, 0.0) << seed;
  }
}

TEST(PositionForLooseBallTacticTest, NeverInsideOurDefenseArea) {
  // The ball in our defense area and a region around it: the target is at the area's edge.
  const world::Belief b = belief({-1.25, 0.0});
  for (std::uint64_t seed = 1; seed < 6; ++seed) {
    PositionForLooseBall t(Region{CircleArea{{Coordinate::Origin::kAbsolute, {-1.2, 0.0}}, 0.3}});
    const Vec2 p = target(t, b, seed);
    EXPECT_TRUE(p.x >= -1.03 - 1e-9 || std::abs(p.y) >= 0.62 - 1e-9) << seed;
    EXPECT_TRUE(is_legal_position(b, p, Placement::kFieldPlayer)) << seed;
  }
}

}  // namespace
}  // namespace stp::tactics
