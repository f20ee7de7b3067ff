// One frame of the tracking module (stp/tracking/tracker.cpp) for all eleven objects of the
// paper (section 2.2.1): the ball, five own robots and five opponents. Target: update +
// belief under 20 microseconds.
//
// The inputs are a deterministic 20-second stream (synthetic_stream.h: the simulator's ball
// and servo kinematics, seeded camera noise): own robots circle under recorded commands,
// opponents drive figures of eight, the ball is kicked every 1.5 s and rolls. Building the
// stream is not timed; the tracker is rebuilt, untimed, when the stream starts again.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "stp/tracking/tracker.h"
#include "tests/stp/tracking/synthetic_stream.h"

namespace {

using sim::wire::DetectionFrame;
using sim::wire::RadioPacket;
using sim::wire::Time;
using sim::wire::Vec2;
using stp::tracking::Tracker;
using stp::tracking::TrackerConfig;
using namespace stp::tracking::testing;

struct StreamFrame {
  DetectionFrame frame;
  std::vector<RadioPacket> commands;  // sent when the frame is processed
  Time now;                           // delivery: capture + 50 ms of vision latency
};

std::vector<StreamFrame> make_stream() {
  constexpr int kFrames = 600;
  constexpr std::int64_t kVisionTicks = 12;
  NoisyCamera camera(2004, "tracking-bench", 0.002, 0.01);
  std::vector<TruthRobot> own(5);
  std::vector<RadioPacket> command(5);
  for (int i = 0; i < 5; ++i) {
    own[static_cast<std::size_t>(i)].pos_m = {-1.0 + 0.5 * i, -0.5};
    command[static_cast<std::size_t>(i)] = {
        .robot_id = i, .vx_mps = 0.8, .omega_radps = 1.0 + 0.3 * i};
  }
  TruthBall ball;
  std::vector<StreamFrame> stream;
  for (std::int64_t tick = 0; tick < kFrames * kFrameTicks; ++tick) {
    const double t_s = kRate.seconds(tick);
    if (tick % (45 * kFrameTicks) == 0) {
      // Kick it back toward the centre, a little to one side.
      ball.kick((Vec2{0.3 * std::sin(t_s), 0.2} - ball.pos_m) * 1.5);
    }
    if (tick % kFrameTicks == 0) {
      StreamFrame f;
      f.frame.capture_time = Time{tick};
      f.frame.sequence = tick / kFrameTicks;
      f.frame.balls.push_back(camera.ball(ball.pos_m));
      for (int i = 0; i < 5; ++i)
        f.frame.own.push_back(camera.own(i, own[static_cast<std::size_t>(i)]));
      for (int i = 0; i < 5; ++i) {
        const double phase = t_s * 0.7 + i * 1.3;
        f.frame.opponents.push_back(
            camera.opponent({0.9 * std::sin(phase), 0.2 * i - 0.4 + 0.3 * std::sin(2 * phase)}));
      }
      f.commands = command;
      f.now = Time{tick + kVisionTicks};
      stream.push_back(f);
    }
    ball.tick();
    for (int i = 0; i < 5; ++i) {
      const RadioPacket& c = command[static_cast<std::size_t>(i)];
      own[static_cast<std::size_t>(i)].servo_tick({c.vx_mps, c.vy_mps}, c.omega_radps);
    }
  }
  return stream;
}

const std::vector<StreamFrame>& stream() {
  static const std::vector<StreamFrame> s = make_stream();
  return s;
}

// The team's per-frame work in tracking: incorporate the frame, then predict to now.
void run(benchmark::State& state, bool with_commands, bool with_belief, bool with_update) {
  const std::vector<StreamFrame>& frames = stream();
  Tracker tracker(TrackerConfig{}, kRate);
  std::size_t i = 0;
  // Warm up with a first pass so the timed frames see tracked objects.
  for (; i < 30; ++i) tracker.update(frames[i].frame);
  for (auto _ : state) {
    if (i == frames.size()) {
      state.PauseTiming();
      tracker = Tracker(TrackerConfig{}, kRate);
      for (i = 0; i < 30; ++i) tracker.update(frames[i].frame);
      state.ResumeTiming();
    }
    const StreamFrame& f = frames[i++];
    if (with_update) tracker.update(f.frame);
    if (with_belief) benchmark::DoNotOptimize(tracker.belief(f.now));
    if (with_commands) {
      for (const RadioPacket& p : f.commands) tracker.record_command(p, f.now);
    }
  }
  state.counters["objects"] = 11;
}

void BM_TrackerUpdateAndBelief(benchmark::State& state) {
  run(state, true, true, true);
}
void BM_TrackerUpdateAndBeliefWithoutCommands(benchmark::State& state) {
  run(state, false, true, true);
}
void BM_TrackerUpdateOnly(benchmark::State& state) {
  run(state, true, false, true);
}

BENCHMARK(BM_TrackerUpdateAndBelief);
BENCHMARK(BM_TrackerUpdateAndBeliefWithoutCommands);
BENCHMARK(BM_TrackerUpdateOnly);

}  // namespace

BENCHMARK_MAIN();
