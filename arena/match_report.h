// The one-screen result of a match on the terminal (issue 5, section 5): teams, score and goals,
// for each team with a playbook its plays (how many, their results, the most selected), each
// team's perception error, the time taken with the real-time factor, the digest and where the
// files are. Everything here is read from the summary, so it says what summary.json says.
#pragma once

#include <filesystem>
#include <string>

#include "arena/log.h"
#include "arena/match.h"

namespace arena {

std::string match_result_text(const MatchSetup& setup, const MatchSummary& summary,
                              const std::filesystem::path& out_dir);

}  // namespace arena
