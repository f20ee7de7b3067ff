// One ERRT query in a crowded field (target: under 60 microseconds median):
// ten robots in a staggered wall between the start and the goal (tests/stp/nav/
// field_builder.h). Cold: a fresh planner's empty cache each query (the first frame).
// Warm: the same planner replanning every frame, as the team does, reusing its cache.
#include <benchmark/benchmark.h>

#include "stp/nav/errt.h"
#include "tests/stp/nav/field_builder.h"

namespace {

using stp::nav::ErrtPlanner;
using stp::nav::Vec2;

void BM_ErrtCrowdedCold(benchmark::State& state) {
  const stp::nav::ObstacleSet set = stp::nav::testing::crowded_field();
  ErrtPlanner planner({}, sim::wire::RandomStream(1, "errt-bench"));
  long nodes = 0;
  for (auto _ : state) {
    planner.clear_cache();  // state restored: every query starts from an empty cache
    const auto r = planner.plan({-1.2, 0.05}, {1.2, -0.05}, set);
    nodes += r.nodes;
    benchmark::DoNotOptimize(r.next_waypoint_m);
  }
  state.counters["nodes"] =
      benchmark::Counter(static_cast<double>(nodes), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_ErrtCrowdedCold)->Repetitions(10)->ReportAggregatesOnly(true);

void BM_ErrtCrowdedWarm(benchmark::State& state) {
  const stp::nav::ObstacleSet set = stp::nav::testing::crowded_field();
  ErrtPlanner planner({}, sim::wire::RandomStream(1, "errt-bench"));
  planner.plan({-1.2, 0.05}, {1.2, -0.05}, set);  // the previous frame's plan
  long nodes = 0;
  for (auto _ : state) {
    const auto r = planner.plan({-1.2, 0.05}, {1.2, -0.05}, set);
    nodes += r.nodes;
    benchmark::DoNotOptimize(r.next_waypoint_m);
  }
  state.counters["nodes"] =
      benchmark::Counter(static_cast<double>(nodes), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_ErrtCrowdedWarm)->Repetitions(10)->ReportAggregatesOnly(true);

// Ten random fields of ten robots and random free start and goal, warm planner.
void BM_ErrtRandomFields(benchmark::State& state) {
  std::vector<stp::nav::ObstacleSet> fields;
  for (std::uint64_t seed = 1; seed <= 10; ++seed)
    fields.push_back(stp::nav::testing::random_field(seed, 10));
  ErrtPlanner planner({}, sim::wire::RandomStream(1, "errt-bench"));
  std::size_t i = 0;
  for (auto _ : state) {
    const auto r = planner.plan({-1.25, 0.0}, {1.25, 0.0}, fields[i++ % fields.size()]);
    benchmark::DoNotOptimize(r.next_waypoint_m);
  }
}
BENCHMARK(BM_ErrtRandomFields)->Repetitions(10)->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
