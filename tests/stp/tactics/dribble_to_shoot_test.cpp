// The dribble_to_shoot tactic (stp/tactics/dribble_to_shoot.cpp; paper Table 2 and Table 7):
// DribbleToPoint with TacticKind::kDribble to the region's point with the best shot (sampled
// from the decision stream: reproducible), turned toward the open goal; success with the ball in
// the region at the robot.
#include "stp/tactics/dribble_to_shoot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "active_scene.h"
#include "stp/tactics/position.h"
#include "stp/tactics/tactic_geometry.h"

namespace stp::tactics {
namespace {

using active_test::kOnFront;
using active_test::kShotRadius;
using active_test::Scene;
using skills::Machine;

// A band across the field in front of their goal, x = 0.8, y from -0.8 to 0.8, 0.1 m wide.
Region band() {
  return Region{RectArea{{Coordinate::Origin::kAbsolute, {0.8, -0.8}},
                         {Coordinate::Origin::kAbsolute, {0.8, 0.8}},
                         0.1}};
}

Scene corner_scene() {
  Scene s({1.0, 0.9});  // in their corner
  s.own(1, {0.9, 0.95});
  s.opponent(3, {1.1, 0.35});  // shuts the goal from the +y side of the band
  return s;
}

TEST(DribbleToShootTacticTest, CarriesTheBallToThePointOfTheRegionWithTheBestShot) {
  Scene s = corner_scene();
  DribbleToShoot t(band());
  EXPECT_EQ(t.name(), "dribble_to_shoot");
  EXPECT_TRUE(t.active());
  const TacticOutput out = s.run(t, 1);
  EXPECT_EQ(out.request.machine, Machine::kDribbleToPoint);
  EXPECT_EQ(out.request.params.tactic, skills::TacticKind::kDribble);
  EXPECT_EQ(out.request.params.kick, skills::KickMode::kNoKick);
  const Vec2 target = out.request.params.target_m;
  EXPECT_TRUE(region_contains(band().resolve(s.belief), target, 1e-9));
  // Nearly as good as the best of a fine sweep of the band (the sampling is near-optimal).
  const std::vector<eval::Circle> obstacles{{{1.1, 0.35}, kShotRadius}};
  const std::vector<Vec2> opponents{{1.1, 0.35}};
  const eval::DribbleScene scene{s.belief.ball.pos_m, their_goal_mouth(s.belief), obstacles,
                                 opponents, s.belief.field};
  const eval::DribbleTargetConfig c;
  double best = -1e9;
  for (double y = -0.8; y <= 0.8; y += 0.01)
    best = std::max(best, eval::dribble_value({0.8, y}, scene, c));
  EXPECT_GT(eval::dribble_value(target, scene, c), best - 0.05);
  EXPECT_LT(target.y, 0.3);  // not behind the opponent
  // Arrives facing the open part of the goal from the point.
  const auto shot = eval::aim(target, their_goal_mouth(s.belief), obstacles);
  ASSERT_TRUE(shot);
  EXPECT_NEAR(out.request.params.theta_rad, active_test::heading(target, shot->target_m), 1e-12);
}

TEST(DribbleToShootTacticTest, SameSeedSameTarget) {
  Scene a = corner_scene(), b = corner_scene();
  DribbleToShoot ta(band()), tb(band());
  EXPECT_EQ(a.run(ta, 1).request.params.target_m, b.run(tb, 1).request.params.target_m);
}

TEST(DribbleToShootTacticTest, SucceedsWithTheBallInTheRegionAtTheRobot) {
  Scene s = corner_scene();
  DribbleToShoot t(band());
  EXPECT_EQ(s.run(t, 1).status, TacticStatus::kInProgress);  // ball in the corner
  s.move_own(1, {0.8 - kOnFront, 0.6});
  s.ball_at({0.8, 0.6});  // in the band, at the robot's front
  EXPECT_EQ(s.run(t, 1).status, TacticStatus::kSucceeded);
  s.move_own(1, {0.3, 0.6});  // the ball in the band, but not ours
  EXPECT_EQ(s.run(t, 1).status, TacticStatus::kInProgress);
}

TEST(DribbleToShootTacticTest, WaitsDuringAStopAndPrefersTheNearerRobot) {
  Scene s = corner_scene();
  s.own(2, {-1.0, -0.9});
  DribbleToShoot t(band());
  EXPECT_LT(s.estimate(t, 1), s.estimate(t, 2));
  s.game(world::RunState::kStopped);
  EXPECT_EQ(s.run(t, 1).request.machine, Machine::kPosition);
}

}  // namespace
}  // namespace stp::tactics
