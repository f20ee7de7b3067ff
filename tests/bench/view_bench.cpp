// The cost of `arena view` (arena/report/replay_page.h) on a full match log: 2 x 10 min, the
// CMDragons-style team against press, both acting with playbooks (beliefs, five robot reports
// with paths, plays), about 36 000 frame lines and 230 MB. The page is written into a stream
// that only counts its bytes, so the figure is the reading of the log (simdjson per line) and
// the writing of the page's columns, on one core.
//
// The log is played once at start-up on the detections path (some 20 s; the same bytes every
// time: seed 1), or read from STP_ARENA_VIEW_LOG when that names an existing log.
//
// Measured on the 2-core development machine (shared, loaded), on a pixels-path log of the same
// match (229 MB): 0.89 s of CPU per page of 25 MB (README, "Watch a match").
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <ostream>
#include <streambuf>

#include "arena/report/replay_page.h"
#include "arena/run/match.h"
#include "arena/run/scenario.h"

namespace {

// Counts what is written and keeps nothing.
class CountingBuffer : public std::streambuf {
 public:
  std::size_t bytes = 0;

 protected:
  std::streamsize xsputn(const char*, std::streamsize n) override {
    bytes += static_cast<std::size_t>(n);
    return n;
  }
  int_type overflow(int_type c) override {
    if (c != traits_type::eof()) ++bytes;
    return traits_type::not_eof(c);
  }
};

std::filesystem::path play_full_match() {
  const std::filesystem::path root = STP_ARENA_SOURCE_DIR;
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "stp_arena_view_bench";
  if (std::filesystem::exists(dir / "summary.json")) return dir / "log.jsonl";
  arena::MatchConfig config = arena::load_match_config(std::nullopt).value();
  config.perception.mode = arena::PerceptionMode::kDetections;
  arena::MatchSetup setup;
  setup.config = config;
  setup.yellow = arena::load_match_team(root / "playbooks/teams/cmdragons.json", config,
                                        sim::wire::TeamColour::kYellow)
                     .value();
  setup.blue = arena::load_match_team(root / "playbooks/teams/press.json", config,
                                      sim::wire::TeamColour::kBlue)
                   .value();
  std::cerr << "view_bench: playing a 2 x 600 s match into " << dir << " ...\n";
  const auto run = arena::run_scenario_to_dir(arena::match_scenario(setup, 1), 1, dir);
  if (!run.ok()) {
    std::cerr << run.error().what() << "\n";
    std::exit(1);
  }
  return dir / "log.jsonl";
}

const std::filesystem::path& full_match_log() {
  static const std::filesystem::path log = [] {
    const char* given = std::getenv("STP_ARENA_VIEW_LOG");
    if (given != nullptr && std::filesystem::exists(given)) return std::filesystem::path(given);
    return play_full_match();
  }();
  return log;
}

void BM_ViewFullMatch(benchmark::State& state) {
  const std::filesystem::path& log = full_match_log();
  std::size_t frames = 0, bytes = 0;
  for (auto _ : state) {
    CountingBuffer buffer;
    std::ostream out(&buffer);
    frames = arena::write_replay_page(log, out);
    bytes = buffer.bytes;
  }
  state.counters["frames"] = static_cast<double>(frames);
  state.counters["log_MB"] = static_cast<double>(std::filesystem::file_size(log)) / 1e6;
  state.counters["page_MB"] = static_cast<double>(bytes) / 1e6;
}

BENCHMARK(BM_ViewFullMatch)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
