// `arena verify DIR [--sample N] [--junit F]`: re-plays a sample of a tournament's matches and
// checks their log digests (tournament_cli.h).
#include <iostream>
#include <memory>
#include <string>

#include "arena/cli/commands.h"
#include "arena/cli/tournament_cli.h"

namespace arena::cli {

namespace {

struct VerifyOptions {
  std::string dir;
  int sample = 3;
  std::string junit;
};

}  // namespace

Command add_verify_command(CLI::App& app) {
  auto options = std::make_shared<VerifyOptions>();
  CLI::App* verify = app.add_subcommand(
      "verify", "Re-play a sample of a tournament's matches and check their log digests.");
  verify->add_option("dir", options->dir, "Tournament output folder")->required();
  verify->add_option("--sample", options->sample, "Matches to re-play (default 3)");
  verify->add_option("--junit", options->junit,
                     "Also write a JUnit XML summary to this file (a case per re-played match)");
  return {verify, [options] {
            return verify_command(options->dir, options->sample, options->junit, std::cout,
                                  std::cerr);
          }};
}

}  // namespace arena::cli
