// The dribble_to_region tactic (stp/tactics/dribble_to_region.cpp; paper Table 2):
// DribbleToPoint to the region's point chosen by eval::sample_target (made legal), facing their
// goal; a point that beats the centre when an opponent stands there, kept from frame to frame;
// success with the ball in the region at the robot.
#include "stp/tactics/dribble_to_region.h"

#include <gtest/gtest.h>

#include <cmath>

#include "active_scene.h"

namespace stp::tactics {
namespace {

using active_test::kOnFront;
using active_test::Scene;
using skills::Machine;

Region disc(Vec2 c, double r) {
  return Region{CircleArea{{Coordinate::Origin::kAbsolute, c}, r}};
}

TEST(DribbleToRegionTacticTest, CarriesTheBallToAPointOfTheRegionFacingTheirGoal) {
  Scene s({-0.5, 0.5});
  s.own(1, {-0.6, 0.5});
  DribbleToRegion t(disc({0.4, -0.3}, 0.2));
  EXPECT_EQ(t.name(), "dribble_to_region");
  EXPECT_TRUE(t.active());
  const TacticOutput out = s.run(t, 1);
  EXPECT_EQ(out.request.machine, Machine::kDribbleToPoint);
  EXPECT_EQ(out.request.params.tactic, skills::TacticKind::kDribble);
  const Vec2 to = out.request.params.target_m;
  EXPECT_LE((to - Vec2{0.4, -0.3}).norm(), 0.2 + 1e-9);
  EXPECT_NEAR(out.request.params.theta_rad, std::atan2(-to.y, 1.4 - to.x), 1e-12);
  EXPECT_EQ(out.status, TacticStatus::kInProgress);
}

TEST(DribbleToRegionTacticTest, ChoosesAPointThatBeatsTheCentreAndKeepsIt) {
  // An opponent stands on the region's centre: the sampled point must be worth more, away from
  // it, and stay put next frame (alpha hysteresis) while nothing changes.
  Scene s({-0.3, 0.0});
  s.own(1, {-0.3 - kOnFront, 0.0}).opponent(5, {0.5, 0.0});
  const Vec2 centre{0.5, 0.0};
  DribbleToRegion t(disc(centre, 0.4));
  const Vec2 to = s.run(t, 1).request.params.target_m;
  EXPECT_LE((to - centre).norm(), 0.4 + 1e-9);
  const DribbleToRegionConfig config;
  EXPECT_GT(dribble_region_value(to, s.belief, 1, config),
            dribble_region_value(centre, s.belief, 1, config) + 0.1);
  EXPECT_GT((to - centre).norm(), 0.15);
  EXPECT_EQ(s.run(t, 1).request.params.target_m, to);
}

TEST(DribbleToRegionTacticTest, APointInTheirDefenseAreaIsMovedOut) {
  Scene s({0.0, 0.0});
  s.own(1, {-0.1, 0.0});
  DribbleToRegion t(disc({1.3, 0.0}, 0.3));
  // The wall clamp (1.25), then the grown front edge 1.4 - 0.25 - 0.12 (or its sides).
  const Vec2 to = s.run(t, 1).request.params.target_m;
  EXPECT_TRUE(to.x <= 1.03 + 1e-9 || std::abs(to.y) >= 0.25 + 0.12 - 1e-9) << to.x << " " << to.y;
}

TEST(DribbleToRegionTacticTest, SucceedsWithTheBallInTheRegionAtTheRobot) {
  Scene s({0.3, -0.2});
  s.own(1, {0.3 - kOnFront, -0.2});
  DribbleToRegion t(disc({0.4, -0.3}, 0.2));
  EXPECT_EQ(s.run(t, 1).status, TacticStatus::kSucceeded);
  s.ball_at({0.8, -0.3});  // out of the region
  s.move_own(1, {0.8 - kOnFront, -0.3});
  EXPECT_EQ(s.run(t, 1).status, TacticStatus::kInProgress);
}

TEST(DribbleToRegionTacticTest, WaitsDuringAStop) {
  Scene s({0.0, 0.0});
  s.own(1, {-0.1, 0.0});
  s.game(world::RunState::kStopped);
  DribbleToRegion t(disc({0.4, -0.3}, 0.2));
  EXPECT_EQ(s.run(t, 1).request.machine, Machine::kPosition);
}

}  // namespace
}  // namespace stp::tactics
