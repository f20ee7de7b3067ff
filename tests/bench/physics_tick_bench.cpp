// One physics tick (sim::World::step) with ten robots and the ball in contact-heavy play: every
// robot chases the ball with its dribbler on and kicks when it can, so the ball is kicked,
// held, pushed and pinned all the time. The world is rebuilt every two simulated seconds so
// each measured tick sees the same kind of scrum; rebuilding is not timed.
#include <benchmark/benchmark.h>

#include <memory>

#include "sim/world.h"

namespace {

using sim::wire::TeamColour;
using sim::wire::Vec2;

std::unique_ptr<sim::World> scrum(std::uint64_t seed) {
  sim::WorldConfig config;
  auto world = std::make_unique<sim::World>(config, seed);
  for (TeamColour team : sim::wire::kBothTeams) {
    const double side = team == TeamColour::kYellow ? -1.0 : 1.0;
    for (int id = 0; id < config.robots_per_team; ++id) {
      world->place_robot(team, id, {side * (0.25 + 0.1 * id), -0.4 + 0.2 * id},
                         side > 0 ? 3.14159 : 0.0);
    }
  }
  world->place_ball({0.0, 0.0}, {});
  world->start_running();
  return world;
}

// Every robot drives at the ball at full speed, turning to face it, dribbling and kicking.
void chase_ball(sim::World& world) {
  const sim::WorldTruth truth = world.truth();
  for (TeamColour team : sim::wire::kBothTeams) {
    std::vector<sim::wire::RadioPacket> packets;
    for (const sim::RobotTruth& r : truth.robots) {
      if (r.team != team) continue;
      const Vec2 to_ball = (truth.ball.pos_m - r.pos_m).rotated(-r.theta_rad);
      const double n = std::max(to_ball.norm(), 1e-3);
      packets.push_back({.robot_id = r.id,
                         .vx_mps = 2.0 * to_ball.x / n,
                         .vy_mps = 2.0 * to_ball.y / n,
                         .omega_radps = 4.0 * std::atan2(to_ball.y, to_ball.x),
                         .kick_speed_mps = 3.5,
                         .dribble = true});
    }
    world.send_radio(team, packets);
  }
}

void BM_PhysicsTickContactHeavy(benchmark::State& state) {
  auto world = scrum(1);
  const std::int64_t reset_ticks = world->rate().ticks(2.0);
  std::int64_t contacts = 0;
  for (auto _ : state) {
    if (world->now().tick >= reset_ticks) {
      state.PauseTiming();
      world = scrum(1);
      state.ResumeTiming();
    }
    if (world->now().tick % world->camera_period_ticks() == 0) chase_ball(*world);
    benchmark::DoNotOptimize(world->step());
    contacts += static_cast<std::int64_t>(world->truth().touches.size());
  }
  state.counters["ball_touches_per_tick"] =
      benchmark::Counter(static_cast<double>(contacts), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_PhysicsTickContactHeavy)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
