// A play as the play language describes it (paper, section 5.2 and Tables 5, 7, 8): its name,
// when it applies (a DNF over the predicates of Table 6), when it ends and with which result,
// its timeout, its opponent roles and its four roles, each a sequence of tactics (Table 2).
// A plain value produced by the parser (play_parser.h) from a play file; the play executor runs
// it. Distances are already in metres, angles in radians.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "stp/tactics/tactic_spec.h"
#include "stp/world/predicate_registry.h"

namespace stp::plays {

// One predicate of a conjunction, possibly negated (`!offense`).
struct Literal {
  world::PredicateCall call;
  bool negated = false;
  bool operator==(const Literal&) const = default;
};

using Conjunction = std::vector<Literal>;

// The results of section 5.2.2, the input of adaptation (section 5.4).
enum class PlayResult { kSucceeded, kCompleted, kAborted, kFailed };
const char* to_string(PlayResult r);
std::optional<PlayResult> play_result_from(std::string_view word);

struct DoneCondition {
  PlayResult result = PlayResult::kAborted;
  Conjunction when;
  bool operator==(const DoneCondition&) const = default;
};

// How an opponent role is filled (section 5.2.4), each from the opponents not yet taken. The last
// six are CMDragons'02's (soccer/play.cc); all but `goalie` leave the opponent in their defense
// area (their goalie) to the others.
enum class OpponentCriterion {
  kClosestToBall,     // Table 8
  kClosestToOurGoal,  // the most dangerous attacker
  kClosestToTheirGoal,
  kBestShot,       // the widest open shot at our goal past our robots
  kClosestToShot,  // nearest the line from the ball to their goal: in the way of our shot
  kMostUpfield,    // the smallest x: the deepest toward our goal
  kMostDownfield,  // the largest x
  kGoalie,         // the one in their defense area, else the deepest toward their goal line
  kBestPass,       // nearest the ball of those with at least 14 degrees of our goal open
};
const char* to_string(OpponentCriterion c);
std::optional<OpponentCriterion> opponent_criterion_from(std::string_view word);

struct OpponentRole {
  int index = 0;
  OpponentCriterion criterion = OpponentCriterion::kClosestToBall;
  bool operator==(const OpponentRole&) const = default;
};

struct Role {
  int number = 1;  // as written; roles run in priority order (section 5.2.3)
  std::vector<tactics::TacticSpec> tactics;
  bool operator==(const Role&) const = default;
};

struct Play {
  std::string name;
  std::vector<Conjunction> applicable;  // a disjunction of conjunctions
  std::vector<DoneCondition> done;      // in file order; the first that holds ends the play
  std::optional<double> timeout_s;      // overrides the executor's default; 0: never times out
  bool fixed_roles = false;             // FIXEDROLES: no role switching while the play runs
  // CMDragons'02 `FIXEDROLES 1 2 3 4`: the roles in the order of the release's robot ids. The
  // arena's robots are interchangeable, so the order is checked and kept, and only `fixed_roles`
  // changes the play (docs/play-language.md).
  std::vector<int> fixed_role_order;
  std::vector<OpponentRole> oroles;  // in file order
  std::vector<Role> roles;           // sorted by number
  bool operator==(const Play&) const = default;
};

}  // namespace stp::plays
