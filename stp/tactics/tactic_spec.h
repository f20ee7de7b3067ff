// A tactic as a play names it (paper, Table 2 and section 5.2.3), typed: `shoot A`,
// `defend_point {-1400 250} 0 700`, `pass 3`, `mark 0 from_shot`. The hand-off from the plays
// layer to the tactics layer: the play language (stp/plays/language/) reads a line into a
// TacticSpec, in SI units, and the registry (tactic_registry.h) makes the tactic from it.
//
// Coordinates: `{x y}` absolute and `{B x y}` relative to the ball, team frame, with the
// side-dependent axes of tactic_params.h; tactics take Coordinate values.
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "stp/tactics/tactic_params.h"
#include "stp/world/belief.h"

namespace stp::tactics {

// A keyword parameter, in its canonical spelling (`aim`, `noaim`, `deflect`, `ball`, `our_goal`,
// `their_goal`, `shot`).
struct Keyword {
  std::string word;
  bool operator==(const Keyword&) const = default;
};

using TacticParam = std::variant<double, Coordinate, Region, RoleRef, OpponentRoleRef, Keyword>;

struct TacticSpec {
  std::string name;  // as in Table 2
  std::vector<TacticParam> params;
  bool operator==(const TacticSpec&) const = default;
};

// The spec with its non-dynamic side-dependent coordinates bound to the sides `belief` gives
// (Coordinate::bound): what a play does when a tactic starts.
TacticSpec bind_sides(const TacticSpec& spec, const world::Belief& belief);

}  // namespace stp::tactics
