// The HTML report of `arena regret` (issue 6, sections 4 and 5; paper section 5.4, Tables 9 and
// 10): DIR/report.html. Per opponent: the fixed-play baselines (mean reward per selection with
// its bootstrap interval), a line plot of each rule's regret curve with its 95 % band against
// the best fixed play, and per rule a line plot of each offensive play's weight against the
// number of offensive selections (mean over the runs), its Tables 9 and 10 at half time and at
// the end, and its ranking of the plays; then whether the ranking differs between the opponents
// (the paper's point: different opponents need different plays), each team's game-quality
// figures with their intervals (game_quality_html.h), and the per-match rows with
// their replay commands (tournament_html_report.h).
#pragma once

#include <string>
#include <vector>

#include "arena/regret.h"
#include "arena/tournament_html_report.h"

namespace arena {

std::string regret_html(const TournamentHtmlInput& input,
                        const std::vector<OpponentRegret>& report);

}  // namespace arena
