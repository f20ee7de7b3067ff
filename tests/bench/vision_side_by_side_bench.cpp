// The project's CMVision low level (stp::vision::Segmenter: threshold fused with run-length
// encoding, SIMD skips over uniform stretches, union-find regions) against a plain reference
// implementation of the classic CMVision chain written in the project
// (tests/stp/vision/reference_cmvision.h: a threshold pass into a full class image, run-length
// encoding, union-find, region extraction) on the same frame rendered by the simulator's camera
// (bench::full_field(), the camera benchmark's scene), with the same colour table. The two find
// the same regions (tests/stp/vision/reference_cmvision_test.cpp).
//
// The figure to quote is the ratio, which does not rest on one machine: BM_SideBySide times the
// two chains alternately on the same frame, so that a loaded machine slows both alike, and
// reports project_us, reference_us and speedup = reference_us / project_us (medians over its
// iterations). BM_ProjectLowLevel and BM_ReferenceCmvision time each alone.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <ctime>
#include <vector>

#include "bench_scenes.h"
#include "sim/camera.h"
#include "sim/world.h"
#include "stp/vision/colour_thresholds.h"
#include "stp/vision/regions.h"
#include "tests/stp/vision/reference_cmvision.h"

namespace {

using stp::vision::ColourTable;
using stp::vision::Segmenter;
using stp::vision::testing::ReferenceCmvision;

sim::wire::CameraFrame rendered_frame() {
  const sim::WorldConfig config;
  sim::Camera camera(config.camera, config.field, config.robot, config.ball,
                     sim::wire::TeamColour::kYellow, sim::wire::RandomStream(1, "yellow/camera"));
  sim::wire::CameraFrame frame;
  camera.render(bench::full_field(), frame);
  return frame;
}

double cpu_us() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e6 + static_cast<double>(t.tv_nsec) * 1e-3;
}

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

void BM_ProjectLowLevel(benchmark::State& state) {
  const sim::wire::CameraFrame frame = rendered_frame();
  const ColourTable table(stp::vision::default_colour_thresholds());
  Segmenter segmenter;
  for (auto _ : state) {
    benchmark::DoNotOptimize(segmenter.segment(table, frame));
    benchmark::DoNotOptimize(segmenter.regions().all().data());
  }
  state.counters["regions"] = static_cast<double>(segmenter.regions().all().size());
}
BENCHMARK(BM_ProjectLowLevel)->Unit(benchmark::kMicrosecond);

void BM_ReferenceCmvision(benchmark::State& state) {
  const sim::wire::CameraFrame frame = rendered_frame();
  const ColourTable table(stp::vision::default_colour_thresholds());
  ReferenceCmvision reference;
  std::size_t regions = 0;
  for (auto _ : state) {
    regions = reference.segment(table, frame).size();
    benchmark::DoNotOptimize(regions);
  }
  state.counters["regions"] = static_cast<double>(regions);
}
BENCHMARK(BM_ReferenceCmvision)->Unit(benchmark::kMicrosecond);

void BM_SideBySide(benchmark::State& state) {
  const sim::wire::CameraFrame frame = rendered_frame();
  const ColourTable table(stp::vision::default_colour_thresholds());
  Segmenter segmenter;
  ReferenceCmvision reference;
  std::vector<double> project_us, reference_us;
  for (auto _ : state) {
    const double t0 = cpu_us();
    benchmark::DoNotOptimize(segmenter.segment(table, frame));
    const double t1 = cpu_us();
    benchmark::DoNotOptimize(reference.segment(table, frame).data());
    const double t2 = cpu_us();
    project_us.push_back(t1 - t0);
    reference_us.push_back(t2 - t1);
  }
  const double p = median(project_us), r = median(reference_us);
  state.counters["project_us"] = p;
  state.counters["reference_us"] = r;
  state.counters["speedup"] = r / p;
}
BENCHMARK(BM_SideBySide)->Unit(benchmark::kMicrosecond)->MinTime(1.0);

}  // namespace

BENCHMARK_MAIN();
