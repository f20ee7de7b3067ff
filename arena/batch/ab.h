// The playbook A/B comparison: team A (the baseline) and team B (the
// candidate) each play every opponent on the same seeds with both colour assignments, a paired
// design: match i of A and match i of B differ only in the team, so the paired difference of their
// goal differences measures the change and nothing else. It runs as a tournament (the journal,
// --jobs, --resume of tournament.h) with the teams named "A" and "B" (two versions of one config
// often share a file name) and the opponents by their files' stems.
//
// For each opponent and over all of them: A's and B's mean goal difference, the paired mean
// difference B - A with its 95 % bootstrap interval, win/draw/loss rates, the Wilcoxon
// signed-rank and sign test p-values, and the verdict (statistics.h, compare_paired) with the
// number of seeds that would detect the observed effect. The per-opponent verdicts are decided on
// Wilcoxon's p after Holm's correction over the opponents (statistics.h, holm_adjust): with
// several opponents, 5 % per opponent would find a difference somewhere far more often than 5 %
// of the time. The overall verdict is one test on all pairs and needs no correction. The gate
// (`--gate`, for CI) fails when any opponent's verdict, after the correction, is that B is
// significantly worse than A. The game-quality figures are compared on the same pairs too
// (paired_quality.h), each with its own interval, to judge how the change plays.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "arena/batch/paired_quality.h"
#include "arena/batch/statistics.h"
#include "arena/batch/tournament.h"
#include "arena/batch/tournament_spec.h"
#include "arena/io/json_reader.h"

namespace arena {

struct AbSetup {
  std::filesystem::path a;
  std::filesystem::path b;
  std::vector<std::filesystem::path> opponents;
  std::vector<std::uint64_t> seeds;
  MatchConfig match;
  Json match_json = Json::object();  // the match config as given, with half_s, for replays
};

// The tournament that plays the comparison: teams A, B, then the opponents; pairings (A, O) and
// (B, O) for each opponent O, in that order.
Result<TournamentSpec> ab_spec(const AbSetup& setup);

struct Rates {
  int wins = 0, draws = 0, losses = 0;
  int played() const { return wins + draws + losses; }
};

struct AbComparison {
  std::string opponent;  // "overall" for all opponents together
  PairedComparison paired;
  Rates a, b;
  std::optional<std::int64_t> seeds_needed;  // seeds (each gives 2 pairs per opponent)
  // Wilcoxon's p after Holm over the opponents (the overall's own p: one test, no family).
  double p_corrected = 1.0;
  int family = 1;                            // the tests it was corrected over
  Verdict verdict = Verdict::kNoDifference;  // decided on p_corrected
  std::string verdict_text;                  // the verdict, with the test, W+, p and the pairs
};

struct AbReport {
  std::vector<AbComparison> opponents;
  AbComparison overall;
  int missing_pairs = 0;    // matches of A or B without their partner (failed matches)
  bool gate_fails = false;  // some opponent: A better after the correction
  // The game-quality figures, B - A on the same pairs, per opponent and overall (descriptive:
  // the verdicts and the gate are on the goal difference).
  std::vector<PairedQuality> quality;
};

// The report from a finished comparison's journal entries.
AbReport ab_report(const TournamentSpec& spec, const std::vector<Json>& entries);

Json to_json(const AbReport& report);
std::string format_ab(const AbReport& report);

}  // namespace arena
