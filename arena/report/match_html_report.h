// The HTML report of `arena match`: DIR/report.html beside summary.json, from the same summary: the
// score and the goal times, each team's plays with their results (play records, paper section 5.3),
// its Tables 9 and 10 at half time and at the end (section 5.4), its skill transitions as Table 11
// (section 6.2, summed over the robots), each team's perception errors and game-quality figures
// (game_quality_html.h), the referee's decisions, and the command line that replays the match with
// the same log; and, when the match's replay page is given, a link to it (replay_page.h).
#pragma once

#include <string>

#include "arena/run/match.h"
#include "arena/run/match_summary.h"

namespace arena {

// `view`: the replay page's address relative to the report (empty: none).
std::string match_html(const MatchSetup& setup, const MatchSummary& summary,
                       const std::string& replay, const std::string& view = "");

}  // namespace arena
