// The reproduction of the paper's results (`arena reproduce`, paper section 6): each figure's
// scenario (paper_claims.h) run over a set of seeds, its criterion judged in every run (the
// scenario's "expect" section, expect.h), with the success rate and its Wilson interval, the
// sequence's time (median and range over the runs that met it) and a verdict; Table 11 of one
// full match beside the paper's; and the verdict rules, stated with each result:
//  - a figure: reproduced when the success rate reaches the claim's target, partly when some
//    seeds meet the criterion, not when none does;
//  - Table 11: reproduced when every transition of the paper's table occurs in the match and the
//    loop monitor reports no loop; partly when at least half of them occur; else not.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "arena/batch/paper_claims.h"
#include "arena/batch/statistics.h"
#include "arena/io/json_reader.h"
#include "arena/run/match_summary.h"
#include "arena/run/scenario.h"

namespace arena {

enum class ClaimVerdict { kReproduced, kPartly, kNot };
const char* to_string(ClaimVerdict v);  // "reproduced", "partly", "not"

// One run of a figure's scenario.
struct ClaimRun {
  std::uint64_t seed = 0;
  bool met = false;
  double duration_s = 0.0;     // of the criterion's sequence, when met
  std::vector<double> step_s;  // each step's time, when met
  std::string log_digest;
};

struct ClaimResult {
  FigureClaim claim;
  std::string criterion_description;  // the scenario's own words
  std::vector<ClaimRun> runs;         // by seed
  int met = 0;
  std::optional<Interval> wilson;  // 95 %
  std::optional<double> median_s, min_s, max_s;
  ClaimVerdict verdict = ClaimVerdict::kNot;
  std::string verdict_rule;
  // The first run that met the criterion, by index into runs: its frames are drawn.
  std::optional<std::size_t> shown;
};

// Judges the runs of one claim (rate, interval, times, verdict).
ClaimResult judge_claim(const FigureClaim& claim, std::string description,
                        std::vector<ClaimRun> runs);

// A run's result for the claim's criterion, from its summary (not met when it has none).
ClaimRun claim_run(const MatchSummary& summary, const std::string& criterion);

// Runs `scenario` on each seed with up to `jobs` threads, each run into dir/seed-N
// (log.jsonl, summary.json); the summaries in seed order. The error names the folder.
Result<std::vector<MatchSummary>> run_seeds(const Scenario& scenario,
                                            const std::vector<std::uint64_t>& seeds, int jobs,
                                            const std::filesystem::path& dir);

// Table 11 of a match beside the paper's: one row per paper row and per further transition the
// arena counted.
struct Table11Row {
  std::string skill, cause, transition;
  std::optional<std::int64_t> paper_count;
  std::optional<double> paper_percent;
  std::int64_t count = 0;
  double percent = 0.0;  // of the arena's transitions out of the skill
};
struct Table11Result {
  std::vector<Table11Row> rows;
  int paper_rows_seen = 0;  // paper rows with a count > 0 in the match
  int paper_rows = 0;
  int loops = 0;  // loops the team's monitors reported
  ClaimVerdict verdict = ClaimVerdict::kNot;
  std::string verdict_rule;
};
// `team` names the acting team (its "skills" entry in the summary).
Table11Result table_11(const MatchSummary& match, sim::wire::TeamColour team);

Json to_json(const ClaimResult& r);
Json to_json(const Table11Result& t);

}  // namespace arena
