// The HTML report of `arena ab`: DIR/report.html. The comparison
// first: a forest plot of the paired mean difference B - A in goal difference with its bootstrap
// interval, per opponent and overall (ab.h, AbReport), and the verdict table with the Wilcoxon
// and sign test p-values, the win/draw/loss rates and the seeds that would detect the observed
// effect; then everything of a tournament's report (tournament_html_report.h) for the matches
// played.
#pragma once

#include <string>

#include "arena/batch/ab.h"
#include "arena/report/tournament_html_report.h"

namespace arena {

// `gate`: whether --gate was given (the page then says whether it passed).
std::string ab_html(const TournamentHtmlInput& input, const AbReport& report, bool gate);

}  // namespace arena
