// One whole team cycle without vision: tracking of a delivered detection
// frame, the world model, and for each of five robots its tactic, skill state machine, ERRT
// navigation and motion control, to the five radio packets. Target: median under 300
// microseconds, p99 under 1 ms.
//
// The input is the tracking benchmark's deterministic 20-second stream (five own robots
// circling, five opponents driving figures of eight, a ball kicked every 1.5 s), fed to an
// acting team whose robots run a goalie, `shoot A`, a line defense, a point defense and a pass
// reception position: the tactics that plan most. Each iteration is one frame; the per-frame
// CPU times give the median and the 99th percentile (counters median_us and p99_us; Google
// Benchmark's own mean is over the same frames).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <ctime>
#include <memory>
#include <vector>

#include "stp/plays/language/tactic_line.h"
#include "stp/team.h"
#include "tests/stp/tracking/synthetic_stream.h"

namespace {

using sim::wire::DetectionFrame;
using sim::wire::Time;
using sim::wire::Vec2;
using namespace stp::tracking::testing;

struct StreamFrame {
  DetectionFrame frame;
  Time now;
};

std::vector<StreamFrame> make_stream() {
  constexpr int kFrames = 600;
  constexpr std::int64_t kVisionTicks = 12;
  NoisyCamera camera(2004, "team-cycle-bench", 0.002, 0.01);
  std::vector<TruthRobot> own(5);
  for (int i = 0; i < 5; ++i) own[static_cast<std::size_t>(i)].pos_m = {-1.0 + 0.5 * i, -0.5};
  TruthBall ball;
  std::vector<StreamFrame> stream;
  for (std::int64_t tick = 0; tick < kFrames * kFrameTicks; ++tick) {
    const double t_s = kRate.seconds(tick);
    if (tick % (45 * kFrameTicks) == 0)
      ball.kick((Vec2{0.3 * std::sin(t_s), 0.2} - ball.pos_m) * 1.5);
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
      f.now = Time{tick + kVisionTicks};
      stream.push_back(f);
    }
    ball.tick();
    for (int i = 0; i < 5; ++i)
      own[static_cast<std::size_t>(i)].servo_tick(
          {0.8 * std::cos(t_s + i), 0.8 * std::sin(t_s + i)}, 1.0 + 0.3 * i);
  }
  return stream;
}

stp::TeamConfig acting_config() {
  stp::TeamConfig c;
  c.acts = true;
  c.goalie_id = 0;
  const char* lines[] = {"shoot A", "defend_line {-1400 350} {-1400 -350} 300 600",
                         "defend_point {-1400 250} 0 700",
                         "position_for_pass {R {1000 0} {700 0} 500}"};
  for (int id = 1; id <= 4; ++id)
    c.tactics.push_back({id, *stp::plays::parse_tactic_line(lines[id - 1]).spec});
  return c;
}

std::unique_ptr<stp::Team> make_team() {
  auto team = std::make_unique<stp::Team>(acting_config(), sim::wire::TeamColour::kYellow,
                                          sim::wire::FieldGeometry{}, kRate,
                                          sim::wire::RandomStream(1, "yellow/decisions"));
  team->on_referee(sim::wire::RefereeCommand::kForceStart);
  return team;
}

// Per-frame CPU time of this thread: on a machine shared with other work, wall time per frame
// measures the scheduler as much as the team.
double thread_cpu_us() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e6 + static_cast<double>(ts.tv_nsec) * 1e-3;
}

void BM_TeamCycle(benchmark::State& state) {
  static const std::vector<StreamFrame> stream = make_stream();
  std::unique_ptr<stp::Team> team = make_team();
  std::vector<double> times_us;
  std::size_t next = 0;
  for (auto _ : state) {
    if (next == stream.size()) {
      state.PauseTiming();
      team = make_team();
      next = 0;
      state.ResumeTiming();
    }
    const double start = thread_cpu_us();
    benchmark::DoNotOptimize(team->on_frame(stream[next].frame, stream[next].now));
    times_us.push_back(thread_cpu_us() - start);
    ++next;
  }
  std::sort(times_us.begin(), times_us.end());
  if (!times_us.empty()) {
    state.counters["median_us"] = times_us[times_us.size() / 2];
    state.counters["p99_us"] = times_us[std::min(times_us.size() - 1, times_us.size() * 99 / 100)];
  }
}
BENCHMARK(BM_TeamCycle)->Unit(benchmark::kMicrosecond)->MinTime(3.0);

}  // namespace

BENCHMARK_MAIN();
