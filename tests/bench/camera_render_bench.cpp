// Rendering one 640 x 480 UYVY camera frame with noise (sim::Camera::render), default realism
// settings; the camera and its cached background are built once, outside the timing, as in a
// match. Issue 3's target is 4000 frames per second on one core.
//
// BM_CameraRender: bench::full_field(), one still picture of ten robots and a rolling ball.
// BM_CameraRenderMatchScene: what a match asks of the renderer: both teams' cameras in turn,
// each frame a new instant of ten robots driving and turning over the whole field (the goalies
// near the goal mouths, where the side of the body is most visible) and a ball rolling at up
// to 3 m/s, so no two frames share positions, headings or sub-pixel phases.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "bench_scenes.h"
#include "sim/camera.h"
#include "sim/world.h"

namespace {

using sim::wire::TeamColour;
using sim::wire::Vec2;

void BM_CameraRender(benchmark::State& state) {
  const sim::WorldConfig config;
  sim::Camera camera(config.camera, config.field, config.robot, config.ball, TeamColour::kYellow,
                     sim::wire::RandomStream(1, "yellow/camera"));
  const sim::WorldTruth truth = bench::full_field();
  sim::wire::CameraFrame frame;
  camera.render(truth, frame);  // builds the robot sprites
  for (auto _ : state) {
    camera.render(truth, frame);
    benchmark::DoNotOptimize(frame.uyvy.data());
  }
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_CameraRender)->Unit(benchmark::kMicrosecond);

// Frame k of a match-like sequence at 30 Hz: each robot drives an ellipse about its own home
// (goalies a narrow one in front of their goal) while turning, the ball a Lissajous path with
// its velocity the path's derivative.
sim::WorldTruth match_scene(int k) {
  constexpr double kPi = std::numbers::pi;
  const double t = k / 30.0;
  sim::WorldTruth truth;
  truth.now = sim::wire::Time{8 * k};
  for (TeamColour team : sim::wire::kBothTeams) {
    const double side = team == TeamColour::kYellow ? -1.0 : 1.0;
    for (int id = 0; id < 5; ++id) {
      const Vec2 home = id == 0
                            ? Vec2{side * 1.25, 0.0}
                            : Vec2{side * (0.2 + 0.22 * id), (id % 2 ? 0.55 : -0.55) - 0.1 * id};
      const double rx = id == 0 ? 0.03 : 0.3, ry = id == 0 ? 0.25 : 0.4;
      const double w = 0.6 + 0.13 * id + (side > 0 ? 0.05 : 0.0), phase = 1.7 * id + side;
      const Vec2 pos = home + Vec2{rx * std::cos(w * t + phase), ry * std::sin(w * t + phase)};
      const double heading = std::fmod(0.9 * w * t + phase, 2 * kPi) - kPi;
      truth.robots.push_back({team, id, pos, heading, {}, 0.0});
    }
  }
  const double a = 1.1, b = 0.85, wa = 1.3, wb = 1.9;
  truth.ball.pos_m = {a * std::sin(wa * t), b * std::sin(wb * t + 0.4)};
  truth.ball.vel_mps = {a * wa * std::cos(wa * t), b * wb * std::cos(wb * t + 0.4)};
  return truth;
}

// Both teams' cameras in turn over the frames of 20 s of play. With `cold`, the frames are
// rendered as in a match: between two captures of a camera the vision, the tracking and the
// planners of both teams run and push the camera's buffers (background, noise tile, gain,
// sprites: some 3 MB) out of the caches, so 16 MB of other data is read between frames,
// outside the timing.
void render_match_scenes(benchmark::State& state, bool cold) {
  const sim::WorldConfig config;
  sim::Camera yellow(config.camera, config.field, config.robot, config.ball, TeamColour::kYellow,
                     sim::wire::RandomStream(1, "yellow/camera"));
  sim::Camera blue(config.camera, config.field, config.robot, config.ball, TeamColour::kBlue,
                   sim::wire::RandomStream(1, "blue/camera"));
  constexpr int kFrames = 600;  // 20 s of play
  std::vector<sim::WorldTruth> scenes;
  for (int k = 0; k < kFrames; ++k) scenes.push_back(match_scene(k));
  sim::wire::CameraFrame frames[2];
  yellow.render(scenes[0], frames[0]);  // builds the robot sprites
  blue.render(scenes[0], frames[1]);
  std::vector<std::uint64_t> other(cold ? std::size_t{2} << 20 : 0, 1);
  std::uint64_t sum = 0;
  int k = 0;
  for (auto _ : state) {
    if (cold) {
      state.PauseTiming();
      for (std::size_t i = 0; i < other.size(); i += 8) sum += other[i]++;
      benchmark::DoNotOptimize(sum);
      state.ResumeTiming();
    }
    const sim::WorldTruth& truth = scenes[static_cast<size_t>(k / 2 % kFrames)];
    sim::Camera& camera = k % 2 == 0 ? yellow : blue;
    camera.render(truth, frames[k % 2]);
    benchmark::DoNotOptimize(frames[k % 2].uyvy.data());
    ++k;
  }
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_CameraRenderMatchScene(benchmark::State& state) {
  render_match_scenes(state, false);
}
BENCHMARK(BM_CameraRenderMatchScene)->Unit(benchmark::kMicrosecond);

void BM_CameraRenderMatchSceneColdCache(benchmark::State& state) {
  render_match_scenes(state, true);
}
BENCHMARK(BM_CameraRenderMatchSceneColdCache)->Unit(benchmark::kMicrosecond);

void BM_CameraConstruct(benchmark::State& state) {
  const sim::WorldConfig config;
  for (auto _ : state) {
    sim::Camera camera(config.camera, config.field, config.robot, config.ball, TeamColour::kBlue,
                       sim::wire::RandomStream(2, "blue/camera"));
    benchmark::DoNotOptimize(camera.background().data());
  }
}
BENCHMARK(BM_CameraConstruct)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
