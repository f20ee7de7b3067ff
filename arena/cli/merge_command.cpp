// `arena merge DIR... --out DIR [--junit F] [--partial]`: merges the shard folders of one
// tournament (tournament_cli.h); all its shards, unless --partial.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "arena/cli/commands.h"
#include "arena/cli/tournament_cli.h"

namespace arena::cli {

namespace {

struct MergeOptions {
  std::vector<std::string> dirs;
  std::string out;
  std::string junit;
  bool partial = false;
};

}  // namespace

Command add_merge_command(CLI::App& app) {
  auto options = std::make_shared<MergeOptions>();
  CLI::App* merge = app.add_subcommand("merge", "Merge shard folders of one tournament.");
  merge->add_option("dirs", options->dirs, "Shard output folders")->required();
  merge->add_option("--out", options->out, "Folder for the merged journal and standings")
      ->required();
  merge->add_option("--junit", options->junit, "Also write a JUnit XML summary to this file");
  merge->add_flag("--partial", options->partial,
                  "Merge even when shards are missing (standings over part of the matches)");
  return {merge, [options] {
            return merge_command(options->dirs, options->out, options->junit, std::cout, std::cerr,
                                 options->partial);
          }};
}

}  // namespace arena::cli
