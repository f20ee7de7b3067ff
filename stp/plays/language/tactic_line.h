// A tactic line of the play language (paper, Table 2 and section 5.2.3), read and printed:
// `shoot A`, `defend_point {-1400 250} 0 700`, `pass 3`, `mark 0 from_shot`,
// `dribble_to_shoot { R { B 1100 800 } { B 700 800 } 300 }`. The line is checked against its
// tactic's declared signature (stp/tactics/tactic_registry.h) and the play language's units
// are converted to SI: distances and coordinates in millimetres, angles in degrees, speeds in
// mm/s and deg/s. A spec that parsed always makes its tactic (tactics::make_tactic).
//
// Coordinates: `{x y}` absolute and `{B x y}` relative to the ball, team frame, with the
// side-dependent axes of stp/tactics/tactic_params.h.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "stp/tactics/tactic_spec.h"

namespace stp::plays {

struct TacticParseError {
  int column = 1;  // 1-based, where the problem starts
  std::string message;
};

struct TacticParse {
  std::optional<tactics::TacticSpec> spec;
  std::optional<TacticParseError> error;  // set exactly when spec is not
};

// Parses one tactic line (no comment, no newline).
TacticParse parse_tactic_line(std::string_view line);
// The line in canonical form (millimetres and degrees), which parses back to the same spec.
std::string to_string(const tactics::TacticSpec& spec);
// Where a tactic line names other roles (section 5.2.3: `pass 3`, `shoot Deflect 2`, `mark 0
// shot` name a teammate's role or an opponent role, section 5.2.4), so that the play checker
// can point at a reference that no ROLE or OROLE of the play defines: the 1-based column of
// each RoleRef and OpponentRoleRef parameter, in the order of the parsed spec's params; empty
// for a line that does not parse.
std::vector<int> role_reference_columns(std::string_view line);

}  // namespace stp::plays
