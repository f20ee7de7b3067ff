// The HTML report of `arena regret` (paper section 5.4, Tables 9 and 10):
// DIR/report.html. Per opponent: the fixed-play baselines (mean reward per selection with its
// bootstrap interval) and the tested verdict on whether a play beats the median play; the rules
// and the oracle compared by rates (selections, reward per selection and per minute, goal
// difference per match, contextual regret per selection, each with its interval over the runs);
// the verdicts of each rule against `none`; a line plot of each rule's contextual regret curve with
// its 95 % band; the applicability contexts the teams met with the oracle's play in each; and per
// rule a plot of each offensive play's weight against match time (mean and 10-90 % band over the
// runs) and its Tables 9 and 10 at half time and at the end. Then the verdicts between the
// opponents (is the best play different; do the rankings of Tables 9 and 10 differ beyond what
// the selection counts explain), each with its test, statistic, p and n; each team's
// game-quality figures (game_quality_html.h) and the per-match rows with their replay commands
// (tournament_html_report.h). Every verdict sentence comes with its test (regret_verdicts.h).
#pragma once

#include <string>

#include "arena/batch/regret.h"
#include "arena/report/tournament_html_report.h"

namespace arena {

std::string regret_html(const TournamentHtmlInput& input, const RegretReport& report);

}  // namespace arena
