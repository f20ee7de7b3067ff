// The tracking module as the team uses it (stp/tracking/tracker.cpp): frames in, beliefs at
// `now` out. Latency, the ball held on a dribbler while occluded and its reappearance, dropped
// frames, late and bad frames, and that asking for a belief changes nothing.
#include "stp/tracking/tracker.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "tests/stp/tracking/synthetic_stream.h"

namespace stp::tracking {
namespace {

using sim::wire::DetectionFrame;
using sim::wire::Time;
using sim::wire::Vec2;
using testing::kFrameTicks;
using testing::kRate;
using testing::NoisyCamera;
using testing::TruthBall;
using testing::TruthRobot;

constexpr std::int64_t kLatencyTicks = 24;  // 100 ms from capture to `now`

// The truth of one tick and the frame a camera would capture of it.
struct Snapshot {
  TruthBall ball;
  bool ball_visible = true;
  TruthRobot own;
  std::vector<Vec2> opponents;
};

DetectionFrame capture(Time t, const Snapshot& s, NoisyCamera& camera) {
  DetectionFrame f;
  f.capture_time = t;
  f.sequence = t.tick / kFrameTicks;
  if (s.ball_visible) f.balls.push_back(camera.ball(s.ball.pos_m));
  f.own.push_back(camera.own(0, s.own));
  for (const Vec2& p : s.opponents) f.opponents.push_back(camera.opponent(p));
  return f;
}

TEST(TrackerTest, BallRollingAtOneMetrePerSecondIsPredictedWithin20mmThrough100msOfLatency) {
  Tracker tracker(TrackerConfig{}, kRate);
  NoisyCamera camera(31, "tracker-test/latency", 0.002);
  Snapshot s;
  s.own.pos_m = {-1.0, 1.0};  // out of the way
  s.ball.pos_m = {-1.2, -0.4};
  s.ball.roll({0.8, 0.6});
  std::vector<Snapshot> history;
  double worst = 0.0;
  for (std::int64_t tick = 0; tick < 240 * 3; ++tick) {
    history.push_back(s);
    s.ball.tick();
    const std::int64_t captured = tick - kLatencyTicks;
    if (captured < 0 || captured % kFrameTicks != 0) continue;
    // Delivered now, 100 ms after its capture.
    tracker.update(capture(Time{captured}, history[static_cast<std::size_t>(captured)], camera));
    if (captured < 240 / 2) continue;  // half a second to converge
    const TrackedWorld w = tracker.belief(Time{tick});
    worst = std::max(worst, (w.ball.pos_m - history.back().ball.pos_m).norm());
    EXPECT_TRUE(w.ball.seen);
    EXPECT_NEAR(w.ball.age_s, 0.1, 1e-9);
  }
  EXPECT_LT(worst, 0.02);
  // Without the two-phase friction it would be 0.35 * 0.1^2 / 2 = 1.75 mm more; with it the
  // prediction is about as good as the filter's estimate at capture.
  EXPECT_LT(worst, 0.006);
}

// The ball rolls into the dribbler of a robot facing it and is caught; the camera cannot see
// it there. The robot drives 0.5 m with it, turning, then stops and kicks it away.
TEST(TrackerTest, OccludedBallStaysOnTheDribblerAndTrackingResumesWhenItReappears) {
  // The kicked ball rolls 1.9 m toward +y: past the side wall of a real field.
  Tracker tracker(TrackerConfig{}, kRate, testing::kOpenField);
  NoisyCamera camera(32, "tracker-test/occlusion", 0.002, 0.01);
  Snapshot s;
  s.own.pos_m = {0.0, -0.3};
  s.own.theta_rad = 0.0;
  s.ball.pos_m = {0.8, -0.3};
  s.ball.roll({-0.9, 0.0});
  enum class Stage { kApproach, kHeld, kKicked } stage = Stage::kApproach;
  double driven = 0.0, robot_speed = 0.0;
  int frames_since_kick = -1, held_frames = 0;
  for (std::int64_t tick = 0; tick < 240 * 3; ++tick) {
    if (tick % kFrameTicks == 0) {
      tracker.update(capture(Time{tick}, s, camera));
      const TrackedWorld w = tracker.belief(Time{tick});
      if (stage == Stage::kHeld) {
        ++held_frames;
        ASSERT_TRUE(w.ball.on_dribbler_of) << "held frame " << held_frames;
        EXPECT_EQ(*w.ball.on_dribbler_of, (RobotRef{Side::kOwn, 0}));
        EXPECT_FALSE(w.ball.seen);
        EXPECT_LT((w.ball.pos_m - s.own.dribbler_point()).norm(), 0.03) << held_frames;
        // And 100 ms ahead, where the team acts, it is still on the front.
        EXPECT_TRUE(tracker.belief(Time{tick + kLatencyTicks}).ball.on_dribbler_of);
      }
      if (stage == Stage::kKicked && ++frames_since_kick >= 2) {
        EXPECT_FALSE(w.ball.on_dribbler_of);
        EXPECT_TRUE(w.ball.seen);
        EXPECT_LT((w.ball.pos_m - s.ball.pos_m).norm(), 0.01) << frames_since_kick;
        if (frames_since_kick >= 3) {
          EXPECT_LT((w.ball.vel_mps - s.ball.vel_mps).norm(), 0.3) << frames_since_kick;
        }
      }
    }
    // The truth moves by one tick.
    switch (stage) {
      case Stage::kApproach:
        s.own.move_tick({}, 0.0);
        s.ball.tick();
        if ((s.ball.pos_m - s.own.dribbler_point()).norm() < 0.005) {
          stage = Stage::kHeld;
          s.ball_visible = false;
        }
        break;
      case Stage::kHeld: {
        robot_speed = std::min(1.0, robot_speed + 3.0 * testing::kTickS);
        s.own.move_tick({0.0, robot_speed}, 1.0);
        driven += robot_speed * testing::kTickS;
        s.ball.pos_m = s.own.dribbler_point();
        if (driven >= 0.5) {
          stage = Stage::kKicked;
          s.own.vel_mps = {};
          s.own.omega_radps = 0.0;
          s.ball_visible = true;
          s.ball.kick(Vec2{std::cos(s.own.theta_rad), std::sin(s.own.theta_rad)} * 2.0);
        }
        break;
      }
      case Stage::kKicked:
        s.own.move_tick({}, 0.0);
        s.ball.tick();
        break;
    }
  }
  EXPECT_GT(held_frames, 15);  // about 0.67 s
  EXPECT_GT(frames_since_kick, 20);
}

// A ball rolling, an own robot and two opponents driving, with every third frame dropped.
struct StreamErrors {
  double ball_m = 0.0;  // worst over the run after the first second
  double own_m = 0.0;
  double opponent_m = 0.0;
  TrackingDiagnostics diagnostics;
  std::vector<int> opponent_ids;
};

StreamErrors run_stream(bool drop_every_third) {
  Tracker tracker(TrackerConfig{}, kRate);
  NoisyCamera camera(33, "tracker-test/drops", 0.002, 0.01);
  Snapshot s;
  s.ball.pos_m = {-1.0, 0.6};
  s.ball.roll({1.2, -0.5});
  s.own.pos_m = {0.5, -0.5};
  StreamErrors e;
  std::vector<Snapshot> history;
  int frame = 0;
  for (std::int64_t tick = 0; tick < 240 * 3; ++tick) {
    const double t_s = kRate.seconds(tick);
    s.opponents = {{-0.8 + 0.5 * t_s, 0.0}, {0.8, 0.8 * std::sin(t_s)}};
    history.push_back(s);
    s.ball.tick();
    s.own.move_tick({0.6 * std::cos(t_s), 0.6 * std::sin(t_s)}, 0.5);
    const std::int64_t captured = tick - kLatencyTicks;
    if (captured < 0 || captured % kFrameTicks != 0) continue;
    if (drop_every_third && ++frame % 3 == 0) continue;
    tracker.update(capture(Time{captured}, history[static_cast<std::size_t>(captured)], camera));
    if (captured < 240) continue;
    const TrackedWorld w = tracker.belief(Time{tick});
    const Snapshot& now = history.back();
    e.ball_m = std::max(e.ball_m, (w.ball.pos_m - now.ball.pos_m).norm());
    e.own_m = std::max(e.own_m, (w.own.at(0).pos_m - now.own.pos_m).norm());
    for (const OpponentBelief& o : w.opponents) {
      double nearest = 1e9;
      for (const Vec2& p : now.opponents) nearest = std::min(nearest, (o.pos_m - p).norm());
      e.opponent_m = std::max(e.opponent_m, nearest);
    }
    e.diagnostics = w.diagnostics;
    e.opponent_ids.clear();
    for (const OpponentBelief& o : w.opponents) e.opponent_ids.push_back(o.track_id);
  }
  return e;
}

TEST(TrackerTest, DroppingEveryThirdFrameDegradesGracefully) {
  const StreamErrors all = run_stream(false);
  const StreamErrors dropped = run_stream(true);
  EXPECT_LT(all.ball_m, 0.006);
  EXPECT_LT(dropped.ball_m, 0.01);
  // Own robots without commands: their velocity noise (about 7 cm/s) times the 100 ms.
  EXPECT_LT(all.own_m, 0.03);
  EXPECT_LT(dropped.own_m, 0.04);
  EXPECT_LT(dropped.opponent_m, 0.03);
  EXPECT_EQ(dropped.diagnostics.ball_resets, 0);
  EXPECT_EQ(dropped.diagnostics.robot_resets, 0);
  EXPECT_EQ(dropped.opponent_ids, (std::vector<int>{0, 1}));
}

DetectionFrame ball_frame(std::int64_t tick, Vec2 ball) {
  DetectionFrame f;
  f.capture_time = Time{tick};
  f.balls.push_back({ball, 1.0});
  return f;
}

TEST(TrackerTest, LateRepeatedAndOutOfOrderFramesAreIgnored) {
  Tracker tracker(TrackerConfig{}, kRate);
  EXPECT_EQ(tracker.update(ball_frame(0, {0.0, 0.0})), UpdateStatus::kIncorporated);
  EXPECT_EQ(tracker.update(ball_frame(16, {0.02, 0.0})), UpdateStatus::kIncorporated);
  const TrackedWorld before = tracker.belief(Time{16});
  EXPECT_EQ(tracker.update(ball_frame(8, {0.01, 0.0})), UpdateStatus::kStale);  // one behind
  EXPECT_EQ(tracker.update(ball_frame(16, {0.5, 0.0})), UpdateStatus::kStale);  // repeated
  const TrackedWorld after = tracker.belief(Time{16});
  EXPECT_EQ(after.ball, before.ball);
  EXPECT_EQ(after.diagnostics.stale_frames, 2);
  EXPECT_EQ(after.diagnostics.frames, 2);
  EXPECT_EQ(after.last_capture, Time{16});
}

TEST(TrackerTest, NonFiniteAndUnusableDetectionsAreIgnoredAndCounted) {
  Tracker tracker(TrackerConfig{}, kRate);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  DetectionFrame f = ball_frame(0, {0.3, 0.3});
  f.balls.insert(f.balls.begin(), {{nan, 0.0}, 1.0});
  f.own.push_back({.id = 1, .pos_m = {0.0, 0.0}, .theta_rad = inf});
  f.own.push_back({.id = 2, .pos_m = {nan, 0.0}, .theta_rad = 0.0});
  f.own.push_back({.id = 99, .pos_m = {0.0, 0.0}, .theta_rad = 0.0});
  f.own.push_back({.id = std::nullopt, .pos_m = {0.0, 0.0}, .theta_rad = 0.0});
  f.own.push_back({.id = 3, .pos_m = {0.1, 0.0}, .theta_rad = 0.5});
  f.own.push_back({.id = 3, .pos_m = {0.9, 0.0}, .theta_rad = 0.5});
  sim::wire::RobotDetection bad_opponent;
  bad_opponent.pos_m = {0.0, inf};
  f.opponents.push_back(bad_opponent);
  tracker.update(f);
  const TrackedWorld w = tracker.belief(Time{0});
  EXPECT_EQ(w.diagnostics.nan_detections, 4);
  EXPECT_EQ(w.diagnostics.unknown_ids, 2);
  EXPECT_EQ(w.diagnostics.duplicate_ids, 1);
  EXPECT_EQ(w.ball.pos_m, (Vec2{0.3, 0.3}));  // the finite candidate
  ASSERT_EQ(w.own.size(), 1u);
  EXPECT_EQ(w.own[0].id, 3);
  EXPECT_EQ(w.own[0].pos_m, (Vec2{0.1, 0.0}));  // the first of the duplicates
  EXPECT_TRUE(w.opponents.empty());

  EXPECT_FALSE(tracker.record_command({.robot_id = 3, .vx_mps = nan}, Time{0}));
  EXPECT_FALSE(tracker.record_command({.robot_id = -1}, Time{0}));
  EXPECT_TRUE(tracker.record_command({.robot_id = 3, .vx_mps = 1.0}, Time{8}));
  EXPECT_FALSE(tracker.record_command({.robot_id = 3, .vx_mps = 1.0}, Time{4}));  // older
  EXPECT_EQ(tracker.diagnostics().rejected_commands, 3);
}

TEST(TrackerTest, AskingForBeliefsChangesNothingAndRunsAreIdentical) {
  Tracker asked(TrackerConfig{}, kRate);
  Tracker quiet(TrackerConfig{}, kRate);
  NoisyCamera camera(34, "tracker-test/pure", 0.002, 0.01);
  Snapshot s;
  s.ball.pos_m = {0.0, 0.0};
  s.ball.kick({2.0, 1.0});
  s.opponents = {{0.5, 0.5}};
  for (std::int64_t tick = 0; tick < 240; ++tick) {
    if (tick % kFrameTicks == 0) {
      const DetectionFrame f = capture(Time{tick}, s, camera);
      asked.update(f);
      quiet.update(f);
      asked.record_command({.robot_id = 0, .vx_mps = 0.5}, Time{tick});
      quiet.record_command({.robot_id = 0, .vx_mps = 0.5}, Time{tick});
      // Far ahead, behind, and at the frame.
      (void)asked.belief(Time{tick + 480});
      (void)asked.belief(Time{tick - 100});
      (void)asked.belief(Time{tick});
    }
    s.ball.tick();
    s.own.servo_tick({0.5, 0.0}, 0.0);
  }
  EXPECT_EQ(asked.belief(Time{250}), quiet.belief(Time{250}));
}

}  // namespace
}  // namespace stp::tracking
