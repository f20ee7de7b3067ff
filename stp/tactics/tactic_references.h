// Where a tactic line names other roles (paper, section 5.2.3: `pass 3`, `shoot Deflect 2`,
// `mark 0 shot` name a teammate's role or an opponent role, section 5.2.4), so that the play
// checker can point at a reference that no ROLE or OROLE of the play defines.
#pragma once

#include <string_view>
#include <vector>

namespace stp::tactics {

// The 1-based column of each RoleRef and OpponentRoleRef parameter of the line, in the order of
// the parsed spec's params; empty for a line that does not parse. (tactic_parser.cpp)
std::vector<int> role_reference_columns(std::string_view line);

}  // namespace stp::tactics
