// `arena coverage PLAYBOOK [--out DIR] [--cell-m X] [--many N] [--logs DIR...]`: every play's
// APPLICABLE over a grid of game states (batch/playbook_coverage.h), the summary on stdout,
// coverage.json and coverage.html in DIR.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "arena/cli/commands.h"
#include "arena/cli/playbook_cli.h"
#include "arena/io/shell_word.h"

namespace arena::cli {

namespace {

struct CoverageOptions {
  std::string playbook;
  std::string out;
  double cell_m = 0.1;
  int many = 0;
  std::vector<std::string> logs;
};

}  // namespace

Command add_coverage_command(CLI::App& app) {
  auto options = std::make_shared<CoverageOptions>();
  CLI::App* coverage = app.add_subcommand(
      "coverage",
      "Evaluate every play's APPLICABLE over a grid of game states: holes, plays that "
      "never apply, crowded states.");
  coverage->add_option("playbook", options->playbook, "Playbook file (.playbook or .plb)")
      ->required();
  coverage->add_option("--out", options->out,
                       "Output folder (default runs/coverage/<playbook name>)");
  coverage->add_option("--cell-m", options->cell_m,
                       "Ball grid spacing in metres, in (0, 0.1] (default 0.1)");
  coverage->add_option("--many", options->many,
                       "A state where more plays apply is crowded (default 0: half the playbook)");
  coverage->add_option(
      "--logs", options->logs,
      "Match logs (log.jsonl or log.jsonl.zst, or folders searched for them): also report the "
      "game states they show, weighted by time");
  return {coverage, [options] {
            std::filesystem::path out = options->out;
            if (out.empty())
              out = std::filesystem::path("runs/coverage") /
                    std::filesystem::path(options->playbook).stem();
            const PlaybookCommandResult r =
                coverage_of_playbook(options->playbook, out, options->cell_m, options->many,
                                     {options->logs.begin(), options->logs.end()},
                                     "arena coverage " + shell_word(options->playbook));
            std::cout << r.out;
            std::cerr << r.err;
            return r.ok ? 0 : kExitBadInput;
          }};
}

}  // namespace arena::cli
