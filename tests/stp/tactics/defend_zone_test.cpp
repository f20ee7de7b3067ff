// The defend_zone tactic (stp/tactics/defend_zone.cpp, an arena addition to Table 2): the robot
// stays in its zone at the first point of the ball's way to our goal inside it, seen from the
// ball (a stand-off short of the ball at the nearest), or at the zone's point nearest that way
// when the way misses the zone; faces the ball; keeps out of our defense area; parses.
#include "stp/tactics/defend_zone.h"

#include <gtest/gtest.h>

#include <cmath>
#include "stp/plays/language/tactic_line.h"
#include "stp/tactics/tactic_registry.h"

namespace stp::tactics {
namespace {

constexpr double kTol = 1e-6;
constexpr double kStandOff = 0.09 + 0.0215 + 0.05;

world::Belief belief(Vec2 ball) {
  world::Belief b;
  b.game.run = world::RunState::kRunning;
  b.ball.valid = true;
  b.ball.pos_m = ball;
  world::OwnRobot me;
  me.id = 1;
  me.pos_m = {0.0, 0.0};
  b.own.push_back(me);
  return b;
}

TacticOutput run(DefendZone& t, const world::Belief& b) {
  RoleBindings roles;
  sim::wire::RandomStream rng(1, "test");
  return t.run(TacticContext{b, 1, roles, rng});
}

Coordinate at(double x, double y) {
  return {Coordinate::Origin::kAbsolute, {x, y}};
}

// The zone x in [-0.9, -0.5], y in [-0.4, 0.4]: in front of our defense area.
Region middle_zone() {
  return Region{RectArea{at(-0.9, 0.0), at(-0.5, 0.0), 0.8}};
}

TEST(DefendZoneTacticTest, TheWayCrossingTheZoneIsMetAtItsEdgeNearestTheBall) {
  DefendZone t(middle_zone());
  EXPECT_EQ(t.name(), "defend_zone");
  EXPECT_FALSE(t.active());
  // The ball straight out at (0.6, 0): the way to the goal enters the zone at x = -0.5.
  const TacticOutput out = run(t, belief({0.6, 0.0}));
  EXPECT_NEAR(out.request.params.target_m.x, -0.5, kTol);
  EXPECT_NEAR(out.request.params.target_m.y, 0.0, kTol);
  EXPECT_EQ(out.request.machine, skills::Machine::kBlock);
  EXPECT_TRUE(out.request.params.face_ball);
}

TEST(DefendZoneTacticTest, ABallInsideTheZoneIsFacedGoalSideAtTheStandOff) {
  DefendZone t(middle_zone());
  const Vec2 target = run(t, belief({-0.6, 0.3})).request.params.target_m;
  // On the line to (-1.4, 0), kStandOff from the ball.
  const Vec2 way = Vec2{-1.4, 0.0} - Vec2{-0.6, 0.3};
  const Vec2 expected = Vec2{-0.6, 0.3} + way * (kStandOff / way.norm());
  EXPECT_NEAR(target.x, expected.x, kTol);
  EXPECT_NEAR(target.y, expected.y, kTol);
}

TEST(DefendZoneTacticTest, AZoneAwayFromTheBallLeansTowardItsWay) {
  // The zone on the -y side, x in [-0.6, -0.2], y in [-0.9, -0.5]; the ball on the +y side.
  DefendZone t(Region{RectArea{at(-0.6, -0.7), at(-0.2, -0.7), 0.4}});
  const Vec2 left = run(t, belief({0.4, 0.8})).request.params.target_m;
  // The way from (0.4, 0.8) to (-1.4, 0) passes above the zone; the zone's point nearest it is
  // its top corner on the goal's side.
  EXPECT_NEAR(left.x, -0.6, kTol);
  EXPECT_NEAR(left.y, -0.5, kTol);
  // With the ball over on the zone's own side the way from (0.4, -0.8) crosses the zone, entering
  // it at its far edge x = -0.2, y = -0.8 + 0.8 * 0.6 / 1.8.
  const Vec2 right = run(t, belief({0.4, -0.8})).request.params.target_m;
  EXPECT_NEAR(right.x, -0.2, kTol);
  EXPECT_NEAR(right.y, -0.8 + 0.8 * 0.6 / 1.8, kTol);
}

TEST(DefendZoneTacticTest, ABallRelativeZoneFollowsTheBall) {
  // A disc of 0.2 m centred 0.5 m goal-side of the ball.
  DefendZone t(Region{CircleArea{{Coordinate::Origin::kBall, {-0.5, 0.0}}, 0.2}});
  const Vec2 a = run(t, belief({0.5, 0.0})).request.params.target_m;
  const Vec2 b = run(t, belief({0.9, 0.0})).request.params.target_m;
  // The way crosses the disc at its edge nearest the ball: 0.3 m in front of it.
  EXPECT_NEAR(a.x, 0.2, kTol);
  EXPECT_NEAR(b.x - a.x, 0.4, kTol);
}

TEST(DefendZoneTacticTest, AZoneReachingIntoOurDefenseAreaStaysOutOfIt) {
  // The zone covers the area's front; a ball far out in front puts the way's entry at x = -0.6,
  // but with the ball near the goal the first point inside is within the area.
  DefendZone t(Region{RectArea{at(-1.4, 0.0), at(-0.6, 0.0), 0.6}});
  const world::Belief b = belief({-0.95, 0.0});
  const Vec2 target = run(t, b).request.params.target_m;
  EXPECT_TRUE(is_legal_position(b, target, Placement::kFieldPlayer));
}

TEST(DefendZoneTacticTest, EstimatePrefersTheNearerRobot) {
  DefendZone t(middle_zone());
  world::Belief b = belief({0.6, 0.0});
  world::OwnRobot far;
  far.id = 2;
  far.pos_m = {1.2, 1.0};
  b.own.push_back(far);
  RoleBindings roles;
  sim::wire::RandomStream rng(1, "test");
  EXPECT_LT(t.estimated_time_s(TacticContext{b, 1, roles, rng}),
            t.estimated_time_s(TacticContext{b, 2, roles, rng}));
}

TEST(DefendZoneTacticTest, ParsesWithARegionAndNeedsOne) {
  const plays::TacticParse ok =
      plays::parse_tactic_line("defend_zone { R { -900 0 } { -500 0 } 800 }");
  ASSERT_TRUE(ok.spec.has_value());
  EXPECT_EQ(ok.spec->name, "defend_zone");
  EXPECT_EQ(make_tactic(*ok.spec)->name(), "defend_zone");
  EXPECT_EQ(plays::to_string(*ok.spec), "defend_zone {R {-900 0} {-500 0} 800}");
  const plays::TacticParse missing = plays::parse_tactic_line("defend_zone");
  EXPECT_FALSE(missing.spec.has_value());
  ASSERT_TRUE(missing.error.has_value());
}

}  // namespace
}  // namespace stp::tactics
