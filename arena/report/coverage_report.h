// What `arena coverage` prints and writes besides coverage.json (playbook_coverage.h): a terminal
// summary (the holes, the plays that never apply, the crowded states, each play's share of the
// states), and an HTML page with one field map per referee situation and ball owner, each cell
// coloured by how many plays apply there, holes in red.
#pragma once

#include <string>

#include "arena/batch/playbook_coverage.h"

namespace arena {

std::string coverage_summary(const CoverageResult& result);
std::string coverage_html(const CoverageResult& result, const std::string& command);

}  // namespace arena
