// The spin_to_region tactic (stp/tactics/spin_to_region.cpp; paper Table 2, Table 11's
// SpinAtBall): MoveBall with TacticKind::kSpin toward the region's point chosen by
// eval::sample_target (one of ours gets there first, nobody on the way), no kick; success once
// the ball is in the region or has been spun off toward it.
#include "stp/tactics/spin_to_region.h"

#include <gtest/gtest.h>

#include "active_scene.h"

namespace stp::tactics {
namespace {

using active_test::kOnFront;
using active_test::Scene;
using skills::Machine;

Region disc(Vec2 c, double r) {
  return Region{CircleArea{{Coordinate::Origin::kAbsolute, c}, r}};
}

TEST(SpinToRegionTacticTest, SpinsTheBallTowardAPointOfTheRegion) {
  Scene s({1.2, 1.1});  // against their corner's wall
  s.own(1, {1.2, 1.1 - kOnFront}, active_test::kPi / 2);
  SpinToRegion t(disc({0.6, 0.6}, 0.25));
  EXPECT_EQ(t.name(), "spin_to_region");
  EXPECT_TRUE(t.active());
  const TacticOutput out = s.run(t, 1);
  EXPECT_EQ(out.request.machine, Machine::kMoveBall);
  EXPECT_EQ(out.request.params.tactic, skills::TacticKind::kSpin);
  EXPECT_EQ(out.request.params.kick, skills::KickMode::kNoKick);
  EXPECT_LE((out.request.params.target_m - Vec2{0.6, 0.6}).norm(), 0.25 + 1e-9);
  EXPECT_EQ(out.status, TacticStatus::kInProgress);
}

TEST(SpinToRegionTacticTest, ChoosesThePartOfTheRegionOurTeammateReachesFirst) {
  // Ball on the +y wall; an opponent on the region's centre side toward -x, a teammate toward
  // +x: the point must beat the centre, on the teammate's side.
  Scene s({0.3, 1.1});
  s.own(1, {0.3, 1.1 - kOnFront}, active_test::kPi / 2).own(2, {0.9, 0.5});
  s.opponent(5, {0.3, 0.55});
  const Vec2 centre{0.5, 0.6};
  SpinToRegion t(disc(centre, 0.35));
  const Vec2 to = s.run(t, 1).request.params.target_m;
  EXPECT_LE((to - centre).norm(), 0.35 + 1e-9);
  const SpinToRegionConfig config;
  EXPECT_GT(spin_region_value(to, s.belief, 1, config),
            spin_region_value(centre, s.belief, 1, config) + 0.1);
  EXPECT_GT(to.x, centre.x);
  EXPECT_EQ(s.run(t, 1).request.params.target_m, to);
}

TEST(SpinToRegionTacticTest, SucceedsWhenTheBallIsSpunOffTowardTheRegion) {
  Scene s({1.2, 1.1 - 2 * kOnFront});
  s.own(1, {1.2, 1.1 - kOnFront});
  SpinToRegion t(disc({0.6, 0.6}, 0.25));
  EXPECT_EQ(s.run(t, 1).status, TacticStatus::kInProgress);
  s.ball_at({1.05, 0.85}, {-0.5, -0.4});  // 0.64 m/s toward the region
  EXPECT_EQ(s.run(t, 1).status, TacticStatus::kSucceeded);
}

TEST(SpinToRegionTacticTest, SucceedsWithTheBallInTheRegion) {
  Scene s({0.55, 0.5});
  s.own(1, {0.2, 0.2});
  SpinToRegion t(disc({0.6, 0.6}, 0.25));
  EXPECT_EQ(s.run(t, 1).status, TacticStatus::kSucceeded);
}

}  // namespace
}  // namespace stp::tactics
