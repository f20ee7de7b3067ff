// The own-robot filter (stp/tracking/own_robot_filter.cpp): headings across +-pi, the servo
// model on recorded commands through the latency, a held robot's translation and rotation
// judged apart, the watchdog, and resets.
#include "stp/tracking/own_robot_filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/stp/tracking/synthetic_stream.h"

namespace stp::tracking {
namespace {

using sim::wire::RadioPacket;
using sim::wire::Time;
using sim::wire::Vec2;
using testing::kFrameTicks;
using testing::kRate;
using testing::NoisyCamera;
using testing::TruthRobot;
using testing::wrap;

PoseMeasurement measure(NoisyCamera& camera, const TruthRobot& r) {
  const sim::wire::RobotDetection d = camera.own(0, r);
  return {d.pos_m, *d.theta_rad};
}

TEST(OwnRobotFilterTest, HeadingWrapsAcrossPiWithoutGlitches) {
  const OwnRobotFilterConfig config;
  // The truth drives 6 m and knows no walls: the filter gets an open field, or its walls (the
  // 2004 field's, its default) would stop a prediction the truth drives through.
  OwnRobotFilter filter(config, kRate, testing::kOpenField);
  TrackingDiagnostics diagnostics;
  NoisyCamera camera(11, "own-robot-test/wrap", 0.002, 0.01);
  // Spinning at 3 rad/s while driving for 20 s: the heading passes +-pi ten times, with the
  // noisy measurement and the prediction on either side of it now and then.
  TruthRobot truth;
  truth.theta_rad = 2.5;
  Time t{0};
  double last_theta = 0.0;
  for (int frame = 0; frame < 600; ++frame) {
    filter.update(t, measure(camera, truth), diagnostics);
    const OwnRobotBelief b = filter.belief(0, t);
    EXPECT_GT(b.theta_rad, -std::numbers::pi);
    EXPECT_LE(b.theta_rad, std::numbers::pi);
    if (frame >= 10) {
      // Measured with 0.01 rad of noise: worst 0.02 rad and 0.32 rad/s over the 20 s.
      EXPECT_LT(std::abs(wrap(b.theta_rad - truth.theta_rad)), 0.04) << frame;
      EXPECT_NEAR(b.omega_radps, 3.0, 0.45) << frame;
      // Frame to frame the heading moves by omega * dt, never by a turn.
      EXPECT_NEAR(wrap(b.theta_rad - last_theta), 0.1, 0.035) << frame;
    }
    last_theta = b.theta_rad;
    for (int k = 0; k < kFrameTicks; ++k) truth.move_tick({0.3, 0.0}, 3.0);
    t = t + kFrameTicks;
  }
  EXPECT_EQ(diagnostics.robot_outliers, 0);
}

TEST(OwnRobotFilterTest, HeadingOscillatingAroundPiIsTrackedBothWays) {
  OwnRobotFilter filter(OwnRobotFilterConfig{}, kRate);
  TrackingDiagnostics diagnostics;
  NoisyCamera camera(12, "own-robot-test/oscillate", 0.002, 0.01);
  TruthRobot truth;
  Time t{0};
  for (int frame = 0; frame < 120; ++frame) {
    const double s = frame / 30.0;
    truth.theta_rad = std::numbers::pi + 0.3 * std::sin(2.0 * s);
    filter.update(t, measure(camera, truth), diagnostics);
    if (frame >= 10) {
      EXPECT_LT(std::abs(wrap(filter.belief(0, t).theta_rad - truth.theta_rad)), 0.03) << frame;
    }
    t = t + kFrameTicks;
  }
  EXPECT_EQ(diagnostics.robot_outliers, 0);
}

// The robot is driven by the simulator's servo on commands sent every frame; the frames are
// 100 ms old when the belief is asked for. With the commands recorded, the prediction runs the
// servo through the latency; without them it can only extrapolate the velocity.
TEST(OwnRobotFilterTest, RecordedCommandsCarryThePredictionThroughTheLatency) {
  const OwnRobotFilterConfig config;
  // The truth drives 3 m through where the 2004 field's walls would be: an open field.
  OwnRobotFilter informed(config, kRate, testing::kOpenField);
  OwnRobotFilter blind(config, kRate, testing::kOpenField);
  TrackingDiagnostics diagnostics;
  NoisyCamera camera(13, "own-robot-test/commands", 0.002, 0.01);
  const std::int64_t radio_ticks = kRate.ticks(config.radio_latency_s);
  const std::int64_t latency_ticks = 24;  // capture to now: 100 ms

  TruthRobot truth;
  std::vector<TruthRobot> history;  // truth at every tick
  std::vector<RadioPacket> sent;    // the command sent at every tick (one per frame)
  RadioPacket current;
  double worst_informed = 0.0, worst_blind = 0.0, sum_informed = 0.0, sum_blind = 0.0;
  int compared = 0, disturbed_frames = 0;
  for (std::int64_t tick = 0; tick < 240 * 4; ++tick) {
    if (tick % kFrameTicks == 0) {
      // A new command each frame: start, swerve, turn, brake.
      const double s = kRate.seconds(tick);
      current = {.robot_id = 0,
                 .vx_mps = s < 0.5 ? 0.0 : (s < 2.5 ? 1.5 : 0.0),
                 .vy_mps = s > 1.2 && s < 1.8 ? 0.8 : 0.0,
                 .omega_radps = s > 2.0 && s < 3.0 ? 2.0 : 0.0};
      informed.record_command(current, Time{tick});
    }
    sent.push_back(current);
    history.push_back(truth);
    // The robot acts on what was sent radio_ticks ago.
    const RadioPacket& acting =
        tick >= radio_ticks ? sent[static_cast<std::size_t>(tick - radio_ticks)] : RadioPacket{};
    truth.servo_tick({acting.vx_mps, acting.vy_mps}, acting.omega_radps);

    const std::int64_t capture = tick + 1 - latency_ticks;  // `now` is tick + 1
    if (capture < 0 || capture % kFrameTicks != 0) continue;
    const TruthRobot& then = history[static_cast<std::size_t>(capture)];
    const PoseMeasurement z = measure(camera, then);
    informed.update(Time{capture}, z, diagnostics);
    blind.update(Time{capture}, z, diagnostics);
    if (informed.disturbed()) ++disturbed_frames;
    if (capture < 240) continue;  // after the first second
    const Time now{tick + 1};
    const double e_informed = (informed.belief(0, now).pos_m - truth.pos_m).norm();
    const double e_blind = (blind.belief(0, now).pos_m - truth.pos_m).norm();
    worst_informed = std::max(worst_informed, e_informed);
    worst_blind = std::max(worst_blind, e_blind);
    sum_informed += e_informed;
    sum_blind += e_blind;
    ++compared;
  }
  ASSERT_GT(compared, 60);
  // The robot does what it was told, only later: the commanded model is never judged worse.
  EXPECT_EQ(disturbed_frames, 0);
  // Informed: about 3 mm on average, 9 mm at worst (velocity noise times 100 ms);
  // blind: 16 mm on average, 4 cm at worst, where the command changed.
  EXPECT_LT(sum_informed / compared, 0.004);
  EXPECT_LT(worst_informed, 0.012);
  EXPECT_LT(sum_informed, 0.33 * sum_blind);
  EXPECT_GT(worst_blind, 0.03);
}

TEST(OwnRobotFilterTest, HeldRobotIsPushedButStillTurnsByItsCommandsThroughTheLatency) {
  const OwnRobotFilterConfig config;
  // Held by something the filter does not know (a robot pressing back, in the open field):
  // told to drive on at 0.6 m/s it stays where it is, but it turns as told, left and right.
  OwnRobotFilter filter(config, kRate, testing::kOpenField);
  TrackingDiagnostics diagnostics;
  NoisyCamera camera(17, "own-robot-test/held", 0.002, 0.01);
  const std::int64_t radio_ticks = kRate.ticks(config.radio_latency_s);
  const std::int64_t latency_ticks = 24;  // capture to now: 100 ms
  TruthRobot truth;
  std::vector<TruthRobot> history;
  std::vector<RadioPacket> sent;
  RadioPacket current;
  int compared = 0, pushed = 0, spun = 0;
  double sum2 = 0.0, pos2 = 0.0;
  for (std::int64_t tick = 0; tick < 240 * 3; ++tick) {
    if (tick % kFrameTicks == 0) {
      const double s = kRate.seconds(tick);
      const double turn = std::fmod(s, 0.4) < 0.2 ? 3.0 : -3.0;
      current = {.robot_id = 0, .vx_mps = 0.6, .omega_radps = s < 0.5 ? 0.0 : turn};
      filter.record_command(current, Time{tick});
    }
    sent.push_back(current);
    history.push_back(truth);
    const RadioPacket& acting =
        tick >= radio_ticks ? sent[static_cast<std::size_t>(tick - radio_ticks)] : RadioPacket{};
    truth.servo_tick({acting.vx_mps, acting.vy_mps}, acting.omega_radps);
    truth.pos_m = {};  // held
    truth.vel_mps = {};

    const std::int64_t capture = tick + 1 - latency_ticks;
    if (capture < 0 || capture % kFrameTicks != 0) continue;
    filter.update(Time{capture}, measure(camera, history[static_cast<std::size_t>(capture)]),
                  diagnostics);
    if (capture < 240) continue;  // after the first second
    if (filter.pushed()) ++pushed;
    if (filter.spun()) ++spun;
    const OwnRobotBelief b = filter.belief(0, Time{tick + 1});
    const double e = wrap(b.theta_rad - truth.theta_rad);
    sum2 += e * e;
    ++compared;
    pos2 += (b.pos_m - truth.pos_m).squared_norm();
  }
  ASSERT_GT(compared, 40);
  // Its translation is judged disturbed, its rotation never: the heading is predicted through
  // the latency by the turn commands in flight, 0.8 degrees RMS. By the observed turn rate
  // alone (the whole pose switched to the free model, as before the channels were judged
  // apart) it is 17 degrees RMS, off at each reversal.
  EXPECT_GT(pushed, compared * 9 / 10);
  EXPECT_EQ(spun, 0);
  EXPECT_LT(std::sqrt(sum2 / compared), 0.035);
  // Its place is the measurements' and the observed velocity's (8 mm RMS here at 100 ms with
  // the camera's 2 mm noise), not the commanded 60 mm further on.
  EXPECT_LT(std::sqrt(pos2 / compared), 0.01);
}

TEST(OwnRobotFilterTest, WatchdogStopsThePredictionAfterTheLastCommand) {
  const OwnRobotFilterConfig config;
  OwnRobotFilter filter(config, kRate);
  TrackingDiagnostics diagnostics;
  // Seen at rest at the origin; then told once to drive at 1 m/s, and never again.
  filter.update(Time{0}, PoseMeasurement{{0.0, 0.0}, 0.0}, diagnostics);
  filter.record_command({.robot_id = 0, .vx_mps = 1.0}, Time{0});
  // The servo would reach 1 m/s after 1/3 s, but the watchdog stops it first: from tick 4
  // (radio latency) the command is in force for 25 ticks (watchdog 0.1 s = 24 ticks, then
  // expired), the robot gaining 12.5 mm/s a tick; then it brakes as many ticks.
  const OwnRobotBelief b = filter.belief(0, Time{240});
  EXPECT_EQ(b.vel_mps, Vec2{});
  const double accelerating = 0.0125 * (25 * 26 / 2) / 240.0;
  const double braking = 0.0125 * (24 * 25 / 2) / 240.0;
  EXPECT_NEAR(b.pos_m.x, accelerating + braking, 1e-9);
}

TEST(OwnRobotFilterTest, OneWrongIdentificationIsIgnoredAndAMovedRobotResets) {
  OwnRobotFilter filter(OwnRobotFilterConfig{}, kRate);
  TrackingDiagnostics diagnostics;
  Time t{0};
  for (int i = 0; i < 10; ++i) {
    filter.update(t, PoseMeasurement{{0.5, 0.5}, 1.0}, diagnostics);
    t = t + kFrameTicks;
  }
  filter.update(t, PoseMeasurement{{-0.5, 0.2}, 0.0}, diagnostics);  // another robot's pattern
  EXPECT_NEAR(filter.belief(0, t).pos_m.x, 0.5, 1e-6);
  EXPECT_FALSE(filter.belief(0, t).seen);
  t = t + kFrameTicks;
  filter.update(t, PoseMeasurement{{0.5, 0.5}, 1.0}, diagnostics);
  EXPECT_TRUE(filter.belief(0, t).seen);
  // Placed elsewhere by hand: two frames in a row far away reset the filter.
  for (int i = 0; i < 2; ++i) {
    t = t + kFrameTicks;
    filter.update(t, PoseMeasurement{{-1.0, 0.0}, -2.0}, diagnostics);
  }
  EXPECT_NEAR(filter.belief(0, t).pos_m.x, -1.0, 1e-9);
  EXPECT_NEAR(filter.belief(0, t).theta_rad, -2.0, 1e-9);
  EXPECT_EQ(diagnostics.robot_outliers, 3);
  EXPECT_EQ(diagnostics.robot_resets, 1);
}

TEST(OwnRobotFilterTest, UnseenRobotCoastsThenIsForgotten) {
  const OwnRobotFilterConfig config;
  OwnRobotFilter filter(config, kRate);
  TrackingDiagnostics diagnostics;
  Time t{0};
  filter.update(t, PoseMeasurement{{0.0, 0.0}, 0.0}, diagnostics);
  for (int i = 0; i < 40; ++i) {
    t = t + kFrameTicks;
    filter.update(t, std::nullopt, diagnostics);
    if (i == 0) {
      EXPECT_TRUE(filter.valid());
    }
  }
  EXPECT_FALSE(filter.valid());  // 1.3 s > lost_s
}

}  // namespace
}  // namespace stp::tracking
