// Opponent tracks without ids (stp/tracking/opponent_tracker.cpp): five robots crossing one
// another's paths keep their track ids through noise, drops and missed detections; tracks are
// confirmed after two frames, coast while unseen and are deleted after half a second.
#include "stp/tracking/opponent_tracker.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "tests/stp/tracking/synthetic_stream.h"

namespace stp::tracking {
namespace {

using sim::wire::Time;
using sim::wire::Vec2;
using testing::kFrameTicks;
using testing::kRate;
using testing::NoisyCamera;

// Five robots start on a circle of 1 m and drive through its centre, accelerating at 3 m/s^2
// to 1.5 m/s, each starting 0.4 m behind the one before, on paths 72 degrees apart: every
// path crosses every other at the centre, and robots pass within a quarter of a metre of each
// other.
Vec2 crossing_position(int robot, double t_s) {
  constexpr double kRadius = 1.0, kSpeed = 1.5, kAccel = 3.0, kSpacing = 0.4, kStart = 0.3;
  const double angle = 2.0 * std::numbers::pi * robot / 5.0;
  const Vec2 from = Vec2{std::cos(angle), std::sin(angle)} * kRadius;
  const double tau = std::max(0.0, t_s - kStart - robot * kSpacing / kSpeed);
  const double ramp_s = kSpeed / kAccel;
  const double travelled = tau < ramp_s ? 0.5 * kAccel * tau * tau
                                        : 0.5 * kAccel * ramp_s * ramp_s + kSpeed * (tau - ramp_s);
  return from - from * (travelled / kRadius);
}

TEST(OpponentTrackerTest, FiveOpponentsCrossingPathsKeepTheirTrackIds) {
  OpponentTracker tracker(OpponentTrackerConfig{}, kRate);
  TrackingDiagnostics diagnostics;
  NoisyCamera camera(21, "opponent-tracker-test/crossing", 0.003);
  sim::wire::RandomStream drops(21, "opponent-tracker-test/drops");
  std::array<int, 5> id_of{};
  bool mapped = false;
  int mapped_at = 0;
  double min_separation = 1e9;
  int frames_seen = 0;
  constexpr std::int64_t kEndTick = 624;  // 2.6 s
  for (std::int64_t tick = 0; tick < kEndTick; tick += kFrameTicks) {
    const double t_s = kRate.seconds(tick);
    std::array<Vec2, 5> truth;
    for (int r = 0; r < 5; ++r) truth[static_cast<std::size_t>(r)] = crossing_position(r, t_s);
    for (int a = 0; a < 5; ++a) {
      for (int b = a + 1; b < 5; ++b) {
        min_separation = std::min(
            min_separation,
            (truth[static_cast<std::size_t>(a)] - truth[static_cast<std::size_t>(b)]).norm());
      }
    }
    if (tick > 0 && drops.bernoulli(0.1)) continue;  // a dropped frame
    // Vision lists the robots in no particular order and misses one now and then.
    std::vector<Vec2> detections;
    for (const Vec2& p : truth) {
      if (tick == 0 || !drops.bernoulli(0.05)) detections.push_back(camera.noisy(p));
    }
    for (std::size_t i = detections.size(); i > 1; --i) {
      std::swap(detections[i - 1], detections[drops.below(i)]);
    }
    tracker.update(Time{tick}, detections, diagnostics);
    const OpponentBeliefs beliefs = tracker.beliefs(Time{tick});
    ++frames_seen;
    // The ids are taken once all five tracks are confirmed (a tentative track that misses its
    // second frame starts again), and must never change afterwards.
    if (!mapped && beliefs.count < 5) continue;
    ASSERT_EQ(beliefs.count, 5) << t_s;
    for (int r = 0; r < 5; ++r) {
      const Vec2 p = truth[static_cast<std::size_t>(r)];
      const OpponentBelief* nearest = &beliefs.items[0];
      for (const OpponentBelief& b : beliefs.view()) {
        if ((b.pos_m - p).norm() < (nearest->pos_m - p).norm()) nearest = &b;
      }
      EXPECT_LT((nearest->pos_m - p).norm(), 0.03) << t_s;
      if (!mapped) {
        id_of[static_cast<std::size_t>(r)] = nearest->track_id;
      } else {
        EXPECT_EQ(nearest->track_id, id_of[static_cast<std::size_t>(r)])
            << "robot " << r << " at " << t_s;
      }
    }
    if (!mapped) mapped_at = frames_seen;
    mapped = true;
  }
  EXPECT_TRUE(mapped);
  EXPECT_LE(mapped_at, 6);
  EXPECT_GT(min_separation, 0.2);  // the scenario is physical: robots are 0.18 m wide
  EXPECT_LT(min_separation, 0.3);  // and they do come close
  EXPECT_EQ(diagnostics.opponent_tracks_deleted, 0);
}

TEST(OpponentTrackerTest, TracksAreReportedAfterTwoFramesAndASingleBlobNever) {
  OpponentTracker tracker(OpponentTrackerConfig{}, kRate);
  TrackingDiagnostics diagnostics;
  const std::vector<Vec2> one{{0.5, 0.5}};
  const std::vector<Vec2> two{{0.5, 0.5}, {-0.7, 0.1}};
  tracker.update(Time{0}, two, diagnostics);
  EXPECT_EQ(tracker.beliefs(Time{0}).count, 0);
  tracker.update(Time{8}, one, diagnostics);  // the second one was a blob of one frame
  const OpponentBeliefs b = tracker.beliefs(Time{8});
  ASSERT_EQ(b.count, 1);
  EXPECT_EQ(b.items[0].track_id, 0);
  EXPECT_TRUE(b.items[0].seen);
  for (std::int64_t t = 16; t < 80; t += 8) tracker.update(Time{t}, one, diagnostics);
  EXPECT_EQ(tracker.beliefs(Time{80}).count, 1);
  EXPECT_EQ(diagnostics.opponent_tracks_created, 1);
}

TEST(OpponentTrackerTest, UnseenTrackCoastsThenIsDeletedAndItsIdIsNotReused) {
  OpponentTracker tracker(OpponentTrackerConfig{}, kRate);
  TrackingDiagnostics diagnostics;
  // Driving at 1 m/s along x.
  std::int64_t t = 0;
  for (; t <= 240; t += 8) {
    const std::vector<Vec2> d{{kRate.seconds(t) * 1.0, 0.0}};
    tracker.update(Time{t}, d, diagnostics);
  }
  // Unseen (under another robot, say): it coasts on its velocity.
  tracker.update(Time{t}, {}, diagnostics);
  OpponentBeliefs b = tracker.beliefs(Time{t + 24});
  ASSERT_EQ(b.count, 1);
  EXPECT_FALSE(b.items[0].seen);
  EXPECT_NEAR(b.items[0].pos_m.x, kRate.seconds(t + 24), 0.01);
  EXPECT_NEAR(b.items[0].vel_mps.x, 1.0, 0.05);
  // Gone for more than half a second: deleted.
  for (std::int64_t k = 0; k < 16; ++k) tracker.update(Time{t += 8}, {}, diagnostics);
  EXPECT_EQ(tracker.beliefs(Time{t}).count, 0);
  EXPECT_EQ(diagnostics.opponent_tracks_deleted, 1);
  // A robot seen again gets a new id.
  const std::vector<Vec2> d{{0.0, 0.0}};
  tracker.update(Time{t += 8}, d, diagnostics);
  tracker.update(Time{t += 8}, d, diagnostics);
  b = tracker.beliefs(Time{t});
  ASSERT_EQ(b.count, 1);
  EXPECT_EQ(b.items[0].track_id, 1);
}

}  // namespace
}  // namespace stp::tracking
