// The active_def tactic (stp/tactics/active_def.cpp; paper Table 2): MoveBall with kKickIfWeCan
// toward the coordinate, or the clearing aim of clear.h without one; success after the kick.
#include "stp/tactics/active_def.h"

#include <gtest/gtest.h>

#include <cmath>

#include "active_scene.h"

namespace stp::tactics {
namespace {

using active_test::kOnFront;
using active_test::Scene;
using skills::KickMode;
using skills::Machine;
using skills::TacticKind;

TEST(ActiveDefTacticTest, KicksTowardTheCoordinateWhenLinedUp) {
  Scene s({-0.8, 0.3});
  s.own(1, {-1.0, 0.3});
  ActiveDef t(Coordinate{Coordinate::Origin::kAbsolute, {0.0, 1.0}});
  EXPECT_EQ(t.name(), "active_def");
  EXPECT_TRUE(t.active());
  const TacticOutput out = s.run(t, 1);
  EXPECT_EQ(out.request.machine, Machine::kMoveBall);
  EXPECT_EQ(out.request.params.tactic, TacticKind::kClear);
  EXPECT_EQ(out.request.params.kick, KickMode::kKickIfWeCan);
  EXPECT_EQ(out.request.params.target_m, (Vec2{0.0, 1.0}));
  EXPECT_DOUBLE_EQ(out.request.params.aim_tolerance_rad, 0.3);
  EXPECT_TRUE(out.request.params.avoid_our_defense_area);
}

TEST(ActiveDefTacticTest, WithoutACoordinateItClearsThroughTheOpenWay) {
  Scene s({-0.8, 0.3});
  s.own(1, {-1.0, 0.3});
  s.opponent(3, {-0.4, 0.3});
  ActiveDef t(std::nullopt);
  const TacticOutput out = s.run(t, 1);
  const auto expected = clear_aim(s.belief, 1, ClearConfig{}, std::nullopt);
  ASSERT_TRUE(expected);
  EXPECT_EQ(out.request.params.target_m, expected->target_m);
  EXPECT_NEAR(out.request.params.aim_tolerance_rad, expected->width_rad / 2 - 0.02, 1e-12);
}

TEST(ActiveDefTacticTest, SucceedsAfterTheKickAndWaitsDuringAStop) {
  Scene s({-1.0 + kOnFront, 0.3});
  s.own(1, {-1.0, 0.3});
  ActiveDef t(Coordinate{Coordinate::Origin::kAbsolute, {0.0, 1.0}});
  EXPECT_EQ(s.run(t, 1).status, TacticStatus::kInProgress);
  const Vec2 dir = (Vec2{0.0, 1.0} - Vec2{-0.7, 0.5}) / (Vec2{0.0, 1.0} - Vec2{-0.7, 0.5}).norm();
  s.ball_at({-0.7, 0.5}, dir * 3.5);
  EXPECT_EQ(s.run(t, 1).status, TacticStatus::kSucceeded);
  s.game(world::RunState::kStopped);
  ActiveDef w(std::nullopt);
  EXPECT_EQ(s.run(w, 1).request.machine, Machine::kPosition);
}

}  // namespace
}  // namespace stp::tactics
