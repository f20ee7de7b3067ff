// A tactic line of the play language (paper, Table 2 and section 5.2.3), parsed and typed:
// `shoot A`, `defend_point {-1400 250} 0 700`, `pass 3`, `mark 0 from_shot`,
// `dribble_to_shoot { R { B 1100 800 } { B 700 800 } 300 }`. The parser checks the line
// against each tactic's signature (signature table in tactic_parser.cpp) and converts the play
// language's units to SI: distances and coordinates in millimetres, angles in degrees, speeds
// in mm/s and deg/s. A spec that parsed always makes a tactic (make_tactic).
//
// Coordinates: `{x y}` absolute and `{B x y}` relative to the ball, team frame. The play
// language issue extends the coordinate forms (side-dependent axes); tactics take Coordinate
// values and do not change.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "stp/tactics/tactic.h"
#include "stp/tactics/tactic_params.h"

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

struct TacticParseError {
  int column = 1;  // 1-based, where the problem starts
  std::string message;
};

struct TacticParse {
  std::optional<TacticSpec> spec;
  std::optional<TacticParseError> error;  // set exactly when spec is not
};

// Parses one tactic line (no comment, no newline).
TacticParse parse_tactic_line(std::string_view line);
// The line in canonical form (millimetres and degrees), which parses back to the same spec.
std::string to_string(const TacticSpec& spec);
// The tactic names of Table 2, in the table's order, then the arena's additions.
std::vector<std::string_view> tactic_names();
std::unique_ptr<Tactic> make_tactic(const TacticSpec& spec);
// The spec with its non-dynamic side-dependent coordinates bound to the sides `belief` gives
// (Coordinate::bound): what a play does when a tactic starts.
TacticSpec bind_sides(const TacticSpec& spec, const world::Belief& belief);

}  // namespace stp::tactics
