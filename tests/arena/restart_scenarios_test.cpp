// Restart and rule discipline in closed loop: cmdragons (yellow) against the
// wall opponent (blue), both the full stack on the detections path, from robots scattered as in
// open play. Each restart runs across ten seeds (the seed moves the robots and the ball, and
// drives the noise); the test asserts the share in which every robot is legally placed before the
// referee's ready timeout (kickoffs, penalties: its "robots placed") and the kick is then taken
// before the restart timeout (no force start 's'). The thresholds are the rates reached now:
// 9 of 10 for the kickoffs and penalties, 10 for the free kicks. The misses left: our
// kickoff's seed 5, whose kicker goes to a ball tracking still believes near their goal; their
// kickoff's seed 5 and their penalty's seed 3, where our robots are placed and the opponent's
// kicker (blue 2) or a blue robot coming back (blue 1) is still moving; our penalty's seed 3,
// where yellow 1 is on its place but still settling at 0.16 m/s.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "arena/run/scenario.h"

namespace arena {
namespace {

struct Spot {
  double x = 0, y = 0;
};

// Field robots scattered over the whole field, as in open play (ids 1-4 of each team, none
// overlapping another nor in a defense area), the goalies near their goals.
std::vector<std::pair<std::string, Spot>> scattered(std::mt19937& rng) {
  std::uniform_real_distribution<double> x(-1.0, 1.0), y(-1.0, 1.0), jitter(-0.2, 0.2);
  std::vector<std::pair<std::string, Spot>> out;
  out.push_back({"yellow/0", {-1.25, jitter(rng)}});
  out.push_back({"blue/0", {1.25, jitter(rng)}});
  for (const char* team : {"yellow", "blue"}) {
    for (int id = 1; id <= 4; ++id) {
      for (;;) {
        const Spot s{x(rng), y(rng)};
        bool clear = std::hypot(s.x, s.y) > 0.15;  // off the ball at the centre spot
        for (const auto& [name, o] : out) clear = clear && std::hypot(s.x - o.x, s.y - o.y) > 0.3;
        if (!clear) continue;
        out.push_back({std::string(team) + "/" + std::to_string(id), s});
        break;
      }
    }
  }
  return out;
}

std::string scenario_text(const std::vector<std::pair<std::string, Spot>>& robots, Spot ball,
                          Spot ball_vel, double duration_s, const std::string& events) {
  std::ostringstream j;
  j << R"({"name": "restart", "duration_s": )" << duration_s
    << R"(, "config": {"perception": "detections"}, "ball": {"x": )" << ball.x << R"(, "y": )"
    << ball.y << R"(, "vx": )" << ball_vel.x << R"(, "vy": )" << ball_vel.y << R"(}, "robots": [)";
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const auto& [name, s] = robots[i];
    const std::string team = name.substr(0, name.find('/'));
    const int id = std::stoi(name.substr(name.find('/') + 1));
    j << (i ? ", " : "") << R"({"team": ")" << team << R"(", "id": )" << id << R"(, "x": )" << s.x
      << R"(, "y": )" << s.y << R"(, "theta": )" << (team == "yellow" ? 0.0 : 3.14159) << "}";
  }
  j << R"(], "teams": {"yellow": "../playbooks/teams/cmdragons.json", "blue": )"
    << R"("../playbooks/teams/wall.json"}, "events": [)" << events << "]}";
  return j.str();
}

struct Run {
  MatchSummary summary;
  std::string final_phase;  // the referee's phase in the last frame
};

Run run_text(const std::string& text, std::uint64_t seed) {
  const std::string file =
      (std::filesystem::path(STP_ARENA_SOURCE_DIR) / "scenarios" / "restart.json").string();
  Result<Scenario> s = parse_scenario(text, file);
  EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().what());
  if (!s.ok()) return {};
  StringLogSink sink;
  Run r;
  r.summary = run_scenario(s.value(), seed, sink);
  std::istringstream lines(sink.text());
  for (std::string line; std::getline(lines, line);) {
    const Json j = Json::parse(line);
    if (j.at("type") == "frame") r.final_phase = j.at("phase").get<std::string>();
  }
  return r;
}

bool has_event(const MatchSummary& s, const std::string& kind, const std::string& detail = "") {
  for (const sim::RefereeEvent& e : s.referee_events)
    if (e.kind == kind && e.detail.find(detail) != std::string::npos) return true;
  return false;
}

// The restart succeeded: for a kickoff or a penalty, a ready signal for placed robots; and the
// kick taken before the referee's restart timeout (no force start).
bool restart_succeeded(const Run& run, bool judged_placement) {
  const MatchSummary& s = run.summary;
  if (judged_placement) {
    // The first ready signal is this restart's (a goal from its kick brings another kickoff).
    const sim::RefereeEvent* ready = nullptr;
    for (const sim::RefereeEvent& e : s.referee_events)
      if (!ready && e.kind == "ready") ready = &e;
    if (ready == nullptr || ready->detail != "robots placed") return false;
  }
  if (has_event(s, "force_start")) return false;
  // The kick ended the restart before the run did: the referee's last phase is open play, or a
  // decision that followed it (a goal's kickoff, a foul).
  return run.final_phase == "running" || has_event(s, "goal") || has_event(s, "free_kick");
}

struct Restart {
  const char* name;
  std::string events;  // after the robots are scattered
  Spot ball;
  bool judged_placement;
  double duration_s;
};

// The kickoff after a goal: the teams hear the goal and the stop, then the kickoff a second
// later, as from the referee (sim/referee.h).
int successes(const Restart& r) {
  int ok = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    std::mt19937 rng(static_cast<std::uint32_t>(seed));
    const auto robots = scattered(rng);
    const Run run = run_text(scenario_text(robots, r.ball, {}, r.duration_s, r.events), seed);
    if (restart_succeeded(run, r.judged_placement)) {
      ++ok;
    } else {
      for (const sim::RefereeEvent& e : run.summary.referee_events)
        std::cout << r.name << " seed " << seed << ": " << e.kind << " " << e.detail << "\n";
    }
  }
  return ok;
}

constexpr const char* kAfterBlueGoal = R"({"t": 0.0, "referee": "G"}, {"t": 0.0, "referee": "S"})";
constexpr const char* kAfterYellowGoal =
    R"({"t": 0.0, "referee": "g"}, {"t": 0.0, "referee": "S"})";

TEST(RestartScenariosTest, OurKickoffIsPlacedAndTaken) {
  const Restart r{"our kickoff",
                  std::string(kAfterBlueGoal) + R"(, {"t": 1.0, "referee": "k"})",
                  {0.0, 0.0},
                  true,
                  8.0};
  // 7 of 10 when the priority order filled the last role with the robot deepest in their half
  // (placement_assignment.h).
  EXPECT_GE(successes(r), 9);
}

TEST(RestartScenariosTest, TheirKickoffIsPlacedAndTaken) {
  const Restart r{"their kickoff",
                  std::string(kAfterYellowGoal) + R"(, {"t": 1.0, "referee": "K"})",
                  {0.0, 0.0},
                  true,
                  8.0};
  // 8 of 10 before the placement matching and defend_line's held point (defend_line.h).
  EXPECT_GE(successes(r), 9);
}

// The penalty's stop comes with the ball on the mark (the referee's hand), its command a second
// later. Yellow defends -x.
TEST(RestartScenariosTest, OurPenaltyIsPlacedAndTaken) {
  const Restart r{"our penalty",
                  R"({"t": 0.0, "referee": "S"}, {"t": 1.0, "referee": "p"})",
                  {0.95, 0.0},
                  true,
                  8.0};
  // 9 of 10 before the placement matching too, with another miss: seed 2's yellow 4 still
  // 0.34 m from its place at the timeout, arriving at 0.9 m/s; it is placed now (seed 3 is the
  // miss, see the header comment).
  EXPECT_GE(successes(r), 9);
}

TEST(RestartScenariosTest, TheirPenaltyIsPlacedAndTaken) {
  const Restart r{"their penalty",
                  R"({"t": 0.0, "referee": "S"}, {"t": 1.0, "referee": "P"})",
                  {-0.95, 0.0},
                  true,
                  8.0};
  EXPECT_GE(successes(r), 9);  // seed 3: blue 1 (the opponent's) still moving at the timeout
}

// A free kick where a stuck ball was freed: nothing is judged but the kick, within 10 s.
TEST(RestartScenariosTest, OurFreeKickIsTaken) {
  const Restart r{"our free kick",
                  R"({"t": 0.0, "referee": "S"}, {"t": 1.0, "referee": "f"})",
                  {0.4, 0.9},
                  false,
                  11.5};
  EXPECT_GE(successes(r), 10);  // measured 10 of 10
}

TEST(RestartScenariosTest, TheirFreeKickIsTaken) {
  const Restart r{"their free kick",
                  R"({"t": 0.0, "referee": "S"}, {"t": 1.0, "referee": "F"})",
                  {-0.4, -0.9},
                  false,
                  11.5};
  EXPECT_GE(successes(r), 10);  // measured 10 of 10
}

}  // namespace
}  // namespace arena
