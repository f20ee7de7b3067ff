// The ball filter (stp/tracking/ball_filter.cpp) against the simulator's exact two-phase
// kinematics: velocity of a rolling ball, the stop point of a kicked ball, kicks near robots,
// stray sightings, missing data and the ball held by an opponent.
#include "stp/tracking/ball_filter.h"

#include <gtest/gtest.h>

#include <vector>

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
  void see(Vec2 z, const RobotsView& robots = {}) {
    const Vec2 zs[] = {z};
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
    const Vec2 z[] = {camera.noisy(ball.pos_m)};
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

}  // namespace
}  // namespace stp::tracking
