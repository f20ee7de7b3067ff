// A whole match as a scenario that starts with the referee's match procedure (match.h).
#include "arena/match.h"

#include <fstream>

#include "arena/config_json.h"
#include "arena/formation.h"
#include "arena/match_html_report.h"
#include "arena/match_report.h"
#include "arena/team_config_json.h"

namespace arena {

Result<MatchConfig> load_match_config(const std::optional<std::filesystem::path>& path) {
  MatchConfig config;
  if (!path) return config;
  try {
    const Json json = parse_json_file(*path);
    JsonReader root(json, path->string());
    read_perception(root, config.perception);  // first: from_json rejects keys not yet read
    from_json(root, config.world);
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

namespace {

bool write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  return static_cast<bool>(out);
}

}  // namespace

Result<MatchSummary> run_match_to_dir(const MatchSetup& setup, std::uint64_t seed,
                                      const std::filesystem::path& out_dir) {
  Result<MatchSummary> run = run_scenario_to_dir(match_scenario(setup, seed), seed, out_dir);
  if (!run.ok()) return run;
  // The resolved match config, so that the report's replay command needs nothing else (a
  // tournament writes its DIR/match.json the same way).
  const std::filesystem::path config = out_dir / "match.json";
  if (!write_text(config, to_json(setup.config.world, setup.config.perception).dump(2) + "\n"))
    return InputError(config.string() + ": write failed");
  const std::filesystem::path report = out_dir / "report.html";
  if (!write_text(report,
                  match_html(setup, run.value(), match_replay_command(setup, seed, config))))
    return InputError(report.string() + ": write failed");
  return run;
}

}  // namespace arena
