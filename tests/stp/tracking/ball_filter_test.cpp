// The ball filter (stp/tracking/ball_filter.cpp) against the simulator's exact two-phase
// kinematics: velocity of a rolling ball, the stop point of a kicked ball, kicks near robots,
// stray sightings, missing data and the ball held by an opponent; balls the referee places
// elsewhere, sightings no physical motion explains, slivers of a half-hidden ball, and bounces
// off the walls.
#include "stp/tracking/ball_filter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "sim/wire/field_geometry.h"
#include "tests/stp/tracking/synthetic_stream.h"

namespace stp::tracking {
namespace {

using sim::wire::Time;
using sim::wire::Vec2;
using testing::kFrameTicks;
using testing::kRate;
using testing::NoisyCamera;
using testing::TruthBall;
using testing::TruthRobot;

class BallFilterTest : public ::testing::Test {
 protected:
  void see(Vec2 z, const RobotsView& robots = {}, double confidence = 1.0) {
    const sim::wire::BallDetection zs[] = {{z, confidence}};
    filter.update(t, zs, robots, diagnostics);
  }
  void miss(const RobotsView& robots = {}) { filter.update(t, {}, robots, diagnostics); }
  void advance(TruthBall& ball, std::int64_t ticks) {
    for (std::int64_t k = 0; k < ticks; ++k) ball.tick();
    t = t + ticks;
  }
  static RobotsView own_robot(int id, const TruthRobot& r) {
    RobotsView view;
    view.add({{Side::kOwn, id}, r.pos_m, r.vel_mps, r.omega_radps, r.theta_rad});
    return view;
  }

  TrackerConfig config;
  BallFilter filter{config.ball, config.body, kRate};
  TrackingDiagnostics diagnostics;
  Time t{0};
};

TEST_F(BallFilterTest, RollingBallVelocityIsWithinAFewCentimetresPerSecondAfterHalfASecond) {
  NoisyCamera camera(1, "ball-filter-test/rolling", 0.002);
  TruthBall truth;
  truth.pos_m = {-1.2, 0.3};
  truth.roll({1.0, 0.0});
  for (int frame = 0; frame < 60; ++frame) {
    see(camera.noisy(truth.pos_m));
    const BallBelief b = filter.belief(t, {});
    if (frame >= 15) {  // 0.5 s
      EXPECT_LT((b.vel_mps - truth.vel_mps).norm(), 0.03) << frame;
      EXPECT_LT((b.pos_m - truth.pos_m).norm(), 0.004) << frame;
    }
    advance(truth, kFrameTicks);
  }
  EXPECT_EQ(filter.phase().phase, BallPhase::kRolling);
}

// A robot at the origin kicks a resting ball off its dribbler at `speed` along its heading,
// `offset_ticks` (0-7) after a frame; the filter sees every frame.
struct KickRun {
  std::vector<BallBelief> after_kick;  // beliefs at the frames after the kick
  std::vector<TruthBall> truth;        // the truth at those frames
  std::vector<Vec2> stop_predictions;  // where the filter then believes the ball will stop
  std::vector<BallPhase> phases;       // the filter's phase estimate then
  Vec2 truth_stop;
};

KickRun kick_from_robot(double speed, double heading, int offset_ticks, int frames_after) {
  TrackerConfig config;
  BallFilter filter(config.ball, config.body, kRate);
  TrackingDiagnostics diagnostics;
  NoisyCamera camera(2, "ball-filter-test/kick", 0.002);
  TruthRobot robot;
  robot.pos_m = {-1.0, -0.5};
  robot.theta_rad = heading;
  RobotsView robots;
  robots.add({{Side::kOwn, 0}, robot.pos_m, {}, 0.0, robot.theta_rad});
  TruthBall ball;
  ball.pos_m = robot.dribbler_point();
  Time t{0};
  auto frame = [&] {
    const sim::wire::BallDetection z[] = {camera.ball(ball.pos_m)};
    filter.update(t, z, robots, diagnostics);
  };
  for (int i = 0; i < 10; ++i) {
    frame();
    t = t + kFrameTicks;
  }
  t = t - kFrameTicks;
  for (int k = 0; k < offset_ticks; ++k) ball.tick();
  ball.kick(Vec2{std::cos(heading), std::sin(heading)} * speed);
  for (int k = offset_ticks; k < kFrameTicks; ++k) ball.tick();
  KickRun run;
  run.truth_stop = ball.stop_point();
  for (int i = 0; i < frames_after; ++i) {
    t = t + kFrameTicks;
    frame();
    run.after_kick.push_back(filter.belief(t, robots));
    run.truth.push_back(ball);
    run.stop_predictions.push_back(filter.belief(t + 240 * 20, robots).pos_m);
    run.phases.push_back(filter.phase().phase);
    for (int k = 0; k < kFrameTicks; ++k) ball.tick();
  }
  return run;
}

TEST_F(BallFilterTest, KickNearARobotIsPickedUpWithinThreeFrames) {
  // The kick at every tick between two frames.
  for (int offset = 0; offset < kFrameTicks; ++offset) {
    const KickRun run = kick_from_robot(3.5, 0.3, offset, 4);
    auto vel_error = [&](int i) {
      return (run.after_kick[i].vel_mps - run.truth[i].vel_mps).norm();
    };
    // The first frame after the kick: where the ball is, even if not yet how fast.
    EXPECT_LT((run.after_kick[0].pos_m - run.truth[0].pos_m).norm(), 0.01) << offset;
    EXPECT_TRUE(run.after_kick[0].seen);
    // The third: its velocity within 7 % of the kick, and the fourth within 4 %.
    EXPECT_LT(vel_error(1), 0.4) << offset;
    EXPECT_LT(vel_error(2), 0.25) << offset;
    EXPECT_LT(vel_error(3), 0.15) << offset;
  }
}

TEST_F(BallFilterTest, KickedBallStopPointIsPredictedWithinFiveCentimetres) {
  // 3 m/s: 0.24 s sliding to 2.14 m/s, then 6.1 s rolling; 7.2 m in all (on an unbounded
  // carpet). Early on, the stop point's error is (speed / roll decel) times the velocity's,
  // six times: with 2 mm noise it is under 5 cm from 0.8 s after the kick, about 3 cm at 1 s.
  for (int offset = 0; offset < kFrameTicks; offset += 3) {
    const KickRun run = kick_from_robot(3.0, 0.0, offset, 90);
    for (std::size_t i = 0; i < run.after_kick.size(); ++i) {
      const double since_kick_s = static_cast<double>(i + 1) / 30.0;
      if (since_kick_s >= 0.4) {
        EXPECT_EQ(run.phases[i], BallPhase::kRolling);
      }
      if (since_kick_s < 0.8) continue;
      EXPECT_LT((run.stop_predictions[i] - run.truth_stop).norm(), 0.05)
          << "kick " << offset << " ticks after a frame, " << since_kick_s << " s before";
    }
  }
}

TEST_F(BallFilterTest, StraySightingAwayFromRobotsIsIgnoredUnlessTheNextAgrees) {
  NoisyCamera camera(4, "ball-filter-test/stray", 0.002);
  const Vec2 ball{0.5, 0.5};
  for (int i = 0; i < 10; ++i) {
    see(camera.noisy(ball));
    t = t + kFrameTicks;
  }
  see({1.0, 0.5});  // an orange blob elsewhere, once
  EXPECT_FALSE(filter.belief(t, {}).seen);
  EXPECT_LT((filter.belief(t, {}).pos_m - ball).norm(), 0.01);
  t = t + kFrameTicks;
  see(camera.noisy(ball));
  EXPECT_TRUE(filter.belief(t, {}).seen);
  EXPECT_EQ(diagnostics.ball_outliers, 1);
  EXPECT_EQ(diagnostics.ball_resets, 0);

  // A bounce (here: a jump) seen in two frames in a row, consistent with each other, resets.
  t = t + kFrameTicks;
  see({0.8, 0.5});
  t = t + kFrameTicks;
  see({0.85, 0.5});
  const BallBelief b = filter.belief(t, {});
  EXPECT_TRUE(b.seen);
  EXPECT_NEAR(b.pos_m.x, 0.85, 1e-9);
  EXPECT_NEAR(b.vel_mps.x, 1.5, 1e-9);  // 5 cm in one frame
  EXPECT_EQ(diagnostics.ball_resets, 1);
}

TEST_F(BallFilterTest, UnseenBallKeepsItsPredictionWithGrowingCovariance) {
  NoisyCamera camera(5, "ball-filter-test/unseen", 0.002);
  TruthBall truth;
  truth.pos_m = {-1.0, -0.5};
  truth.roll({0.8, 0.6});
  for (int i = 0; i < 20; ++i) {
    see(camera.noisy(truth.pos_m));
    advance(truth, kFrameTicks);
  }
  double last_var = 0.0;
  for (int i = 0; i < 15; ++i) {
    miss();
    const BallBelief b = filter.belief(t, {});
    EXPECT_FALSE(b.seen);
    EXPECT_FALSE(b.on_dribbler_of);
    EXPECT_NEAR(b.age_s, (i + 1) / 30.0, 1e-9);
    EXPECT_LT((b.pos_m - truth.pos_m).norm(), 0.01) << i;
    EXPECT_GT(b.pos_cov_m2.xx, last_var);
    last_var = b.pos_cov_m2.xx;
    advance(truth, kFrameTicks);
  }
  see(camera.noisy(truth.pos_m));  // seen again where predicted: no reset
  EXPECT_TRUE(filter.belief(t, {}).seen);
  EXPECT_EQ(diagnostics.ball_resets, 0);
}

TEST_F(BallFilterTest, BallLostAtAnOpponentStaysAtItsBearingFromThatOpponent) {
  // An opponent (no heading known) at the origin; the ball rolls into its front from +x.
  RobotsView robots;
  robots.add({{Side::kOpponent, 7}, {0.0, 0.0}, {}, 0.0, std::nullopt});
  TruthBall truth;
  truth.pos_m = {0.5, 0.0};
  truth.roll({-0.8, 0.0});
  while (truth.pos_m.x > 0.14) {
    see(truth.pos_m, robots);
    advance(truth, kFrameTicks);
  }
  miss(robots);
  BallBelief b = filter.belief(t, robots);
  ASSERT_TRUE(b.on_dribbler_of);
  EXPECT_EQ(*b.on_dribbler_of, (RobotRef{Side::kOpponent, 7}));
  EXPECT_NEAR(b.pos_m.x, 0.0965, 1e-9);
  // The opponent drives off along y with the ball.
  RobotsView moved;
  moved.add({{Side::kOpponent, 7}, {0.0, 0.4}, {0.0, 1.0}, 0.0, std::nullopt});
  t = t + kFrameTicks;
  miss(moved);
  b = filter.belief(t, moved);
  EXPECT_NEAR(b.pos_m.x, 0.0965, 1e-9);
  EXPECT_NEAR(b.pos_m.y, 0.4, 1e-9);
  EXPECT_NEAR(b.vel_mps.y, 1.0, 1e-9);
  // Its track is deleted: the ball keeps its last estimate, no longer held.
  t = t + kFrameTicks;
  miss({});
  EXPECT_FALSE(filter.belief(t, {}).on_dribbler_of);
}

TEST_F(BallFilterTest, ALostBallIsNotPutOnARobotThatArrivesLater) {
  see({0.5, 0.5});
  for (int i = 0; i < 15; ++i) {  // half a second unseen, no robot near
    t = t + kFrameTicks;
    miss();
  }
  TruthRobot robot;
  robot.pos_m = Vec2{0.5, 0.5} - Vec2{0.0965, 0.0};
  t = t + kFrameTicks;
  miss(own_robot(0, robot));
  EXPECT_FALSE(filter.belief(t, own_robot(0, robot)).on_dribbler_of);
}

TEST_F(BallFilterTest, BallLeavingARobotIsNotPutOnItsDribbler) {
  TruthRobot robot;
  const RobotsView robots = own_robot(1, robot);
  TruthBall truth;
  truth.pos_m = robot.dribbler_point() + Vec2{0.005, 0.0};
  truth.roll({1.0, 0.0});
  for (int i = 0; i < 3; ++i) {
    see(truth.pos_m, robots);
    advance(truth, kFrameTicks);
  }
  miss(robots);
  const BallBelief b = filter.belief(t, robots);
  EXPECT_FALSE(b.on_dribbler_of);
  EXPECT_LT((b.pos_m - truth.pos_m).norm(), 0.01);
}

// A robot on the field with the ball rolling into its dribbler, held there unseen: the ball at
// its dribbler point, believed on its dribbler.
class HeldBallTest : public BallFilterTest {
 protected:
  void hold_ball_on(const TruthRobot& robot) {
    const RobotsView robots = own_robot(1, robot);
    TruthBall ball;
    ball.pos_m = robot.dribbler_point() + Vec2{0.3, 0.0}.rotated(robot.theta_rad);
    ball.roll(Vec2{-0.6, 0.0}.rotated(robot.theta_rad));
    while ((ball.pos_m - robot.dribbler_point()).norm() > 0.03) {
      see(ball.pos_m, robots);
      advance(ball, kFrameTicks);
    }
    t = t + kFrameTicks;
    miss(robots);
    ASSERT_TRUE(filter.belief(t, robots).on_dribbler_of);
  }
};

TEST_F(HeldBallTest, BallPlacedFarFromTheDribblerThatHeldItStartsThereAtRest) {
  // Half time in a match: a ball believed on a dribbler at the corner for 10 s, then put on
  // the centre spot by the referee. The dribbler point at the previous frame and the sighting
  // are 1.5 m apart, 45 m/s over one frame: the filter used to believe that "kick".
  TruthRobot robot;
  robot.pos_m = {1.15, 0.85};
  robot.theta_rad = 0.6;
  const RobotsView robots = own_robot(1, robot);
  hold_ball_on(robot);
  for (int i = 0; i < 300; ++i) {
    t = t + kFrameTicks;
    miss(robots);
  }
  t = t + kFrameTicks;
  see({0.0, 0.0}, robots);
  const BallBelief b = filter.belief(t, robots);
  EXPECT_TRUE(b.seen);
  EXPECT_FALSE(b.on_dribbler_of);
  EXPECT_LT(b.pos_m.norm(), 1e-9);
  EXPECT_EQ(b.vel_mps, (Vec2{}));
  // And it stays there, predicted 67 ms ahead as a team sees it (the second sighting, 1.4 mm
  // off, gives a small velocity: a newly seen ball's is uncertain).
  t = t + kFrameTicks;
  see({0.001, -0.001}, robots);
  EXPECT_LT(filter.belief(t + 16, robots).pos_m.norm(), 0.006);
  EXPECT_LT(filter.belief(t + 16, robots).vel_mps.norm(), 0.05);
}

TEST_F(HeldBallTest, LeavingADribblerFasterThanAKickCanIsNotAKick) {
  // A robot at rest: a kick sends the ball at most 4 m/s (plus 0.5 of margin) off its bar.
  TruthRobot robot;
  robot.pos_m = {-0.5, 0.2};
  const RobotsView robots = own_robot(1, robot);
  hold_ball_on(robot);
  const Vec2 bar = robot.dribbler_point();
  // 0.2 m from the bar in one frame, 6 m/s: under the 6.5 m/s any ball may move, but more than
  // this robot could have kicked it. The ball was beside the robot, not on its dribbler.
  t = t + kFrameTicks;
  see(bar + Vec2{0.2, 0.0}, robots);
  EXPECT_EQ(filter.belief(t, robots).vel_mps, (Vec2{}));
  EXPECT_TRUE(filter.belief(t, robots).seen);
}

TEST_F(HeldBallTest, AKickOffTheDribblerKeepsItsSpeed) {
  // The other side of the bound: 0.12 m in one frame is 3.6 m/s, a kick.
  TruthRobot robot;
  robot.pos_m = {-0.5, 0.2};
  const RobotsView robots = own_robot(1, robot);
  hold_ball_on(robot);
  t = t + kFrameTicks;
  see(robot.dribbler_point() + Vec2{0.12, 0.0}, robots);
  const BallBelief b = filter.belief(t, robots);
  EXPECT_NEAR(b.vel_mps.x, 3.6, 1e-9);
  EXPECT_NEAR(b.vel_mps.y, 0.0, 1e-9);
}

TEST_F(HeldBallTest, BallReappearingBesideTheRobotIsNotTakenForAKick) {
  // Believed on the dribbler of a robot facing +x, the ball shows up at the robot's side: 4 m/s
  // from the bar, a kick's speed, but across the kicker. It had been lying beside the robot,
  // hidden by its edge; the filter starts there at rest.
  TruthRobot robot;
  robot.pos_m = {-0.5, 0.2};
  const RobotsView robots = own_robot(1, robot);
  hold_ball_on(robot);
  t = t + kFrameTicks;
  see(robot.pos_m + Vec2{0.02, 0.11}, robots);
  EXPECT_EQ(filter.belief(t, robots).vel_mps, (Vec2{}));
}

TEST_F(BallFilterTest, AnOpponentsKickLeavesFromItsFrontTowardTheBall) {
  // An opponent (heading unknown) takes the ball rolling in from +x, turns a quarter while it
  // holds it, and kicks it toward +y. Its kick leaves from its front toward the sighting, not
  // from the bearing at which it took the ball: 0.12 m past that front in one frame, 3.6 m/s.
  RobotsView robots;
  robots.add({{Side::kOpponent, 4}, {0.0, 0.0}, {}, 0.0, std::nullopt});
  TruthBall truth;
  truth.pos_m = {0.5, 0.0};
  truth.roll({-0.8, 0.0});
  while (truth.pos_m.x > 0.14) {
    see(truth.pos_m, robots);
    advance(truth, kFrameTicks);
  }
  for (int i = 0; i < 10; ++i) {
    miss(robots);
    t = t + kFrameTicks;
  }
  ASSERT_TRUE(filter.belief(t, robots).on_dribbler_of);
  see({0.0, 0.0965 + 0.12}, robots);
  const BallBelief b = filter.belief(t, robots);
  EXPECT_NEAR(b.vel_mps.x, 0.0, 1e-9);
  EXPECT_NEAR(b.vel_mps.y, 3.6, 1e-9);
}

TEST_F(BallFilterTest, SightingThatImpliesTwelveMetresPerSecondIsNotBelieved) {
  // The ball rests beside a robot (where a far sighting means a kick, believed at once), and
  // the referee moves it 0.4 m for a free kick: 12 m/s over one frame, three times what the
  // kicker gives. It is believed where it is seen, at rest.
  TruthRobot robot;
  robot.pos_m = {-1.0, -0.6};
  const RobotsView robots = own_robot(2, robot);
  NoisyCamera camera(6, "ball-filter-test/twelve", 0.002);
  const Vec2 ball = robot.pos_m + Vec2{0.0, 0.13};
  for (int i = 0; i < 10; ++i) {
    see(camera.noisy(ball), robots);
    t = t + kFrameTicks;
  }
  const Vec2 placed = ball + Vec2{0.4, 0.0};
  see(placed, robots);
  BallBelief b = filter.belief(t, robots);
  EXPECT_TRUE(b.seen);
  EXPECT_EQ(b.pos_m, placed);
  EXPECT_EQ(b.vel_mps, (Vec2{}));
  EXPECT_EQ(diagnostics.ball_resets, 1);
  for (int i = 0; i < 5; ++i) {
    t = t + kFrameTicks;
    see(camera.noisy(placed), robots);
  }
  b = filter.belief(t + 16, robots);
  EXPECT_LT((b.pos_m - placed).norm(), 0.004);
  EXPECT_LT(b.vel_mps.norm(), 0.1);
  EXPECT_EQ(diagnostics.ball_resets, 1);
}

TEST_F(BallFilterTest, BallPlacedAFewDecimetresFromARobotIsNotTakenForAKick) {
  // A penalty: the referee moves the ball 0.2 m from beside a robot at rest to the mark. Over
  // one frame that is 6 m/s, a speed a ball may have on the field, but not one this robot
  // could give a resting ball (4 m/s kicks, bounces slower than the ball came). At rest.
  TruthRobot robot;
  robot.pos_m = {0.6, -0.1};
  const RobotsView robots = own_robot(2, robot);
  const Vec2 ball = robot.pos_m + Vec2{0.14, 0.0};
  for (int i = 0; i < 10; ++i) {
    see(ball, robots);
    t = t + kFrameTicks;
  }
  see(ball + Vec2{0.18, 0.09}, robots);
  EXPECT_EQ(filter.belief(t, robots).vel_mps, (Vec2{}));
  // The same robot driving at 2 m/s into the ball could send it that fast: a contact.
  BallFilter pushed(config.ball, config.body, kRate);
  TruthRobot driving = robot;
  driving.vel_mps = {2.0, 0.0};
  const RobotsView moving = own_robot(2, driving);
  Time u{0};
  for (int i = 0; i < 10; ++i) {
    const sim::wire::BallDetection z[] = {{ball, 1.0}};
    pushed.update(u, z, moving, diagnostics);
    u = u + kFrameTicks;
  }
  const sim::wire::BallDetection far[] = {{ball + Vec2{0.18, 0.09}, 1.0}};
  pushed.update(u, far, moving, diagnostics);
  EXPECT_NEAR(pushed.belief(u, moving).vel_mps.x, 0.18 * 30.0, 1e-9);
}

TEST_F(BallFilterTest, BallPlacedFarAwayIsFollowedWithinTwoFrames) {
  // Away from robots a far sighting waits one frame for the next to agree (a stray orange
  // blob is not believed); then the ball is where it now is, at rest.
  NoisyCamera camera(7, "ball-filter-test/placed", 0.002);
  const Vec2 before{-0.5, 0.3}, placed{0.9, 0.3};  // 1.4 m apart
  for (int i = 0; i < 10; ++i) {
    see(camera.noisy(before));
    t = t + kFrameTicks;
  }
  see(camera.noisy(placed));
  EXPECT_FALSE(filter.belief(t, {}).seen);
  t = t + kFrameTicks;
  see(camera.noisy(placed));
  BallBelief b = filter.belief(t, {});
  EXPECT_TRUE(b.seen);
  EXPECT_LT((b.pos_m - placed).norm(), 0.008);
  EXPECT_LT(b.vel_mps.norm(), 0.3);  // the difference of two noisy sightings 33 ms apart
  for (int i = 0; i < 10; ++i) {
    t = t + kFrameTicks;
    see(camera.noisy(placed));
  }
  b = filter.belief(t + 16, {});
  EXPECT_LT((b.pos_m - placed).norm(), 0.004);
  EXPECT_LT(b.vel_mps.norm(), 0.05);
}

TEST_F(BallFilterTest, ASliverOfAHiddenBallIsUsedButWeighedByItsVisibleFraction) {
  // A ball at rest, then only a quarter of it visible: the sliver's centroid is 12 mm off
  // toward its visible side. As a whole ball that would be 4.8 sigma of 2.5 mm, outside the
  // gate with the estimate's own spread; as a quarter its noise is 2.5 + 0.75 * 15 mm.
  NoisyCamera camera(8, "ball-filter-test/sliver", 0.002);
  const Vec2 ball{0.4, -0.2};
  for (int i = 0; i < 20; ++i) {
    see(camera.noisy(ball));
    t = t + kFrameTicks;
  }
  BallFilter whole = filter;
  TrackingDiagnostics whole_diagnostics;
  const Vec2 sliver = ball + Vec2{0.012, 0.0};
  const sim::wire::BallDetection as_whole[] = {{sliver, 1.0}};
  whole.update(t, as_whole, {}, whole_diagnostics);
  EXPECT_FALSE(whole.belief(t, {}).seen) << "a whole ball 12 mm off is an outlier";

  see(sliver, {}, 0.25);
  const BallBelief b = filter.belief(t, {});
  EXPECT_TRUE(b.seen);
  EXPECT_EQ(diagnostics.ball_outliers, 0);
  EXPECT_LT((b.pos_m - ball).norm(), 0.003) << "the sliver moves the estimate little";
  EXPECT_LT(b.vel_mps.norm(), 0.05);
}

TEST_F(BallFilterTest, BounceOffASideWallIsPredictedWithoutAReset) {
  // On the 2004 field, a ball rolling at 2 m/s into the side wall at y = 1.15 at 60 degrees,
  // followed every frame and predicted 67 ms ahead (the team's latency) through the bounce.
  // The truth bounces as the simulator's ball does: the speed across the wall reversed and
  // scaled by 0.6, and sliding again. Without walls in the model the prediction ran through
  // the wall and the first sighting after the bounce was an outlier.
  BallFilter walled(config.ball, config.body, kRate,
                    ball_walls(sim::wire::FieldGeometry{}, config.body.ball_radius_m));
  NoisyCamera camera(9, "ball-filter-test/wall", 0.002);
  const double line = 1.15 - 0.0215;
  TruthBall ball;
  ball.pos_m = {-0.6, 0.55};
  ball.roll(Vec2{1.0, 1.732});
  std::vector<TruthBall> history;
  double worst = 0.0;
  bool bounced = false;
  for (std::int64_t tick = 0; tick < 240; ++tick) {
    history.push_back(ball);
    if (tick >= 16 && (tick - 16) % kFrameTicks == 0) {
      const Time captured{tick - 16};
      const sim::wire::BallDetection z[] = {
          camera.ball(history[static_cast<std::size_t>(captured.tick)].pos_m)};
      walled.update(captured, z, {}, diagnostics);
      if (tick >= 60) {
        const BallBelief b = walled.belief(Time{tick}, {});
        worst = std::max(worst, (b.pos_m - ball.pos_m).norm());
        EXPECT_TRUE(b.seen) << tick;
      }
    }
    ball.tick();
    if (ball.pos_m.y > line && ball.vel_mps.y > 0.0) {
      ball.pos_m.y = 2.0 * line - ball.pos_m.y;
      ball.kick({ball.vel_mps.x, -0.6 * ball.vel_mps.y});
      bounced = true;
    }
  }
  ASSERT_TRUE(bounced);
  EXPECT_EQ(diagnostics.ball_outliers, 0);
  EXPECT_EQ(diagnostics.ball_resets, 0);
  EXPECT_LT(worst, 0.02);
}

}  // namespace
}  // namespace stp::tracking
