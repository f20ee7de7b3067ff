// The whole vision chain of a team on one rendered 640 x 480 frame (stp::vision::Vision::
// process): colour table, runs, regions, ball and robot finders and pattern matching, with ten
// robots and the ball on the field, as in a match.
#include <benchmark/benchmark.h>

#include "bench_scenes.h"
#include "sim/camera.h"
#include "sim/world.h"
#include "stp/vision/vision.h"

namespace {

void BM_VisionProcess(benchmark::State& state) {
  const sim::WorldConfig config;
  const auto team = sim::wire::TeamColour::kYellow;
  sim::Camera camera(config.camera, config.field, config.robot, config.ball, team,
                     sim::wire::RandomStream(1, "yellow/camera"));
  sim::wire::CameraFrame frame;
  camera.render(bench::full_field(), frame);
  stp::vision::Vision vision(stp::vision::VisionConfig{}, team, camera.model());
  std::size_t found = 0;
  for (auto _ : state) {
    const auto d = vision.process(frame);
    found += d.own.size() + d.opponents.size() + d.balls.size();
  }
  state.counters["objects_per_frame"] =
      benchmark::Counter(static_cast<double>(found), benchmark::Counter::kAvgIterations);
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_VisionProcess)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
