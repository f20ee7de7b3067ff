// `arena tournament [SPEC.json] [--out DIR] [--jobs N] [--shard K/N] [--resume] [--logs ...]
// [--junit F]`: plays every match of a tournament spec, the built-in default without one
// (tournament_cli.h).
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <memory>

#include "arena/cli/commands.h"
#include "arena/cli/tournament_cli.h"

namespace arena::cli {

namespace {

// Where playbooks/ is for the built-in tournament: the current folder when it has one (the
// repository's root, as scripts/run starts), else the source tree this program was built from.
std::filesystem::path default_root() {
  if (std::filesystem::exists("playbooks/teams")) return ".";
  return STP_ARENA_SOURCE_ROOT;
}

}  // namespace

Command add_tournament_command(CLI::App& app) {
  auto flags = std::make_shared<TournamentFlags>();
  CLI::App* tournament =
      app.add_subcommand("tournament",
                         "Play every match of a tournament spec (the built-in default without one) "
                         "in parallel; resumable, shardable.");
  tournament->add_option("spec", flags->spec, "Tournament spec JSON (default: built in)");
  tournament->add_option("--out", flags->out,
                         "Output folder (default: runs/tournaments/<spec name>)");
  tournament->add_option("--jobs", flags->jobs, "Worker threads (default: the cores)");
  tournament->add_option("--shard", flags->shard,
                         "Play only slice K of N (K/N): the matches whose index mod N is K-1");
  tournament->add_flag("--resume", flags->resume,
                       "Continue the journal in --out, skipping the matches already in it");
  tournament->add_option("--logs", flags->logs,
                         "Per-match logs in DIR/logs: none (default), all, failures");
  tournament->add_option("--log-compress", flags->log_compress,
                         "Kept logs as none (.jsonl) or zstd (.jsonl.zst); default: zstd for "
                         "--logs all, none for --logs failures");
  tournament->add_option("--junit", flags->junit,
                         "Also write a JUnit XML summary (a case per match) to this file");
  return {tournament, [flags] {
            flags->terminal = ::isatty(STDOUT_FILENO) == 1;
            flags->default_root = default_root();
            return tournament_command(*flags, std::cout, std::cerr);
          }};
}

}  // namespace arena::cli
