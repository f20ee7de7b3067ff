// The page of `arena branch` (DIR/branch.html; batch/branch.h): the moment branched from, how
// each team started, the outcome distributions over the seeds with their 95 % Wilson intervals
// (each team scored, who had the ball at the end, the plays that ran), every seed's outcome and,
// for the paired form, A against B with the paired tests. A page of html_document.h: no script,
// and the same result gives the same bytes.
#pragma once

#include <string>

#include "arena/batch/branch.h"

namespace arena {

std::string branch_html(const BranchResult& result, const std::string& command);

}  // namespace arena
