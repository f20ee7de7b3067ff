// `arena ab --a A.json --b B.json --opponents O1.json,... --seeds RANGE [--gate] [--junit F]`:
// compares a baseline and a candidate team on the same seeds and colours (tournament_cli.h).
#include <unistd.h>

#include <iostream>
#include <memory>

#include "arena/cli/commands.h"
#include "arena/cli/tournament_cli.h"

namespace arena::cli {

namespace {

struct AbOptions {
  AbFlags flags;
  double half_s = 0.0;
  CLI::Option* half = nullptr;
};

}  // namespace

Command add_ab_command(CLI::App& app) {
  auto options = std::make_shared<AbOptions>();
  AbFlags& flags = options->flags;
  CLI::App* ab = app.add_subcommand(
      "ab",
      "Compare team A (baseline) and team B (candidate) against opponents on the same "
      "seeds and colours (paired design).");
  ab->add_option("--a", flags.a, "Team config JSON of A, the baseline")->required();
  ab->add_option("--b", flags.b, "Team config JSON of B, the candidate")->required();
  ab->add_option("--opponents", flags.opponents, "Opponent team configs, comma-separated")
      ->required();
  ab->add_option("--seeds", flags.seeds, "Seeds: 7, 1-20 or 1,2,9")->required();
  ab->add_option("--out", flags.out, "Output folder (default: runs/ab)");
  ab->add_option("--jobs", flags.jobs, "Worker threads (default: the cores)");
  options->half =
      ab->add_option("--half-s", options->half_s, "Length of each half in seconds (default 600)");
  ab->add_option("--config", flags.config, "Match config JSON (a scenario's \"config\")");
  ab->add_flag("--resume", flags.resume, "Continue the comparison in --out");
  ab->add_flag("--gate", flags.gate,
               "Exit 3 when, after Holm's correction over the opponents, B is significantly "
               "worse than A against some opponent (for CI)");
  ab->add_option("--junit", flags.junit, "Also write a JUnit XML summary to this file");
  ab->add_option("--logs", flags.logs, "Per-match logs: none (default), all, failures");
  ab->add_option("--log-compress", flags.log_compress,
                 "Kept logs as none (.jsonl) or zstd (.jsonl.zst); default: zstd for --logs all, "
                 "none for --logs failures");
  return {ab, [options] {
            options->flags.terminal = ::isatty(STDOUT_FILENO) == 1;
            if (options->half->count() > 0) options->flags.half_s = options->half_s;
            return ab_command(options->flags, std::cout, std::cerr);
          }};
}

}  // namespace arena::cli
