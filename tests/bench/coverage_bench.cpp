// The cost of `arena coverage` on the shipped CMDragons playbook (arena/batch/playbook_coverage.h):
// every play's APPLICABLE over the whole grid of game states (10 referee situations x 3 ball
// owners x 0-5 opponents in our half x 28 x 23 ball cells of 0.1 m: 109480 possible states, each
// settled over 15 frames of predicate updates). Target: under 5 s on one core.
//
// Measured on the 2-core development machine (3 repetitions, beside other builds): 240 ms CPU,
// 362 ms wall, median.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "arena/batch/playbook_coverage.h"
#include "stp/plays/playbook.h"

namespace {

void BM_CoverageOfTheShippedPlaybook(benchmark::State& state) {
  const stp::plays::PlaybookParse p = stp::plays::load_playbook(
      std::filesystem::path(STP_ARENA_SOURCE_DIR) / "playbooks/cmdragons/cmdragons.playbook");
  if (!p.playbook) {
    state.SkipWithError("the shipped playbook does not load");
    return;
  }
  std::int64_t states = 0;
  for (auto _ : state) {
    const arena::CoverageResult r = arena::playbook_coverage(*p.playbook);
    states = r.states();
    benchmark::DoNotOptimize(states);
  }
  state.counters["states"] = static_cast<double>(states);
}

}  // namespace

BENCHMARK(BM_CoverageOfTheShippedPlaybook)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
