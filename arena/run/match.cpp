// A whole match as a scenario that starts with the referee's match procedure (match.h).
#include "arena/run/match.h"

#include "arena/io/config_json.h"
#include "arena/io/team_config_json.h"
#include "arena/run/formation.h"

namespace arena {

Result<MatchConfig> load_match_config(const std::optional<std::filesystem::path>& path) {
  MatchConfig config;
  if (!path) return config;
  try {
    const Json json = parse_json_file(*path);
    JsonReader root(json, path->string());
    read_perception(root, config.perception);  // first: from_json rejects keys not yet read
    from_json(root, config.world);
    if (const auto problem =
            validate_fault_times(config.world.faults, match_duration_bound_s(config.world.referee)))
      root.fail(problem->key, problem->message);
    return config;
  } catch (const InputError& e) {
    return e;
  }
}

Result<MatchConfig> with_half_duration(MatchConfig config, double half_s) {
  config.world.referee.half_duration_s = half_s;
  if (const std::optional<ConfigProblem> problem = validate(config.world)) {
    return InputError("--half-s: " + problem->message);
  }
  if (const std::optional<ConfigProblem> problem =
          validate_fault_times(config.world.faults, match_duration_bound_s(config.world.referee))) {
    return InputError("--half-s: " + problem->key + " " + problem->message);
  }
  return config;
}

Result<MatchTeam> load_match_team(const std::filesystem::path& path, const MatchConfig& config,
                                  sim::wire::TeamColour colour) {
  Result<stp::TeamConfig> team = load_team_config(path, config.world, colour);
  if (!team.ok()) return team.error();
  MatchTeam out;
  out.name = path.stem().string();
  out.setup.kind = TeamSetup::Kind::kStp;
  out.setup.config = team.value();
  out.setup.source = path.string();
  return out;
}

double match_duration_bound_s(const sim::RefereeConfig& referee) {
  return 2 * referee.half_duration_s + referee.half_time_break_s + 4 * referee.latency_s + 1.0;
}

Scenario match_scenario(const MatchSetup& setup, std::uint64_t seed) {
  Scenario s;
  // One name for every match: the teams' names depend on how they were called (a file's stem,
  // "A" and "B" in a comparison), and the log of a replay must equal the original's.
  s.name = "match";
  s.description = "match: " + setup.yellow.name + " (yellow) against " + setup.blue.name +
                  " (blue), two halves of " +
                  format_number(setup.config.world.referee.half_duration_s) + " s";
  s.seed = seed;
  s.start = ScenarioStart::kMatch;
  s.duration_s = match_duration_bound_s(setup.config.world.referee);
  s.config = setup.config.world;
  s.perception = setup.config.perception;
  s.robots = kickoff_formation(setup.config.world);
  s.teams.yellow = setup.yellow.setup;
  s.teams.blue = setup.blue.setup;
  return s;
}

}  // namespace arena
