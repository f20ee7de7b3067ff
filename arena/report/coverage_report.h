// What `arena coverage` prints and writes besides coverage.json (playbook_coverage.h): a terminal
// summary (the holes, the plays that never apply, the crowded states, each play's share of the
// states), and an HTML page with one field map per referee situation and ball owner, each cell
// coloured by how many plays apply there, holes in red.
#pragma once

#include <string>

#include <optional>

#include "arena/batch/log_coverage.h"
#include "arena/batch/playbook_coverage.h"

namespace arena {

std::string coverage_summary(const CoverageResult& result);
// The same over logged matches, weighted by time.
std::string log_coverage_summary(const LogCoverage& logs);
std::string coverage_html(const CoverageResult& result, const std::optional<LogCoverage>& logs,
                          const std::string& command);

}  // namespace arena
