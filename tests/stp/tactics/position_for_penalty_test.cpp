// The position_for_penalty tactic (stp/tactics/position_for_penalty.cpp; paper Table 2): behind
// the ball on their penalty mark, facing the open side of the goal beside their goalie, as near
// as a kicker stands (not the 400 mm the other robots keep); success once the penalty is ready.
#include "stp/tactics/position_for_penalty.h"

#include <gtest/gtest.h>

#include <cmath>

#include "active_scene.h"
#include "stp/eval/aim.h"
#include "stp/tactics/tactic_geometry.h"

namespace stp::tactics {
namespace {

using active_test::kShotRadius;
using active_test::Scene;
using world::Restart;
using world::RunState;

TEST(PositionForPenaltyTacticTest, StandsBehindTheMarkFacingTheOpenSide) {
  Scene s({0.95, 0.0});  // their penalty mark: 0.45 m from their goal line
  EXPECT_EQ(s.belief.field.penalty_mark(+1), (Vec2{0.95, 0.0}));
  s.own(1, {0.2, 0.3});
  s.opponent(4, {1.35, 0.08});  // their goalie, a little to +y
  s.game(RunState::kRestartSetup, Restart::kPenalty, true);
  PositionForPenalty t;
  EXPECT_EQ(t.name(), "position_for_penalty");
  EXPECT_TRUE(t.active());
  const TacticOutput out = s.run(t, 1);
  const std::vector<eval::Circle> goalie{{{1.35, 0.08}, kShotRadius}};
  const auto aim = eval::aim({0.95, 0.0}, their_goal_mouth(s.belief), goalie);
  ASSERT_TRUE(aim);
  EXPECT_LT(aim->target_m.y, 0.0);
  const Vec2 u = (aim->target_m - Vec2{0.95, 0.0}) / (aim->target_m - Vec2{0.95, 0.0}).norm();
  EXPECT_NEAR(out.request.params.target_m.x, 0.95 - 0.15 * u.x, 1e-12);
  EXPECT_NEAR(out.request.params.target_m.y, -0.15 * u.y, 1e-12);
  EXPECT_NEAR(out.request.params.theta_rad, std::atan2(u.y, u.x), 1e-12);
  EXPECT_TRUE(out.request.params.avoid_ball);
  EXPECT_EQ(out.status, TacticStatus::kInProgress);
}

TEST(PositionForPenaltyTacticTest, SucceedsInItsPoseOnceThePenaltyIsReady) {
  Scene s({0.95, 0.0});
  s.own(1, {0.80, 0.0}, 0.0);
  PositionForPenalty t;
  s.game(RunState::kRestartSetup, Restart::kPenalty, true);
  EXPECT_EQ(s.run(t, 1).status, TacticStatus::kInProgress);
  s.game(RunState::kRestartReady, Restart::kPenalty, true);
  EXPECT_EQ(s.run(t, 1).status, TacticStatus::kSucceeded);
}

TEST(PositionForPenaltyTacticTest, WithoutTheBallItUsesTheMark) {
  Scene s({0.0, 0.0});
  s.belief.ball.valid = false;
  s.own(1, {0.2, 0.3});
  PositionForPenalty t;
  const TacticOutput out = s.run(t, 1);
  EXPECT_NEAR(out.request.params.target_m.x, 0.80, 1e-12);
  EXPECT_NEAR(out.request.params.target_m.y, 0.0, 1e-12);
}

// Their goalie steps across to cover the side the kicker faces; a kicker that re-aimed each frame
// would swing to the other side and back, and never be still for the referee's placement check.
// Through the setup the first aim holds; once the penalty is ready the kicker aims afresh.
TEST(PositionForPenaltyTacticTest, TheAimHoldsThroughTheSetupWhileTheGoalieMoves) {
  Scene s({0.95, 0.0});
  s.own(1, {0.80, 0.0}, 0.0);
  s.opponent(4, {1.35, 0.08});
  s.game(RunState::kRestartSetup, Restart::kPenalty, true);
  PositionForPenalty t;
  const Vec2 first = s.run(t, 1).request.params.target_m;
  EXPECT_GT(first.y, 0.0);  // aiming at the open -y side puts the kicker at +y
  s.move_opponent(4, {1.35, -0.08});
  EXPECT_EQ(s.run(t, 1).request.params.target_m, first);
  s.game(RunState::kRestartReady, Restart::kPenalty, true);
  EXPECT_LT(s.run(t, 1).request.params.target_m.y, 0.0);
}

}  // namespace
}  // namespace stp::tactics
