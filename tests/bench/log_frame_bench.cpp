// The cost of one match-log frame line (arena/log/match_log.h, docs/log-format.md):
// MatchLog::write_frame into a NullLogSink, as a tournament writes it (the SHA-256 of the bytes is
// still computed). Three lines: no perceiving team (a physics scenario), two idle teams (beliefs
// and vision counts), and two acting teams with playbooks (five robot reports each with paths,
// targets and packets, and the running play), the line of a full match at about 7 kB. Each
// iteration is one line, so the reported time is that of a line; the counter bytes is the line's
// length.
//
// CPU time per line on the 2-core development machine (medians of 3 repetitions), with the
// lines built as nlohmann objects and dumped, then streamed with arena/io/json_writer.h:
//   no teams 10 -> 2.9 us, idle teams 34 -> 6.9 us, acting teams with plays 80 -> 14.9 us.
// The SHA-256 of the line, the same in both, is about 3 us of a 7 kB line.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "arena/log/match_log.h"
#include "sim/world.h"

namespace {

using sim::wire::TeamColour;
using sim::wire::Vec2;

// A world a few ticks into play: five robots a side driving, the ball rolling. Deterministic.
struct Scene {
  sim::World world{sim::WorldConfig{}, 2004};
  sim::WorldTruth truth;

  Scene() {
    for (TeamColour team : sim::wire::kBothTeams) {
      const double side = team == TeamColour::kYellow ? -1.0 : 1.0;
      for (int id = 0; id < 5; ++id) {
        world.place_robot(team, id, {side * (0.4 + 0.5 * id), -1.0 + 0.5 * id}, 0.7 * id);
      }
    }
    world.place_ball({0.1, 0.2}, {1.3, -0.4});
    world.start_running();
    for (int tick = 0; tick < 40; ++tick) {
      std::vector<sim::wire::RadioPacket> packets;
      for (int id = 0; id < 5; ++id) packets.push_back({id, 0.3 + 0.1 * id, -0.2, 0.5, 0.0, false});
      for (TeamColour team : sim::wire::kBothTeams) world.send_radio(team, packets);
      world.step();
    }
    truth = world.truth();
  }
};

const Scene& scene() {
  static const Scene s;
  return s;
}

// A team's belief: the truth seen with small offsets, as a tracker reports it.
arena::TeamBelief belief_of(const sim::WorldTruth& truth, TeamColour team) {
  arena::TeamBelief b;
  b.team = team;
  b.belief.ball.valid = true;
  b.belief.ball.seen = true;
  b.belief.ball.pos_m = truth.ball.pos_m + Vec2{0.0012345, -0.0006789};
  b.belief.ball.vel_mps = truth.ball.vel_mps + Vec2{0.011, 0.0037};
  int track = 0;
  for (const sim::RobotTruth& r : truth.robots) {
    if (r.team == team) {
      stp::tracking::OwnRobotBelief own;
      own.id = r.id;
      own.pos_m = r.pos_m + Vec2{0.000731, -0.00113};
      own.theta_rad = r.theta_rad + 0.00371;
      own.vel_mps = r.vel_mps + Vec2{0.0123, 0.0311};
      b.belief.own.push_back(own);
    } else {
      stp::tracking::OpponentBelief opponent;
      opponent.track_id = track++;
      opponent.pos_m = r.pos_m + Vec2{-0.00097, 0.00141};
      opponent.vel_mps = r.vel_mps + Vec2{0.0213, -0.0179};
      b.belief.opponents.push_back(opponent);
    }
  }
  b.counts = {37, 1, 5, 5};
  return b;
}

// What an acting team's robots report on a busy frame: every robot navigating.
void add_robot_reports(arena::TeamBelief& b) {
  static const char* const kTactics[] = {"goalie", "shoot A", "defend_line -1350 -600 -1350 600",
                                         "defend_point -2025 0 400", "position_for_pass 700 300"};
  static const char* const kSkills[] = {"goalie_position", "drive_to_goal", "position", "position",
                                        "goto_position"};
  for (int id = 0; id < 5; ++id) {
    stp::RobotReport r;
    r.id = id;
    r.tactic = kTactics[id];
    r.machine = id == 1 ? "move_ball" : "position";
    r.skill = kSkills[id];
    if (id == 1) r.aim_m = Vec2{1.51, 0.1234567};
    r.target_m = Vec2{-1.2 + 0.61 * id, 0.35 - 0.17 * id};
    r.note = id == 1 ? "aim goal" : "";
    for (int k = 0; k < 6; ++k) {
      r.path_m.push_back({-1.0 + 0.3 * id + 0.071 * k, 0.2 * std::sin(0.9 * k + id)});
    }
    r.plan_status = "direct";
    r.packet = {id, 0.812345678, -0.1234567, 1.2345678, id == 1 ? 3.5 : 0.0, id == 1};
    b.robots.push_back(r);
  }
  arena::PlayLine plays;
  plays.running =
      stp::PlayReport{"two_attackers_wide", 1, {1, 3, 2, 4}, std::nullopt, std::nullopt};
  b.plays = plays;
}

void run(benchmark::State& state, const std::vector<arena::TeamBelief>& beliefs) {
  arena::StringLogSink one;
  arena::MatchLog sizing(one);
  sizing.write_frame(scene().world, scene().truth, beliefs);

  arena::NullLogSink sink;
  arena::MatchLog log(sink);
  for (auto _ : state) {
    log.write_frame(scene().world, scene().truth, beliefs);
  }
  benchmark::DoNotOptimize(log.digest());
  state.counters["bytes"] = static_cast<double>(one.text().size());
}

void BM_FrameLineNoTeams(benchmark::State& state) {
  run(state, {});
}

void BM_FrameLineIdleTeams(benchmark::State& state) {
  run(state,
      {belief_of(scene().truth, TeamColour::kYellow), belief_of(scene().truth, TeamColour::kBlue)});
}

void BM_FrameLineActingTeamsWithPlays(benchmark::State& state) {
  std::vector<arena::TeamBelief> beliefs;
  for (TeamColour team : sim::wire::kBothTeams) {
    beliefs.push_back(belief_of(scene().truth, team));
    add_robot_reports(beliefs.back());
  }
  run(state, beliefs);
}

BENCHMARK(BM_FrameLineNoTeams)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FrameLineIdleTeams)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FrameLineActingTeamsWithPlays)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
