// `arena playbook check FILE...` and `arena playbook show FILE`: parse and type-check plays and
// playbooks, or print them in canonical form (playbook_cli.h).
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "arena/cli/commands.h"
#include "arena/cli/playbook_cli.h"

namespace arena::cli {

namespace {

struct PlaybookOptions {
  CLI::App* check = nullptr;
  std::vector<std::string> check_files;
  bool coverage = false;
  std::string show_file;
};

int print_playbook_result(const PlaybookCommandResult& r) {
  std::cout << r.out;
  std::cerr << r.err;
  if (!r.ok) return kExitBadInput;
  return r.holes ? 1 : 0;
}

int run_playbook_command(const PlaybookOptions& options) {
  if (options.check->parsed()) {
    return print_playbook_result(check_playbook_files(
        {options.check_files.begin(), options.check_files.end()}, options.coverage));
  }
  return print_playbook_result(show_playbook_file(options.show_file));
}

}  // namespace

Command add_playbook_command(CLI::App& app) {
  auto options = std::make_shared<PlaybookOptions>();
  CLI::App* playbook = app.add_subcommand("playbook", "Check or print plays and playbooks.");
  playbook->require_subcommand(1);
  options->check = playbook->add_subcommand(
      "check", "Parse and type-check play (.play, .ply) and playbook (.playbook, .plb) files.");
  options->check->add_option("files", options->check_files, "Play or playbook files")->required();
  options->check->add_flag("--coverage", options->coverage,
                           "Also fail (exit 1) when a playbook has a game state where no play "
                           "applies (arena coverage)");
  CLI::App* show =
      playbook->add_subcommand("show", "Print a play (or a playbook's plays) in canonical form.");
  show->add_option("file", options->show_file, "Play or playbook file")->required();
  return {playbook, [options] { return run_playbook_command(*options); }};
}

}  // namespace arena::cli
