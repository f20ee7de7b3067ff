// A parameter sweep by tournament (`arena sweep`, docs/sweep.md; paper, section 6.3): every
// candidate of the spec's design (sweep_design.h) is the spec's team config with the swept
// parameters set, and plays as a paired comparison against the unchanged config: the base and
// every candidate meet every opponent on the same seeds with both colours, so candidate k's
// match i and the base's match i differ only in the parameters. It runs as one tournament
// (tournament.h: the journal, --jobs, --resume and --shard, byte-identical across --jobs) with
// the teams named "base", "c01", "c02", ... and the opponents by their files' stems.
//
// The report ranks the candidates by the paired mean goal difference (candidate - base) over
// all opponents (ties by the lower Wilcoxon p, then by candidate order), with its 95 % bootstrap
// interval and Wilcoxon's p, the verdicts decided after
// Holm's correction over the candidates (statistics.h, holm_adjust: with 20 candidates, one
// would pass at 5 % by chance alone); each candidate's comparison is `arena ab`'s (ab.h) with
// the base as A and the candidate as B. It ranks them also by each of the four game-quality
// targets (game_quality_totals.h; fewer stuck balls and fouls, more restarts ready and passes
// completed, are better). The best candidate is the top-ranked one when its mean difference is
// above zero, and otherwise the unchanged config; DIR/best_team.json is its team config file.
//
// DIR holds the tournament's files (results.jsonl, match.json, standings.json) and
//   candidates/<name>.json  each candidate's team config file (what the replay commands load)
//   sweep.json              the report (to_json)
//   best_team.json          the best config, a team config file that `arena match` loads
//   report.html             the HTML page (sweep_html_report.h)
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "arena/batch/ab.h"
#include "arena/batch/game_quality_totals.h"
#include "arena/batch/sweep_spec.h"
#include "arena/batch/tournament_spec.h"

namespace arena {

inline constexpr std::string_view kSweepBase = "base";

struct SweepCandidate {
  std::string name;            // "c01"
  std::vector<double> values;  // one per axis
};

struct SweepPlan {
  SweepSpec spec;
  std::vector<SweepCandidate> candidates;
  std::vector<double> base_values;  // the unchanged config's value of each axis
  Json base_json;                   // the team config file as written
  TournamentSpec tournament;        // teams: base, the candidates, the opponents
};

// Loads the team and the opponents and builds every candidate's config. Candidate k's team
// path is `out_dir`/candidates/<name>.json, which write_candidate_files writes. Errors name the
// spec file (a candidate that breaks a hysteresis pair, an opponent named like a candidate).
Result<SweepPlan> plan_sweep(const SweepSpec& spec, const std::filesystem::path& out_dir);

// Candidate k's team config file (nullopt: the base) as it is to be read from `folder`: the base
// file's keys, its playbook path made relative to `folder`, and its "parameters" with the
// candidate's values set.
Json candidate_team_json(const SweepPlan& plan, std::optional<std::size_t> k,
                         const std::filesystem::path& folder);
std::optional<InputError> write_candidate_files(const SweepPlan& plan,
                                                const std::filesystem::path& out_dir);

struct SweepResult {
  std::string name;
  std::vector<double> values;
  AbComparison paired;  // A = base, B = the candidate, over all opponents
  double p_holm = 1.0;  // Wilcoxon's p after Holm over the candidates
  Verdict verdict = Verdict::kNoDifference;
  std::vector<QualityFigure> quality;  // the candidate's, over all its matches
};

// One game-quality target: the teams (the base among them) best first.
struct QualityRanking {
  std::string figure;
  bool lower_is_better = false;
  std::vector<std::pair<std::string, QualityFigure>> order;  // team, its figure
};

struct SweepReport {
  std::vector<std::string> keys;
  std::vector<double> base_values;
  std::vector<QualityFigure> base_quality;
  std::vector<SweepResult> candidates;  // in candidate order
  std::vector<std::size_t> ranking;     // indices into candidates, best first
  std::vector<QualityRanking> quality_rankings;
  std::optional<std::size_t> best;  // none: no candidate beat the base on average
  int missing_pairs = 0;
  int matches = 0;  // journal lines used
};

SweepReport sweep_report(const SweepPlan& plan, const std::vector<Json>& entries);
Json to_json(const SweepReport& report);
std::string format_sweep(const SweepReport& report);

}  // namespace arena
