// A match played into a folder with its reports beside its log: the match (match.h) runs as
// a scenario, then the folder gets the resolved match config and the one-page HTML report
// (match_html_report.h) whose replay command (match_report.h) reads that config back.
#pragma once

#include <cstdint>
#include <filesystem>

#include "arena/io/json_reader.h"
#include "arena/log/log_compression.h"
#include "arena/run/match.h"
#include "arena/run/match_summary.h"

namespace arena {

// Plays the match into a folder: DIR/log.jsonl (DIR/log.jsonl.zst when compressed),
// DIR/summary.json, DIR/match.json (the resolved match config, which the replay command reads),
// DIR/view.html (the replay page, replay_page.h) and DIR/report.html, which links to it.
Result<MatchSummary> run_match_to_dir(const MatchSetup& setup, std::uint64_t seed,
                                      const std::filesystem::path& out_dir,
                                      LogCompression compression = LogCompression::kNone);

}  // namespace arena
