// The cost of `arena export-ssl` (arena/ssl/ssl_export.h) on a full match: CMDragons (yellow)
// against the wall style, 2 x 10 min on the pixels path, seed 1, both teams' vision exported
// (about 36 000 frame lines, 250 MB of log). The log is played once by the benchmark itself and
// kept in the temporary folder (stp_arena_ssl_bench/), or read from STP_ARENA_BENCH_LOG. Each
// iteration exports the whole log: to a plain file with the vision source and with the truth,
// and gzip-compressed. The counters say how many frame lines and records a second.
//
// Measured on the 2-core development machine, pinned to one core while other work loaded both
// (taskset -c 0, --benchmark_repetitions=3, median CPU time; wall time was twice that under the
// load): vision 1.04 s, truth 1.14 s, vision to .gz 1.42 s (target: under 2 s); the program's
// peak memory is 15 MB (/usr/bin/time), the same as for a 2-minute log.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "arena/report/match_folder.h"
#include "arena/ssl/ssl_export.h"

namespace {

std::filesystem::path full_match_log() {
  if (const char* given = std::getenv("STP_ARENA_BENCH_LOG")) return given;
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "stp_arena_ssl_bench";
  const std::filesystem::path log = dir / "log.jsonl";
  if (std::filesystem::exists(dir / "summary.json")) return log;
  std::cerr << "ssl_export_bench: playing a 2 x 10 min match into " << dir << " (once)\n";
  const std::filesystem::path teams =
      std::filesystem::path(STP_ARENA_SOURCE_DIR) / "playbooks/teams";
  auto config = arena::with_half_duration(arena::load_match_config(std::nullopt).value(), 600.0);
  arena::MatchSetup setup;
  setup.config = config.value();
  setup.yellow =
      arena::load_match_team(teams / "cmdragons.json", setup.config, sim::wire::TeamColour::kYellow)
          .value();
  setup.blue =
      arena::load_match_team(teams / "wall.json", setup.config, sim::wire::TeamColour::kBlue)
          .value();
  const auto summary = arena::run_match_to_dir(setup, 1, dir);
  if (!summary.ok()) std::cerr << summary.error().what() << "\n";
  return log;
}

void export_log(benchmark::State& state, arena::ssl::Source source, const char* out_name) {
  arena::ssl::ExportOptions options;
  options.log = full_match_log();
  options.out = std::filesystem::temp_directory_path() / out_name;
  options.source = source;
  arena::ssl::ExportCounts counts;
  for (auto _ : state) counts = arena::ssl::export_ssl(options);
  state.counters["frame_lines"] = static_cast<double>(counts.frame_lines);
  state.counters["records_per_s"] = benchmark::Counter(
      static_cast<double>(counts.records), benchmark::Counter::kIsIterationInvariantRate);
  std::filesystem::remove(options.out);
}

void BM_ExportSslVision(benchmark::State& state) {
  export_log(state, arena::ssl::Source::kVision, "stp_arena_ssl_bench_vision.log");
}
void BM_ExportSslTruth(benchmark::State& state) {
  export_log(state, arena::ssl::Source::kTruth, "stp_arena_ssl_bench_truth.log");
}
void BM_ExportSslVisionGzip(benchmark::State& state) {
  export_log(state, arena::ssl::Source::kVision, "stp_arena_ssl_bench_vision.log.gz");
}

BENCHMARK(BM_ExportSslVision)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_ExportSslTruth)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_ExportSslVisionGzip)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
