// The one-screen result of a match on the terminal: teams, score and goals,
// for each team with a playbook its plays (how many, their results, the most selected), each
// team's game-quality figures (game_quality.h) and the match's stuck balls and restarts, each
// team's perception error, the time taken with the real-time factor, the digest and where the
// files are, the last line naming the HTML report (match_html_report.h). Everything here is
// read from the summary, so it says what summary.json says. Also the command line that replays a
// match, for the HTML report.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "arena/run/match.h"
#include "arena/run/match_summary.h"

namespace arena {

std::string match_result_text(const MatchSetup& setup, const MatchSummary& summary,
                              const std::filesystem::path& out_dir);

// `arena match --yellow Y --blue B --config CONFIG --seed N`: the teams' config files as they were
// opened and `config`, a match config file with everything the match was played with (the half
// length included), e.g. the DIR/match.json that run_match_to_dir writes.
std::string match_replay_command(const MatchSetup& setup, std::uint64_t seed,
                                 const std::filesystem::path& config);

}  // namespace arena
