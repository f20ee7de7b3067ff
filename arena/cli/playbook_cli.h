// `arena playbook check FILE...` and `arena playbook show FILE`: parse play
// files (`.play`) and playbooks (`.playbook`), type-check every tactic and predicate, and report
// one line per play, or the errors with file, line and column. Text in, text out, so the CLI
// and the tests share it.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace arena {

struct PlaybookCommandResult {
  std::string out;  // for stdout
  std::string err;  // for stderr
  bool ok = true;   // every file valid
};

PlaybookCommandResult check_playbook_files(const std::vector<std::filesystem::path>& files);
// The play in canonical form (a playbook: each of its plays, with its weight as a comment).
PlaybookCommandResult show_playbook_file(const std::filesystem::path& file);

}  // namespace arena
