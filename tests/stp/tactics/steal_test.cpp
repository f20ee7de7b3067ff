// The steal tactic (stp/tactics/steal.cpp; paper Table 2, Fig. 8, Table 11's StealBall): MoveBall
// with TacticKind::kSteal toward the coordinate (their goal by default), no kick; succeeded
// once the ball is ours and no opponent is on it.
#include "stp/tactics/steal.h"

#include <gtest/gtest.h>

#include "active_scene.h"

namespace stp::tactics {
namespace {

using active_test::kOnFront;
using active_test::Scene;
using skills::KickMode;
using skills::Machine;
using skills::TacticKind;

Scene steal_scene() {
  Scene s({0.0, 0.0});
  s.own(1, {-0.4, 0.1});
  s.opponent(3, {0.0965, 0.0});  // holding the ball on its front
  return s;
}

TEST(StealTacticTest, GoesForTheBallTowardTheCoordinateWithoutKicking) {
  Scene s = steal_scene();
  Steal t(std::nullopt);
  EXPECT_EQ(t.name(), "steal");
  EXPECT_TRUE(t.active());
  TacticOutput out = s.run(t, 1);
  EXPECT_EQ(out.request.machine, Machine::kMoveBall);
  EXPECT_EQ(out.request.params.tactic, TacticKind::kSteal);
  EXPECT_EQ(out.request.params.kick, KickMode::kNoKick);
  EXPECT_EQ(out.request.params.target_m, (Vec2{1.4, 0.0}));  // their goal by default
  EXPECT_TRUE(out.request.params.avoid_their_defense_area);

  Steal to(Coordinate{Coordinate::Origin::kBall, {0.5, -0.3}});
  out = s.run(to, 1);
  EXPECT_EQ(out.request.params.target_m, (Vec2{0.5, -0.3}));
  s.ball_at({0.2, 0.1});  // a ball-relative coordinate follows the ball
  const Vec2 moved = s.run(to, 1).request.params.target_m;
  EXPECT_NEAR(moved.x, 0.7, 1e-12);
  EXPECT_NEAR(moved.y, -0.2, 1e-12);
}

TEST(StealTacticTest, SucceedsOnceTheBallIsOursAndFreeOfOpponents) {
  Scene s = steal_scene();
  Steal t(std::nullopt);
  s.move_own(1, {-kOnFront, 0.0});  // both on the ball: contested
  EXPECT_EQ(s.run(t, 1).status, TacticStatus::kInProgress);
  s.move_opponent(3, {0.35, 0.1});  // the opponent has lost it
  const TacticOutput out = s.run(t, 1);
  EXPECT_EQ(out.status, TacticStatus::kSucceeded);
  EXPECT_EQ(out.debug.note, "stolen");
}

TEST(StealTacticTest, WaitsDuringAStopAndPrefersTheNearerRobot) {
  Scene s = steal_scene();
  s.own(2, {-1.2, -0.8});
  Steal t(std::nullopt);
  EXPECT_LT(s.estimate(t, 1), s.estimate(t, 2));
  s.game(world::RunState::kStopped);
  const TacticOutput out = s.run(t, 1);
  EXPECT_EQ(out.request.machine, Machine::kPosition);
  EXPECT_GE(out.request.params.target_m.norm(), 0.61 - 1e-9);
}

}  // namespace
}  // namespace stp::tactics
