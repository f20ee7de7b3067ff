// The names of the play language's state predicates (paper, section 5.2.1 and Table 6), for the
// plays parser: each predicate's canonical name, its arity and the kind of its parameter.
// Lookup accepts every spelling the paper uses: Table 6 prints dots for underscores
// (`ball.their.side`), Table 7 writes `in_their_corner` for `ball_in_their_corner`; it also
// accepts the short names of the CMDragons'02 play files (`their_side`, `our_side`, `midfield`,
// `in_our_corner`, `n_opponents_our_side`). Case does not matter.
//
// Parameters are SI in a PredicateCall: the plays parser turns a distance from the play file's
// millimetres into metres (`ball_x_gt 500` is arg 0.5); a count is a whole number.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace stp::world {

enum class PredicateId {
  kOffense,
  kDefense,
  kTheirBall,
  kOurBall,
  kLooseBall,
  kBallTheirSide,
  kBallOurSide,
  kBallMidfield,
  kBallInOurCorner,
  kBallInTheirCorner,
  kNOpponentsOurSide,  // N: at least N opponents in our half
  kOurKickoff,
  kTheirKickoff,
  kOurFreekick,  // direct or indirect
  kTheirFreekick,
  kOurPenalty,
  kTheirPenalty,
  kBallXGt,  // X: ball x > X (towards their goal)
  kBallXLt,
  kBallAbsYGt,  // Y: |ball y| > Y
  kBallAbsYLt,
};

enum class ParamKind {
  kNone,
  kDistance,  // metres (millimetres in a play file)
  kCount,     // a whole number
};

struct PredicateSpec {
  PredicateId id = PredicateId::kOffense;
  std::string_view name;  // canonical: lower case with underscores
  int arity = 0;          // 0 or 1
  ParamKind param = ParamKind::kNone;
  bool operator==(const PredicateSpec&) const = default;
};

// One use of a predicate in a play: `arg` is SI (see above) and 0 for a parameterless one.
struct PredicateCall {
  PredicateId id = PredicateId::kOffense;
  double arg = 0;
  bool operator==(const PredicateCall&) const = default;
};

// Every predicate, in PredicateId order.
std::span<const PredicateSpec> predicate_specs();
const PredicateSpec& predicate_spec(PredicateId id);
// By any accepted spelling; nullopt for a name that is no predicate.
std::optional<PredicateSpec> find_predicate(std::string_view name);
// The canonical names, in PredicateId order (for "did you mean" messages).
std::vector<std::string_view> predicate_names();
// "offense", "ball_x_gt 0.5", "nopponents_our_side 2": a call as the log shows it (SI).
std::string describe(const PredicateCall& call);

}  // namespace stp::world
