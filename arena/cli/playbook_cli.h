// `arena playbook check FILE...` and `arena playbook show FILE`: parse play
// files (`.play`) and playbooks (`.playbook`), type-check every tactic and predicate, and report
// one line per play, or the errors with file, line and column. Text in, text out, so the CLI
// and the tests share it.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace arena {

struct PlaybookCommandResult {
  std::string out;     // for stdout
  std::string err;     // for stderr
  bool ok = true;      // every file valid
  bool holes = false;  // --coverage found a game state where no play applies (exit 1)
};

// With `coverage`, every playbook that parses is also checked for holes (playbook_coverage.h): a
// game state where no play applies makes the result not ok, each hole situation listed.
PlaybookCommandResult check_playbook_files(const std::vector<std::filesystem::path>& files,
                                           bool coverage = false);
// `arena coverage PLAYBOOK --out DIR [--logs DIR...]`: coverage.json and coverage.html in DIR,
// the summary on stdout (with the logs' game states, weighted by time, when logs are given); ok
// unless the playbook does not load or DIR cannot be written (a hole is a finding, not an error:
// `playbook check --coverage` gates on holes).
PlaybookCommandResult coverage_of_playbook(const std::filesystem::path& file,
                                           const std::filesystem::path& out_dir, double cell_m,
                                           int many, const std::vector<std::filesystem::path>& logs,
                                           const std::string& command);
// The play in canonical form (a playbook: each of its plays, with its weight as a comment).
PlaybookCommandResult show_playbook_file(const std::filesystem::path& file);

}  // namespace arena
