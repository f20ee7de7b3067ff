// Rendering one 640 x 480 UYVY camera frame with noise (sim::Camera::render): ten robots spread
// over the field and a moving ball, the default realism settings. The camera and its cached
// background are built once, outside the timing, as in a match.
#include <benchmark/benchmark.h>

#include "bench_scenes.h"
#include "sim/camera.h"
#include "sim/world.h"

namespace {

void BM_CameraRender(benchmark::State& state) {
  const sim::WorldConfig config;
  sim::Camera camera(config.camera, config.field, config.robot, config.ball,
                     sim::wire::TeamColour::kYellow, sim::wire::RandomStream(1, "yellow/camera"));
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

void BM_CameraConstruct(benchmark::State& state) {
  const sim::WorldConfig config;
  for (auto _ : state) {
    sim::Camera camera(config.camera, config.field, config.robot, config.ball,
                       sim::wire::TeamColour::kBlue, sim::wire::RandomStream(2, "blue/camera"));
    benchmark::DoNotOptimize(camera.background().data());
  }
}
BENCHMARK(BM_CameraConstruct)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
