// Skill transition statistics (paper, section 6.2 and Table 11): every transition counted by
// (skill, cause, next skill), printable as Table 11: columns Skill, Cause, Transition, Count,
// Percent, the percent of the transitions out of that skill, the skill's name on its first row
// only. Rows are ordered by skill, then cause, then next skill, in the enums' order (the order
// of Table 11). Counts merge (per robot into a team's sum, per match into a tournament's), and
// rows() gives the table as plain values for JSON (the arena's reports serialise them).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "stp/skills/cause.h"
#include "stp/skills/skill.h"

namespace stp::skills {

struct TransitionRow {
  Skill skill = Skill::kStop;
  Cause cause = Cause::kCommand;
  Skill to = Skill::kStop;
  std::int64_t count = 0;
  double percent = 0.0;         // of all transitions out of `skill`
  bool first_of_skill = false;  // the row that prints the skill's name
  bool operator==(const TransitionRow&) const = default;
};

class TransitionStats {
 public:
  void add(Skill from, Cause cause, Skill to, std::int64_t count = 1);
  void merge(const TransitionStats& other);

  std::int64_t count(Skill from, Cause cause, Skill to) const;
  std::int64_t total_from(Skill from) const;
  std::int64_t total() const;
  bool empty() const { return counts_.empty(); }

  std::vector<TransitionRow> rows() const;
  // Table 11 as text: a header line, then one line per row; columns left-aligned (Count and
  // Percent right-aligned), separated by two spaces; percent with two decimals ("62.39%").
  std::string table() const;

  bool operator==(const TransitionStats&) const = default;

 private:
  using Key = std::tuple<Skill, Cause, Skill>;
  std::map<Key, std::int64_t> counts_;  // ordered: rows come out in Table 11's order
};

}  // namespace stp::skills
