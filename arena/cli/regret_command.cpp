// `arena regret --team T.json --opponent O1.json,... --seeds RANGE [--rules ...]`: plays an
// adaptive team and one fixed-play baseline per offensive play against opponents and reports
// the regret of adaptation and Tables 9 and 10 (tournament_cli.h).
#include <unistd.h>

#include <iostream>
#include <memory>

#include "arena/cli/commands.h"
#include "arena/cli/tournament_cli.h"

namespace arena::cli {

namespace {

struct RegretOptions {
  RegretFlags flags;
  double half_s = 0.0;
  CLI::Option* half = nullptr;
};

}  // namespace

Command add_regret_command(CLI::App& app) {
  auto options = std::make_shared<RegretOptions>();
  RegretFlags& flags = options->flags;
  CLI::App* regret = app.add_subcommand(
      "regret",
      "Play an adaptive team and one fixed-play baseline per offensive play against "
      "opponents; report the regret of adaptation and Tables 9 and 10.");
  regret->add_option("--team", flags.team, "Team config JSON of the adaptive team")->required();
  regret->add_option("--opponent", flags.opponents, "Opponent team configs, comma-separated")
      ->required();
  regret->add_option("--seeds", flags.seeds, "Seeds: 7, 1-20 or 1,2,9 (not with --report)");
  regret->add_option("--rules", flags.rules,
                     "Adaptation rules to compare, comma-separated (default: the team's own)");
  regret->add_option("--out", flags.out, "Output folder (default: runs/regret)");
  regret->add_option("--jobs", flags.jobs, "Worker threads (default: the cores)");
  options->half = regret->add_option("--half-s", options->half_s,
                                     "Length of each half in seconds (default 600)");
  regret->add_option("--config", flags.config, "Match config JSON");
  regret->add_flag("--resume", flags.resume, "Continue the run in --out");
  regret->add_option("--junit", flags.junit, "Also write a JUnit XML summary to this file");
  regret->add_option("--report", flags.report,
                     "Play nothing: report the finished runs of this setup in these folders "
                     "(comma-separated, on different seeds) as one run over all their seeds");
  return {regret, [options] {
            options->flags.terminal = ::isatty(STDOUT_FILENO) == 1;
            if (options->half->count() > 0) options->flags.half_s = options->half_s;
            return regret_command(options->flags, std::cout, std::cerr);
          }};
}

}  // namespace arena::cli
