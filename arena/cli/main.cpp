// The `arena` command line program (DESIGN.md section 2): one file per subcommand in arena/cli/
// (commands.h), each registering its own options; this file parses and runs the one given.
//
//   arena scenario FILE.json [--seed N] [--out DIR]
//
// runs a scenario and writes DIR/log.jsonl and DIR/summary.json (default DIR:
// runs/scenarios/<scenario name>), then prints a short summary: score, referee events, digest,
// for each perceiving team a line of its perception error report, and the
// speed of the run with the wall time of its parts.
//
//   arena match --yellow TEAM.json --blue TEAM.json [--config MATCH.json] [--seed N]
//               [--half-s SECONDS] [--out DIR]
//
// plays a whole match (arena/run/match.h) and writes DIR/log.jsonl and DIR/summary.json (default
// DIR: runs/matches/<yellow>-vs-<blue>-seed<N>), then prints the one-screen result
// (arena/report/match_report.h).
//
//   arena tournament [SPEC.json] [--out DIR] [--jobs N] [--shard K/N] [--resume] [--logs ...]
//   arena ab --a A.json --b B.json --opponents O1.json,... --seeds RANGE [--gate] [--junit F]
//   arena merge DIR... --out DIR [--junit F]
//   arena verify DIR [--sample N] [--junit F]
//
// run, merge and check batch tournaments (arena/cli/tournament_cli.h).
//
//   arena frame FILE.json --t SECONDS --team yellow|blue --out FILE.png [--overlay] [--seed N]
//
// runs the scenario up to t and writes what that team's camera sees then as a PNG, with the
// team's vision drawn over it when --overlay is given (arena/report/team_view.h).
//
//   arena render LOG --frame K [--out FILE.svg]
//
// draws frame line K (0-based) of a match log as a top-down SVG of the field
// (arena/report/field_svg.h): robots, ball and, for each robot of an acting team, its tactic and
// skill, its path, its aim and its target. Written to FILE.svg, or to stdout without --out.
//
// Exit codes: 0 on success, 2 for bad input (a file that is missing or is not valid JSON, an
// unknown key, a wrong type, a value out of range, a bad flag value, an output that cannot be
// written) and for usage errors, with "arena: error: ..." on stderr naming the file and the key
// or line:column, or the flag; 1 only for an internal error, which is caught and reported too:
// the program never crashes. A failed write to standard output ends with exit code 2 too.
#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include <vector>

#include "arena/cli/commands.h"

namespace {

using arena::cli::Command;
using arena::cli::kExitBadInput;

int run(int argc, char** argv) {
  CLI::App app{"Deterministic, headless RoboCup Small-Size (2004) simulation harness.", "arena"};
  app.require_subcommand(1);
  const std::vector<Command> commands = {
      arena::cli::add_scenario_command(app),   arena::cli::add_match_command(app),
      arena::cli::add_tournament_command(app), arena::cli::add_ab_command(app),
      arena::cli::add_regret_command(app),     arena::cli::add_merge_command(app),
      arena::cli::add_verify_command(app),     arena::cli::add_frame_command(app),
      arena::cli::add_render_command(app),     arena::cli::add_view_command(app),
      arena::cli::add_bandit_command(app),     arena::cli::add_playbook_command(app),
      arena::cli::add_coverage_command(app),   arena::cli::add_export_ssl_command(app),
      arena::cli::add_branch_command(app),     arena::cli::add_reproduce_command(app),
      arena::cli::add_sweep_command(app)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);
    std::cerr << "arena: error: " << e.what() << "\nRun 'arena --help' for usage.\n";
    return kExitBadInput;
  }
  for (const Command& command : commands) {
    if (command.app->parsed()) return command.run();
  }
  return kExitBadInput;
}

// Output that could not be written (a full disk, `> /dev/full`, a closed pipe) is an error, not a
// success: the exit code says so.
int with_output_checked(int code) {
  std::cout.flush();
  if (std::cout) return code;
  std::cerr << "arena: error: cannot write to standard output\n";
  return code == 0 ? kExitBadInput : code;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return with_output_checked(run(argc, argv));
  } catch (const std::exception& e) {
    std::cerr << "arena: internal error: " << e.what() << "\n";
  } catch (...) {
    std::cerr << "arena: internal error\n";
  }
  return arena::cli::kExitInternal;
}
