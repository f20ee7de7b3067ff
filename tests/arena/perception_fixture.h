// Shared by the perception tests (tests/arena/perception_*_test.cpp): loading scenarios, running
// them with their log kept and parsed, and finding a team's perception report.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "arena/run/scenario.h"

namespace arena::testing {

inline Scenario shipped_scenario(const std::string& name) {
  const auto path = std::filesystem::path(STP_ARENA_SOURCE_DIR) / "scenarios" / (name + ".json");
  const Result<Scenario> s = load_scenario(path);
  EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().what());
  return s.ok() ? s.value() : Scenario{};
}

inline Scenario scenario_from(std::string_view text) {
  const Result<Scenario> s = parse_scenario(text, "test.json");
  EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().what());
  return s.ok() ? s.value() : Scenario{};
}

struct PerceptionRun {
  MatchSummary summary;
  std::string log;
  std::vector<Json> frames;  // the frame lines, parsed

  const PerceptionReport* report(sim::wire::TeamColour team) const {
    for (const PerceptionReport& r : summary.perception) {
      if (r.team == team) return &r;
    }
    ADD_FAILURE() << "no perception report for " << sim::wire::to_string(team);
    return nullptr;
  }
};

inline PerceptionRun run_perceiving(const Scenario& s, std::uint64_t seed) {
  StringLogSink sink;
  PerceptionRun run;
  run.summary = run_scenario(s, seed, sink);
  run.log = sink.text();
  std::istringstream lines(run.log);
  for (std::string line; std::getline(lines, line);) {
    Json j = Json::parse(line);
    if (j.at("type") == "frame") run.frames.push_back(std::move(j));
  }
  return run;
}

inline double distance(const Json& a, double x, double y) {
  return std::hypot(a.at("x").get<double>() - x, a.at("y").get<double>() - y);
}

}  // namespace arena::testing
