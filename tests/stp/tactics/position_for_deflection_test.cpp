// The position_for_deflection tactic (stp/tactics/position_for_deflection.cpp, paper Table 2,
// section 4.3 and Fig. 5): the turn factor cos(turn / 2) by hand, the heading on the bisector
// of the ball and the goal point (the reflecting heading), the aim inside their goal mouth, and
// a lower-turn spot preferred where the pass value alone is indifferent.
#include "stp/tactics/position_for_deflection.h"

#include <gtest/gtest.h>

#include <cmath>

#include "stp/tactics/position_for_pass.h"

namespace stp::tactics {
namespace {

constexpr double kTol = 1e-9;
constexpr int kMe = 2;

world::Belief belief(Vec2 ball) {
  world::Belief b;
  b.game.run = world::RunState::kRunning;
  b.ball.valid = true;
  b.ball.pos_m = ball;
  world::OwnRobot me;
  me.id = kMe;
  me.pos_m = {0.3, 0.9};
  b.own.push_back(me);
  return b;
}

TEST(PositionForDeflectionTacticTest, TurnFactorIsTheCosineOfHalfTheTurn) {
  const Vec2 ball{0.0, 0.0}, p{1.0, 0.0};
  EXPECT_NEAR(PositionForDeflection::turn_factor(ball, p, {2.0, 0.0}), 1.0, kTol);
  EXPECT_NEAR(PositionForDeflection::turn_factor(ball, p, {1.0, 1.0}), std::sqrt(0.5), kTol);
  EXPECT_NEAR(PositionForDeflection::turn_factor(ball, p, {0.0, 0.0}), 0.0, kTol);
  // 60 degrees: cos 30 degrees.
  EXPECT_NEAR(PositionForDeflection::turn_factor(ball, p, {1.5, std::sqrt(0.75)}), std::sqrt(0.75),
              kTol);
}

TEST(PositionForDeflectionTacticTest, FacesTheBisectorOfTheBallAndItsGoalPoint) {
  const world::Belief b = belief({0.3, -0.8});
  PositionForDeflection t(Region{CircleArea{{Coordinate::Origin::kAbsolute, {0.9, 0.3}}, 0.25}});
  EXPECT_EQ(t.name(), "position_for_deflection");
  RoleBindings roles;
  sim::wire::RandomStream rng(3, "decisions");
  const TacticOutput out = t.run(TacticContext{b, kMe, roles, rng});
  const Vec2 p = out.request.params.target_m;
  EXPECT_LE((p - Vec2{0.9, 0.3}).norm(), 0.25 + kTol);
  ASSERT_TRUE(out.debug.aim_m);
  const Vec2 aim = *out.debug.aim_m;
  EXPECT_NEAR(aim.x, 1.4, kTol);
  EXPECT_LE(std::abs(aim.y), 0.35);
  const Vec2 to_ball = (b.ball.pos_m - p) / (b.ball.pos_m - p).norm();
  const Vec2 to_aim = (aim - p) / (aim - p).norm();
  const Vec2 bisector = to_ball + to_aim;
  EXPECT_FALSE(out.request.params.face_ball);
  EXPECT_NEAR(out.request.params.theta_rad, std::atan2(bisector.y, bisector.x), kTol);
  EXPECT_TRUE(out.request.params.avoid_ball);
}

TEST(PositionForDeflectionTacticTest, PrefersASmallerTurnThanThePassSpot) {
  // A strip along x at y = 0.5 from x = 0.2 to 1.2, the ball at (0.2, -0.6): without
  // obstacles both tactics draw the same points (same seed); the pass value favours short
  // passes and open angles, the deflection value also small turns, which lie toward the goal
  // end (the pass comes up from below and must turn less the further along the strip it is met).
  const world::Belief b = belief({0.2, -0.6});
  const Region strip{RectArea{{Coordinate::Origin::kAbsolute, {0.2, 0.5}},
                              {Coordinate::Origin::kAbsolute, {1.2, 0.5}},
                              0.05}};
  RoleBindings roles;
  for (std::uint64_t seed = 1; seed < 6; ++seed) {
    PositionForPass pass(strip);
    PositionForDeflection deflect(strip);
    sim::wire::RandomStream r1(seed, "decisions"), r2(seed, "decisions");
    const Vec2 at_pass = pass.run(TacticContext{b, kMe, roles, r1}).request.params.target_m;
    const TacticOutput d = deflect.run(TacticContext{b, kMe, roles, r2});
    const Vec2 at_deflect = d.request.params.target_m;
    const Vec2 goal{1.4, 0.0};
    EXPECT_GE(PositionForDeflection::turn_factor(b.ball.pos_m, at_deflect, goal),
              PositionForDeflection::turn_factor(b.ball.pos_m, at_pass, goal))
        << seed;
  }
}

}  // namespace
}  // namespace stp::tactics
