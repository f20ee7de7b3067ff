// The active tactics' failure when the opponent takes the ball (stp/tactics/possession_loss.cpp):
// an opponent holding the ball for half a second fails the tactic and it stays failed; a touch
// does not; a hold already going on when the tactic started does not; the contesting tactics
// never fail on it.
#include "stp/tactics/possession_loss.h"

#include <gtest/gtest.h>

#include "active_scene.h"
#include "stp/tactics/active_def.h"
#include "stp/tactics/dribble_to_region.h"
#include "stp/tactics/pass.h"
#include "stp/tactics/shoot.h"
#include "stp/world/world_model.h"

namespace stp::tactics {
namespace {

using active_test::Scene;

// Runs `t` for robot 1 on frames [from, to) (30 Hz: 8 ticks at 240 Hz), the proximity filled in
// as the world model does; the status of the last run.
TacticStatus frames(Scene& s, Tactic& t, int from, int to) {
  TacticStatus last = TacticStatus::kInProgress;
  for (int f = from; f < to; ++f) {
    s.belief.time = sim::wire::Time{static_cast<std::int64_t>(f) * 8};
    s.belief.proximity = world::ball_proximity(s.belief);
    last = s.run(t, 1).status;
  }
  return last;
}

// Opponent 5 with the ball on its front at (0.5, 0); our robot 1 half a metre away.
Scene held() {
  Scene s({0.4, 0.0});
  s.own(1, {-0.1, 0.0}).own(2, {-0.5, 0.6}).opponent(5, {0.5, 0.0}).bind(2, 2);
  return s;
}

TEST(PossessionLossTest, AnOpponentHoldingTheBallFailsTheTacticAndItStaysFailed) {
  Scene s = held();
  s.ball_at({0.0, 0.0});  // loose at first, nearer our robot
  Shoot t(ShootMode::kAim, std::nullopt);
  EXPECT_EQ(frames(s, t, 0, 5), TacticStatus::kInProgress);
  s.ball_at({0.4, 0.0});                                      // the opponent takes it
  EXPECT_EQ(frames(s, t, 5, 19), TacticStatus::kInProgress);  // 14 frames: under half a second
  const TacticStatus at_half_second = frames(s, t, 19, 21);
  EXPECT_EQ(at_half_second, TacticStatus::kFailed);
  s.ball_at({0.0, 0.0});
  EXPECT_EQ(frames(s, t, 21, 25), TacticStatus::kFailed);
}

TEST(PossessionLossTest, ATouchIsNoFailure) {
  Scene s = held();
  s.ball_at({0.0, 0.0});
  DribbleToRegion t(Region{CircleArea{{Coordinate::Origin::kAbsolute, {0.6, 0.6}}, 0.2}});
  frames(s, t, 0, 3);
  s.ball_at({0.4, 0.0});
  EXPECT_EQ(frames(s, t, 3, 12), TacticStatus::kInProgress);  // 0.3 s on its front
  s.ball_at({0.0, 0.3});
  EXPECT_EQ(frames(s, t, 12, 60), TacticStatus::kInProgress);
}

TEST(PossessionLossTest, AHoldGoingOnAtTheStartIsNoFailureButALaterOneIs) {
  Scene s = held();
  Pass t(RoleRef{2});
  EXPECT_NE(frames(s, t, 0, 40), TacticStatus::kFailed);
  s.ball_at({0.0, 0.6});  // released
  EXPECT_NE(frames(s, t, 40, 50), TacticStatus::kFailed);
  s.ball_at({0.4, 0.0});  // taken again
  EXPECT_EQ(frames(s, t, 50, 70), TacticStatus::kFailed);
}

TEST(PossessionLossTest, TheContestingTacticsNeverFailOnIt) {
  Scene s = held();
  s.ball_at({0.0, 0.0});
  ActiveDef t(std::nullopt);
  frames(s, t, 0, 3);
  s.ball_at({0.4, 0.0});
  EXPECT_NE(frames(s, t, 3, 60), TacticStatus::kFailed);
}

}  // namespace
}  // namespace stp::tactics
