// A short match with faults for the fault tests (faults_test.cpp): cmdragons (yellow) against
// wall (blue), the match config's "faults" given as JSON text and read by the config reader, the
// log kept and parsed, and the figures the survival conditions are judged by: whether the match
// reached its end, whether every number of the log and the summary is finite, the team's
// own-robot belief error against the truth over a time window, how long a robot's role took to
// pass to another robot, and how often the team re-estimated its camera.
#pragma once

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "arena/io/config_json.h"
#include "arena/log/log_sink.h"
#include "arena/run/match.h"
#include "arena/run/match_summary.h"

namespace arena::testing {

// True when every number in `j` is finite.
inline bool all_finite(const Json& j) {
  if (j.is_number_float()) return std::isfinite(j.get<double>());
  if (j.is_structured()) {
    for (const Json& v : j) {
      if (!all_finite(v)) return false;
    }
  }
  return true;
}

struct FaultMatch {
  MatchSummary summary;
  std::string log;
  std::vector<Json> frames;
  bool completed = false;
  bool finite = true;

  // RMS over frame lines with t in [from_s, to_s) of yellow's own-robot position errors.
  double own_error_rms(double from_s, double to_s) const {
    double sum2 = 0.0;
    int n = 0;
    for (const Json& line : frames) {
      const double t = line.at("t").get<double>();
      if (t < from_s || t >= to_s || !line.contains("teams")) continue;
      const Json& own = line.at("teams").at("yellow").at("belief").at("own");
      for (const Json& r : line.at("robots")) {
        if (r.at("team") != "yellow") continue;
        for (const Json& b : own) {
          if (b.at("id") != r.at("id")) continue;
          const double dx = b.at("x").get<double>() - r.at("x").get<double>();
          const double dy = b.at("y").get<double>() - r.at("y").get<double>();
          sum2 += dx * dx + dy * dy;
          ++n;
        }
      }
    }
    return n > 0 ? std::sqrt(sum2 / n) : 0.0;
  }

  // The roles of yellow's running play at a frame line (empty when none runs).
  static std::vector<std::optional<int>> roles(const Json& line) {
    std::vector<std::optional<int>> out;
    if (!line.contains("teams")) return out;
    const Json& team = line.at("teams").at("yellow");
    if (!team.contains("plays") || team.at("plays").at("running").is_null()) return out;
    for (const Json& r : team.at("plays").at("running").at("roles"))
      out.push_back(r.is_null() ? std::nullopt : std::optional<int>(r.get<int>()));
    return out;
  }

  // Seconds from `fault_s` until robot `id` holds no role and the role it held at `fault_s` is
  // held by another robot (or, when it held the last role, the roles before it are all held);
  // nothing when it did not hold a role then or never gave it up.
  std::optional<double> role_handover_s(int id, double fault_s) const {
    bool has_held = false;
    std::size_t held = 0;
    for (const Json& line : frames) {
      const double t = line.at("t").get<double>();
      const std::vector<std::optional<int>> r = roles(line);
      if (t <= fault_s) {
        has_held = false;
        for (std::size_t i = 0; i < r.size(); ++i) {
          if (r[i] == id) {
            has_held = true;
            held = i;
          }
        }
        continue;
      }
      if (!has_held || r.empty()) continue;
      // Roles fill in priority order: up to the one it held, all are held by others, but the
      // play's last role, which one robot fewer leaves empty.
      const std::size_t must_hold = std::min(held + 1, r.size() - 1);
      bool holds = false, others_hold = true;
      for (std::size_t i = 0; i < r.size(); ++i) {
        holds = holds || r[i] == id;
        if (i < must_hold && !r[i]) others_hold = false;
      }
      if (!holds && others_hold) return t - fault_s;
    }
    return std::nullopt;
  }
};

// `faults` is the JSON of the match config's "faults" object; halves of `half_s`, no break.
inline FaultMatch play_fault_match(const std::string& faults, PerceptionMode mode, double half_s,
                                   std::uint64_t seed) {
  const std::filesystem::path teams =
      std::filesystem::path(STP_ARENA_SOURCE_DIR) / "playbooks/teams";
  MatchConfig config;
  config.perception.mode = mode;
  config.world.referee.half_duration_s = half_s;
  config.world.referee.half_time_break_s = 0.0;
  const Json json = Json::parse(R"({"faults": )" + faults + "}");
  JsonReader reader(json, "faults.json");
  from_json(reader, config.world);
  MatchSetup setup;
  setup.config = config;
  setup.yellow =
      load_match_team(teams / "cmdragons.json", config, sim::wire::TeamColour::kYellow).value();
  setup.blue = load_match_team(teams / "wall.json", config, sim::wire::TeamColour::kBlue).value();
  StringLogSink sink;
  FaultMatch m;
  m.summary = run_scenario(match_scenario(setup, seed), seed, sink);
  m.log = sink.text();
  std::istringstream lines(m.log);
  for (std::string line; std::getline(lines, line);) {
    Json j = Json::parse(line);
    m.finite = m.finite && all_finite(j);
    if (j.at("type") == "frame") m.frames.push_back(std::move(j));
  }
  m.finite = m.finite && all_finite(to_json(m.summary));
  for (const sim::RefereeEvent& e : m.summary.referee_events)
    m.completed = m.completed || e.kind == "end";
  return m;
}

}  // namespace arena::testing
