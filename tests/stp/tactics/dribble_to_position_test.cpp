// The dribble_to_position tactic (stp/tactics/dribble_to_position.cpp; paper Table 2):
// DribbleToPoint to the coordinate with the heading; success once the ball is there, at the
// robot, and the heading is right.
#include "stp/tactics/dribble_to_position.h"

#include <gtest/gtest.h>

#include "active_scene.h"

namespace stp::tactics {
namespace {

using active_test::kOnFront;
using active_test::Scene;
using skills::Machine;

TEST(DribbleToPositionTacticTest, CarriesTheBallToThePointWithTheHeading) {
  Scene s({-0.3, 0.2});
  s.own(1, {-0.4, 0.2});
  DribbleToPosition t({Coordinate::Origin::kAbsolute, {0.5, -0.4}}, 0.7);
  EXPECT_EQ(t.name(), "dribble_to_position");
  EXPECT_TRUE(t.active());
  const TacticOutput out = s.run(t, 1);
  EXPECT_EQ(out.request.machine, Machine::kDribbleToPoint);
  EXPECT_EQ(out.request.params.tactic, skills::TacticKind::kDribble);
  EXPECT_EQ(out.request.params.target_m, (Vec2{0.5, -0.4}));
  EXPECT_DOUBLE_EQ(out.request.params.theta_rad, 0.7);
  EXPECT_EQ(out.request.params.kick, skills::KickMode::kNoKick);
}

TEST(DribbleToPositionTacticTest, SucceedsOnlyThereWithTheBallAndTheHeading) {
  const Vec2 c{0.5, -0.4};
  const Vec2 front = Vec2{kOnFront, 0.0}.rotated(0.7);
  Scene s(c);
  s.own(1, c - front, 0.7);
  DribbleToPosition t({Coordinate::Origin::kAbsolute, c}, 0.7);
  EXPECT_EQ(s.run(t, 1).status, TacticStatus::kSucceeded);

  Scene turned(c);
  turned.own(1, c - front, 0.2);  // there, but facing the wrong way
  EXPECT_EQ(turned.run(t, 1).status, TacticStatus::kInProgress);

  Scene short_of(c - Vec2{0.2, 0.0});  // the ball not there yet
  short_of.own(1, c - Vec2{0.2, 0.0} - front, 0.7);
  EXPECT_EQ(short_of.run(t, 1).status, TacticStatus::kInProgress);

  Scene no_robot(c);
  no_robot.own(1, c - Vec2{0.5, 0.0}, 0.7);  // the ball there, the robot not at it
  EXPECT_EQ(no_robot.run(t, 1).status, TacticStatus::kInProgress);
}

TEST(DribbleToPositionTacticTest, EstimatePrefersTheNearerRobot) {
  Scene s({-0.3, 0.2});
  s.own(1, {-0.4, 0.2});
  s.own(2, {1.0, -1.0});
  DribbleToPosition t({Coordinate::Origin::kAbsolute, {0.5, -0.4}}, 0.7);
  EXPECT_LT(s.estimate(t, 1), s.estimate(t, 2));
}

}  // namespace
}  // namespace stp::tactics
