// The tables the HTML reports share, laid out as the paper prints them:
// Tables 9 and 10 (section 5.4: Play, weight, Sel, Sel %), Table 11 (section 6.2: Skill, Cause,
// Transition, Count, Percent, the skill's name in bold on its first row only), and the league
// standings of standings.h with their intervals.
#pragma once

#include <string>
#include <vector>

#include "arena/batch/regret.h"
#include "arena/batch/standings.h"
#include "arena/report/team_totals_report.h"

namespace arena {

// Tables 9 and 10: weight with three decimals, selections as counts (one decimal when they are
// means over runs), selection percent with one decimal.
std::string usage_table_html(const std::vector<TableRow>& rows, const std::string& caption);

// Table 11.
std::string transition_table_html(const std::vector<TransitionTotal>& rows,
                                  const std::string& caption);

// The teams' table (rank, team, P, W, D, L, GF, GA, GD, Pts, mean GD with its bootstrap
// interval, win % with its Wilson interval) and the pairings' table (from team A's view).
std::string standings_table_html(const Standings& standings);
std::string pairings_table_html(const Standings& standings);

}  // namespace arena
