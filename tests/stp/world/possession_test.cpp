// Ball possession (stp/world/possession.cpp): a claim needs a near and clearly closest robot
// for the hold time; the holder keeps the ball out to the leave distance; a ball hovering at a
// threshold does not flicker; a pass goes ours -> loose -> theirs with the time since each.
#include "stp/world/possession.h"

#include <gtest/gtest.h>

#include "belief_builder.h"

namespace stp::world {
namespace {

using sim::wire::Time;
using sim::wire::Vec2;
using test::BeliefBuilder;

// Defaults: enter 0.15 m, leave 0.20 m, lead 0.03 m, hold 0.1 s (3 frames of 8 ticks at 240 Hz).

TEST(PossessionTrackerTest, ANearRobotClaimsTheBallAfterTheHoldTime) {
  PossessionTracker t;
  BeliefBuilder s;
  s.ball({0.12, 0.0}).own(2, {0.0, 0.0}).opponent(5, {1.0, 0.0});
  EXPECT_EQ(t.update(s.at(0)).owner, BallOwner::kLoose);
  EXPECT_EQ(t.update(s.at(1)).owner, BallOwner::kLoose);
  EXPECT_EQ(t.update(s.at(2)).owner, BallOwner::kLoose);
  const PossessionState& p = t.update(s.at(3));  // 24 ticks = 0.1 s after the first
  EXPECT_EQ(p.owner, BallOwner::kOurs);
  EXPECT_EQ(p.our_robot, 2);
  EXPECT_FALSE(p.their_robot.has_value());
  EXPECT_DOUBLE_EQ(p.since_ours_s, 0.0);
  EXPECT_DOUBLE_EQ(p.since_theirs_s, kNeverS);
}

TEST(PossessionTrackerTest, BeforeAnyPossessionBothSidesHaveNeverHadIt) {
  PossessionTracker t;
  BeliefBuilder s;
  s.ball({0.0, 0.0}).own(1, {-1.0, 0.0}).opponent(5, {1.0, 0.0});
  const PossessionState& p = t.update(s.at(0));
  EXPECT_EQ(p.owner, BallOwner::kLoose);
  EXPECT_DOUBLE_EQ(p.since_ours_s, kNeverS);
  EXPECT_DOUBLE_EQ(p.since_theirs_s, kNeverS);
}

TEST(PossessionTrackerTest, APassGoesFromUsThroughLooseToThem) {
  PossessionTracker t;
  BeliefBuilder s;
  s.ball({0.1, 0.0}).own(1, {0.0, 0.0}).opponent(6, {1.1, 0.0});
  for (int f = 0; f <= 3; ++f) t.update(s.at(f));
  ASSERT_EQ(t.state().owner, BallOwner::kOurs);
  // The ball rolls 0.08 m a frame (2.4 m/s) towards the opponent and stops 0.12 m before it.
  std::vector<BallOwner> owners;
  for (int f = 4; f <= 20; ++f) {
    const double x = 0.1 + 0.08 * (f - 3);
    if (x < 0.97) {
      s.ball({x, 0.0}, {2.4, 0.0});
    } else {
      s.ball({0.98, 0.0});
    }
    owners.push_back(t.update(s.at(f)).owner);
  }
  // Frame 4: 0.18 m from our robot, still ours; frame 5 at 0.26 m: out of reach, so the raw
  // answer is loose from frame 5 and the owner follows after the hold, at frame 8. The ball
  // stops by the opponent at frame 14, which has it from frame 17.
  EXPECT_EQ(owners[4 - 4], BallOwner::kOurs);
  EXPECT_EQ(owners[7 - 4], BallOwner::kOurs);
  EXPECT_EQ(owners[8 - 4], BallOwner::kLoose);
  EXPECT_EQ(owners[16 - 4], BallOwner::kLoose);
  EXPECT_EQ(owners[17 - 4], BallOwner::kTheirs);
  EXPECT_EQ(t.state().owner, BallOwner::kTheirs);
  EXPECT_EQ(t.state().their_robot, 6);
  ASSERT_TRUE(t.state().last_ours.has_value());
  EXPECT_EQ(*t.state().last_ours, Time{7 * 8});
  EXPECT_NEAR(t.state().since_ours_s, (20 - 7) * 8 / 240.0, 1e-12);
  EXPECT_DOUBLE_EQ(t.state().since_theirs_s, 0.0);
}

TEST(PossessionTrackerTest, ABallHoveringAtTheClaimDistanceDoesNotFlicker) {
  PossessionTracker t;
  BeliefBuilder s;
  s.own(1, {0.0, 0.0}).opponent(5, {1.0, 1.0});
  for (int f = 0; f < 60; ++f) {
    s.ball({f % 2 == 0 ? 0.14 : 0.16, 0.0});
    EXPECT_EQ(t.update(s.at(f)).owner, BallOwner::kLoose) << "frame " << f;
  }
}

TEST(PossessionTrackerTest, ABallHoveringAtTheLeaveDistanceStaysOurs) {
  PossessionTracker t;
  BeliefBuilder s;
  s.ball({0.1, 0.0}).own(1, {0.0, 0.0}).opponent(5, {1.0, 1.0});
  for (int f = 0; f <= 3; ++f) t.update(s.at(f));
  ASSERT_EQ(t.state().owner, BallOwner::kOurs);
  for (int f = 4; f <= 60; ++f) {
    // 0.17 m is inside the leave distance, 0.21 m outside: the raw answer alternates.
    s.ball({f % 2 == 0 ? 0.17 : 0.21, 0.0});
    EXPECT_EQ(t.update(s.at(f)).owner, BallOwner::kOurs) << "frame " << f;
  }
  // Out of reach for good: lost after the hold.
  s.ball({0.3, 0.0});
  t.update(s.at(61));
  t.update(s.at(63));
  EXPECT_EQ(t.state().owner, BallOwner::kOurs);
  t.update(s.at(64));
  EXPECT_EQ(t.state().owner, BallOwner::kLoose);
}

TEST(PossessionTrackerTest, AContestedBallIsLooseAndTheHolderKeepsIt) {
  {
    PossessionTracker t;
    BeliefBuilder s;
    s.ball({0.0, 0.0}).own(1, {-0.11, 0.0}).opponent(5, {0.12, 0.0});  // 1 cm apart
    for (int f = 0; f < 10; ++f) EXPECT_EQ(t.update(s.at(f)).owner, BallOwner::kLoose);
  }
  PossessionTracker t;
  BeliefBuilder s;
  s.ball({0.0, 0.0}).own(1, {-0.11, 0.0}).opponent(5, {0.5, 0.0});
  for (int f = 0; f <= 3; ++f) t.update(s.at(f));
  ASSERT_EQ(t.state().owner, BallOwner::kOurs);
  // An opponent arrives level with our robot: we keep it; clearly closer: it takes it.
  s.b.opponents[0].pos_m = {0.11, 0.0};
  for (int f = 4; f < 10; ++f) EXPECT_EQ(t.update(s.at(f)).owner, BallOwner::kOurs);
  s.b.opponents[0].pos_m = {0.07, 0.0};
  for (int f = 10; f <= 13; ++f) t.update(s.at(f));
  EXPECT_EQ(t.state().owner, BallOwner::kTheirs);
  EXPECT_EQ(t.state().their_robot, 5);
}

TEST(PossessionTrackerTest, AFastBallPassingARobotIsNotClaimed) {
  PossessionTracker t;
  BeliefBuilder s;
  s.ball({0.0, 0.1}, {3.0, 0.0}).own(1, {0.0, 0.0});
  for (int f = 0; f < 10; ++f) EXPECT_EQ(t.update(s.at(f)).owner, BallOwner::kLoose);
  // The same ball moving with the robot (dribbled) is claimed.
  s.b.own[0].vel_mps = {2.8, 0.0};
  for (int f = 10; f <= 13; ++f) t.update(s.at(f));
  EXPECT_EQ(t.state().owner, BallOwner::kOurs);
}

TEST(PossessionTrackerTest, AnUnseenBallOnADribblerBelongsToThatSide) {
  PossessionTracker t;
  BeliefBuilder s;
  s.ball({0.0, 0.0}).own(1, {-0.5, 0.0}).opponent(8, {0.3, 0.0});
  s.b.ball.seen = false;
  s.b.ball.on_dribbler_of = tracking::RobotRef{tracking::Side::kOpponent, 8};
  for (int f = 0; f <= 3; ++f) t.update(s.at(f));
  EXPECT_EQ(t.state().owner, BallOwner::kTheirs);
  EXPECT_EQ(t.state().their_robot, 8);
}

TEST(PossessionTrackerTest, NoBallIsALooseBall) {
  PossessionTracker t;
  BeliefBuilder s;
  s.ball({0.1, 0.0}).own(1, {0.0, 0.0});
  for (int f = 0; f <= 3; ++f) t.update(s.at(f));
  ASSERT_EQ(t.state().owner, BallOwner::kOurs);
  s.no_ball();
  for (int f = 4; f <= 7; ++f) t.update(s.at(f));
  EXPECT_EQ(t.state().owner, BallOwner::kLoose);
}

}  // namespace
}  // namespace stp::world
