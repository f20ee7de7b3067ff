// A whole match: two team configs, a match config and a seed, played from
// the first kickoff through both halves (the referee switches sides at half time) to the end
// ('H'). It is a scenario that starts as a match (scenario.h, ScenarioStart::kMatch) with the
// robots in the opening formation (formation.h) and the ball on the centre spot, so the log,
// the summary and their digest are exactly those of scenarios, with the play records added
// (play_log.h). The match config file is the object a scenario has under "config": overrides of
// sim::WorldConfig and "perception" (docs/scenario-format.md).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "arena/io/json_reader.h"
#include "arena/io/perception_config.h"
#include "arena/io/team_setup.h"
#include "arena/run/match_summary.h"
#include "arena/run/scenario.h"
#include "sim/world.h"

namespace arena {

struct MatchConfig {
  sim::WorldConfig world;
  PerceptionConfig perception;
};

struct MatchTeam {
  std::string name;  // the config file's stem ("cmdragons"), for the result lines
  TeamSetup setup;
};

struct MatchSetup {
  MatchTeam yellow;
  MatchTeam blue;
  MatchConfig config;
};

// The match config from a file (nullopt path: the defaults); errors name the file and key.
Result<MatchConfig> load_match_config(const std::optional<std::filesystem::path>& path);
// The match config with the half length set (--half-s), validated again.
Result<MatchConfig> with_half_duration(MatchConfig config, double half_s);
// A team config file for the team of `colour` in a match with `config`.
Result<MatchTeam> load_match_team(const std::filesystem::path& path, const MatchConfig& config,
                                  sim::wire::TeamColour colour);

// The longest a match with this referee can last in simulated time: two halves, the break, and
// room for the referee's latency. The clock of a half stops only in operator halts and timeouts,
// which an automatic match never has.
double match_duration_bound_s(const sim::RefereeConfig& referee);

// The scenario that plays the match: name "match" (whoever plays), the formation, start kMatch.
Scenario match_scenario(const MatchSetup& setup, std::uint64_t seed);

}  // namespace arena
