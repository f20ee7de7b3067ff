// The game-quality figures (game_quality.h) on the HTML pages: one match's figures per team
// (match_html_report.h), and over many matches each team's figures against each opponent and
// over all with their 95 % intervals and n (game_quality_totals.h) for the tournament, A/B and
// regret pages (tournament_html_report.h). The definitions are in docs/log-format.md.
#pragma once

#include <string>
#include <vector>

#include "arena/batch/game_quality_totals.h"
#include "arena/run/game_quality.h"

namespace arena {

// One match: a figure a row, a column per team (`yellow`, `blue`: their titles).
std::string match_quality_html(const GameQuality& quality, const std::string& yellow,
                               const std::string& blue);

// Many matches: a table per team, a figure a row, a column per opponent and one over all.
std::string quality_totals_html(const std::vector<QualityTotals>& totals);

}  // namespace arena
