// Per-team totals over a tournament journal's matches, for the HTML
// reports: each team's skill transitions summed over its matches as the paper's Table 11
// (section 6.2), its perception errors averaged over its matches, its play usage in the form of
// Tables 9 and 10 (section 5.4: each play's selections summed, its share of the team's
// selections, its final weight averaged over the matches) and its play results counted.
//
// Read from the journal lines alone (match_record.h): a team's side of a line is found by its
// name under "yellow" or "blue", and lines with an "error" are left out. A line without a key
// (one written before the key existed) adds nothing to that part, and a team's part is empty
// when none of its lines had it. A mirror match (a team against itself) counts both sides.
//
// Table 11 order: rows by skill, then cause, then transition, each in the order of the enums
// (stp/skills/skill.h, cause.h; the order of Table 11), names that are not known last,
// alphabetically; a row's percent is of all transitions out of its skill.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "arena/io/json_reader.h"
#include "stp/skills/transition_stats.h"

namespace arena {

struct TransitionTotal {
  std::string skill;
  std::string cause;
  std::string to;
  std::int64_t count = 0;
  double percent = 0.0;         // of the transitions out of `skill`, 0 to 100
  bool first_of_skill = false;  // the row that prints the skill's name
  bool operator==(const TransitionTotal&) const = default;
};

// Table 11's rows (stp/skills/transition_stats.h) with their names.
std::vector<TransitionTotal> transition_totals(const stp::skills::TransitionStats& stats);
// [skill, cause, transition, count] rows of several matches summed into Table 11; malformed rows
// and rows naming a skill or cause this program does not know are skipped.
std::vector<TransitionTotal> sum_transitions(const std::vector<const Json*>& tables);

struct PerceptionMean {
  int matches = 0;
  double ball_mm = 0.0;  // RMS ball position error while seen, mean over matches
  double ball_seen_fraction = 0.0;
  double own_mm = 0.0;
  double opponents_mm = 0.0;
};

struct PlayTotal {
  std::string play;
  int selections = 0;              // summed over the matches
  double selection_percent = 0.0;  // of the team's selections, 0 to 100
  double mean_weight = 0.0;        // final weight, mean over the matches that list the play
};

struct TeamTotals {
  std::string team;
  int matches = 0;
  std::string rule;  // the adaptation rule of its first line with plays
  std::vector<TransitionTotal> transitions;
  std::optional<PerceptionMean> perception;
  std::vector<PlayTotal> plays;  // in the order the plays are first listed (playbook order)
  // Play results: succeeded, completed, aborted, failed (stp/plays/play.h's order).
  std::array<int, 4> results{};
};

// The totals of each team named in `teams`, in that order.
std::vector<TeamTotals> team_totals(const std::vector<Json>& entries,
                                    const std::vector<std::string>& teams);

}  // namespace arena
