// Camera calibration (stp/vision/calibration.cpp) from one rendered empty-field frame at
// default noise, from the rough guess a team types in at setup: the time one team spends on
// it before a match. The frame is rendered once; every iteration calibrates the same pixels.
#include <benchmark/benchmark.h>

#include "sim/camera.h"
#include "sim/world.h"
#include "stp/vision/calibration.h"

namespace {

void BM_CalibrateFromEmptyField(benchmark::State& state) {
  const sim::WorldConfig config;
  const auto team =
      state.range(0) == 0 ? sim::wire::TeamColour::kYellow : sim::wire::TeamColour::kBlue;
  sim::Camera cam(config.camera, config.field, config.robot, config.ball, team,
                  sim::wire::RandomStream(1, "yellow/camera"));
  sim::WorldTruth empty;
  empty.ball.pos_m = {1.52, 0.28};  // in the goal, away from every calibration feature
  sim::wire::CameraFrame frame;
  cam.render(empty, frame);
  const sim::wire::CameraModel guess = stp::vision::initial_guess(3.5, 570.0);
  stp::vision::CalibrationResult result;
  for (auto _ : state) {
    result = stp::vision::calibrate_camera(frame, config.field, guess);
    benchmark::DoNotOptimize(result);
  }
  state.counters["rms_px"] = result.rms_px;
  state.counters["samples"] = result.inliers;
  state.counters["height_error_mm"] = (result.model.position_m.z - cam.model().position_m.z) * 1e3;
  if (!result.ok()) state.SkipWithError(result.message.c_str());
}
BENCHMARK(BM_CalibrateFromEmptyField)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
