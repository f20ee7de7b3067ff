// Playbooks (paper, section 5.4; DESIGN.md section 6): the plays a team may choose from, each with
// its starting weight. A playbook file (`*.playbook`) has one entry per line,
//
//   <weight> <play>
//
// where <play> is a play file relative to the playbook's folder (`naive_offense.play`,
// `offense/deep.play`) or the name of a play (`Two Attackers, Pass`: the rest of the line),
// looked up among the `*.play` and `*.ply` files of the playbook's folder. `#` starts a comment.
// Weights are positive numbers. Every error names the playbook (or the play file) with its line
// and column.
//
// The CMDragons'02 playbooks (`*.plb`) have the same lines, `<weight><TAB><stem>`, where <stem>
// names the play file <stem>.ply beside the playbook; `# 1<TAB>x` comments a play out. A line
// naming a play that is not there is an error at that line, and the other lines are still read.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "stp/plays/language/play_parser.h"
#include "stp/plays/play.h"
#include "stp/world/predicates.h"

namespace stp::plays {

struct PlaybookEntry {
  double weight = 1.0;
  Play play;
  std::string source;  // the play file it came from
  bool operator==(const PlaybookEntry&) const = default;
};

struct Playbook {
  std::string name;  // the file's stem
  std::vector<PlaybookEntry> entries;
  bool operator==(const Playbook&) const = default;
};

struct PlaybookParse {
  std::optional<Playbook> playbook;
  std::vector<ParseError> errors;  // empty exactly when playbook is set
};

PlaybookParse load_playbook(const std::filesystem::path& path);
// Registers every predicate call of the playbook's plays (their APPLICABLE and DONE lines) with
// the team's predicates, so that each call's hysteresis runs from the first frame and reading a
// predicate while choosing or running a play changes nothing (predicates.h).
void watch_predicates(const Playbook& playbook, world::Predicates& predicates);

}  // namespace stp::plays
