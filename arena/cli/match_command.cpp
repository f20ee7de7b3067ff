// `arena match --yellow TEAM.json --blue TEAM.json [--config MATCH.json] [--seed N]
// [--half-s SECONDS] [--out DIR] [--log-compress none|zstd]`: plays a whole match
// (arena/run/match.h) into DIR (default: runs/matches/<yellow>-vs-<blue>-seed<N>;
// arena/report/match_folder.h), then prints the one-screen result (arena/report/match_report.h).
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "arena/cli/commands.h"
#include "arena/log/log_compression.h"
#include "arena/report/match_folder.h"
#include "arena/report/match_report.h"
#include "arena/run/match.h"

namespace arena::cli {

namespace {

struct MatchOptions {
  std::string yellow;
  std::string blue;
  std::string config;  // empty: the default match config
  std::optional<std::uint64_t> seed;
  std::optional<SeedOption> seed_option;
  double half_s = 0.0;
  CLI::Option* half = nullptr;  // given: half_s overrides the config's half length
  std::string out;
  std::string log_compress = "none";
};

int run_match_command(MatchOptions& options) {
  if (!options.seed_option->read(options.seed)) return kExitBadInput;
  const std::optional<LogCompression> compression = log_compression_from(options.log_compress);
  if (!compression)
    return bad_input("--log-compress: expected none or zstd, got '" + options.log_compress + "'");
  std::optional<std::filesystem::path> config_path;
  if (!options.config.empty()) config_path = options.config;
  Result<MatchConfig> config = load_match_config(config_path);
  if (!config.ok()) return bad_input(config.error().what());
  if (options.half->count() > 0) {
    if (!std::isfinite(options.half_s)) return bad_input("--half-s: expected a number of seconds");
    config = with_half_duration(config.value(), options.half_s);
    if (!config.ok()) return bad_input(config.error().what());
  }
  MatchSetup setup;
  setup.config = config.value();
  const Result<MatchTeam> yellow =
      load_match_team(options.yellow, setup.config, sim::wire::TeamColour::kYellow);
  if (!yellow.ok()) return bad_input(std::string("--yellow: ") + yellow.error().what());
  const Result<MatchTeam> blue =
      load_match_team(options.blue, setup.config, sim::wire::TeamColour::kBlue);
  if (!blue.ok()) return bad_input(std::string("--blue: ") + blue.error().what());
  setup.yellow = yellow.value();
  setup.blue = blue.value();
  const std::uint64_t seed = options.seed.value_or(1);
  const std::filesystem::path out_dir =
      options.out.empty()
          ? std::filesystem::path("runs") / "matches" /
                (setup.yellow.name + "-vs-" + setup.blue.name + "-seed" + std::to_string(seed))
          : std::filesystem::path(options.out);
  const Result<MatchSummary> run = run_match_to_dir(setup, seed, out_dir, *compression);
  if (!run.ok()) return bad_input(run.error().what());
  std::cout << match_result_text(setup, run.value(), out_dir);
  return 0;
}

}  // namespace

Command add_match_command(CLI::App& app) {
  auto options = std::make_shared<MatchOptions>();
  CLI::App* match =
      app.add_subcommand("match",
                         "Play a whole match between two team configs; writes DIR/log.jsonl and "
                         "DIR/summary.json.");
  match->add_option("--yellow", options->yellow, "Team config JSON of the yellow team")->required();
  match->add_option("--blue", options->blue, "Team config JSON of the blue team")->required();
  match->add_option("--config", options->config,
                    "Match config JSON (a scenario's \"config\" object; default: the defaults)");
  options->seed_option.emplace(*match, "Match seed, 0 to 2^64-1 (default 1)");
  options->half = match->add_option("--half-s", options->half_s,
                                    "Length of each half in seconds (default: the "
                                    "config's referee.half_duration_s, 600)");
  match->add_option("--out", options->out,
                    "Output folder (default: runs/matches/<yellow>-vs-<blue>-seed<N>)");
  match->add_option("--log-compress", options->log_compress,
                    "The log as none (DIR/log.jsonl, default) or zstd (DIR/log.jsonl.zst)");
  return {match, [options] { return run_match_command(*options); }};
}

}  // namespace arena::cli
