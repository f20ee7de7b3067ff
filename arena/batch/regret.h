// The adaptation regret report (paper section 5.4 and Tables 9 and 10): how well
// play-weight adaptation did against an opponent, compared with the best fixed offensive play
// among those that could have been chosen. docs/regret.md has the definitions and formulas.
//
// An offensive play is a playbook entry every one of whose APPLICABLE lines requires `offense`.
// For each offensive play j, a baseline team is the same team with j its only offensive play
// (the other offensive entries removed, all else equal, weights fixed): its matches against the
// opponent give v_j, j's mean reward per selection (the one reward table,
// stp/plays/outcome_reward.h), measured only where j applies, since it is selected exactly then.
// The adaptive team (one per rule with --rules) plays the same seeds and colours; at its t-th
// offensive selection the plays A_t applied (the journal's "applicable") and it chose I_t and
// got reward r_t. The contextual comparator is the best fixed play among those that applied,
// b_t = max_{j in A_t} v_j, so the regret after k selections is
//
//   R_k = sum_{t <= k} (b_t - v_{I_t})    (pseudo-regret: the choice, with the baselines' values)
//   realised regret sum_{t <= k} (b_t - r_t)
//
// (a play that applies only in the corner sets the bar only in the corner). Rules are compared
// by rates, never after different counts: regret and reward per selection, reward per minute of
// match and goal difference per match, each a mean over the runs with its 95 % interval. The
// oracle row is the best fixed play per applicability context in hindsight: b_t at each
// selection. The tested verdicts (regret_verdicts.h): a play better than the median play, the best
// play different between opponents, each rule against `none` paired by seed and colour (Holm over
// the opponents), and Tables 9 and 10's rankings against a null of baseline-matched replays.
// The report also gives each rule's Tables 9 and 10 (mean weight, selections, selection %, at
// half time and at the end) and each offensive play's weight against match time, the mean over
// the runs with a band from the 10th to the 90th percentile of the runs.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "arena/batch/regret_verdicts.h"
#include "arena/batch/statistics.h"
#include "arena/batch/tournament_spec.h"
#include "arena/io/json_reader.h"
#include "stp/plays/adaptation_rule.h"
#include "stp/plays/play_engine.h"

namespace arena {

// The offensive entries of a playbook, by index.
std::vector<std::size_t> offensive_entries(const stp::plays::Playbook& book);

// One run of a team: its offensive selections in order, each with its reward r_t, the
// comparator b_t (the best baseline value among the plays that applied) and the chosen play's
// baseline value v_{I_t}. Selections without a comparator (no applicable play has a baseline
// value, or a journal without "applicable") are left out and counted in `skipped`.
struct SelectionRun {
  std::vector<std::string> plays;
  std::vector<double> rewards;
  std::vector<double> best;
  std::vector<double> chosen;
  int skipped = 0;
};

// The weight of every playbook entry after each play record's updates, by record: the rule
// replayed over the history. The play engine (stp/plays/play_engine.h) keeps no weights in its
// records, so the trajectory is reconstructed here from what it does keep, in the order the
// engine applies the updates: a record's own result when it was credited, then the late result
// a referee outcome credited to it, before the next record's; a record without either leaves the
// weights as they were. The rule's update ignores the random stream, so the replay is exact.
// Empty when the config does not validate.
std::vector<std::vector<double>> weights_after_each_record(
    const stp::plays::AdaptationConfig& adaptation, const stp::plays::Playbook& book,
    const std::vector<stp::plays::PlayRecord>& history);

struct RegretCurve {
  std::vector<double> mean;  // by selection k = 1 .. K
  std::vector<double> low;   // 95 % normal band of the mean
  std::vector<double> high;
  int runs = 0;
};

// The contextual pseudo-regret curve R_k of the runs, up to the shortest run's length (for the
// plot; the rules are compared by the rates of RuleResult).
RegretCurve regret_curve(const std::vector<SelectionRun>& runs);

struct PlayBaseline {
  std::string play;
  int selections = 0;
  double mean_reward = 0.0;
  std::optional<Interval> ci;  // 95 % bootstrap of the mean reward per selection
};

struct TableRow {
  std::string play;
  double weight = 0.0;  // mean over runs
  double selections = 0.0;
  double selection_percent = 0.0;
};

// An offensive play's weight against match time: at each time of `times_s`, the mean over the
// runs and the 10th and 90th percentiles of the runs (type 7).
struct WeightTrajectory {
  std::string play;
  std::vector<double> mean;
  std::vector<double> low;
  std::vector<double> high;
};

// A number measured once per run (match): mean, spread and 95 % normal interval over the runs.
struct RunRate {
  int runs = 0;
  double mean = 0.0;
  std::optional<Interval> ci;  // mean +- 1.96 sd / sqrt(runs), for runs >= 2
};

// A rule against `none` on one per-match number, paired by seed and colour.
struct VersusNone {
  std::string metric;                        // "reward per minute", "goal difference per match"
  PairedComparison paired;                   // a = none, b = the rule
  double p_holm = 1.0;                       // Wilcoxon's p, Holm-corrected over the opponents
  std::optional<std::int64_t> seeds_needed;  // seeds (2 pairs each) for the observed effect
  TestVerdict verdict;
};

struct RuleResult {
  std::string rule;
  RegretCurve regret;
  RunRate selections;                     // offensive selections per match
  RunRate reward_per_selection;           // r_t, mean per selection in each run
  RunRate reward_per_minute;              // sum of r_t per minute of match
  RunRate goal_difference;                // per match
  RunRate regret_per_selection;           // (b_t - v_{I_t}), mean per selection in each run
  RunRate realised_regret_per_selection;  // (b_t - r_t)
  int skipped = 0;                        // selections without a comparator, all runs
  std::vector<VersusNone> versus_none;    // empty for none itself or without a none rule
  std::vector<WeightTrajectory> weights;  // one per offensive play, in playbook order
  double mean_reward = 0.0;               // per offensive selection, all runs pooled
  std::vector<TableRow> half_time;        // offensive plays only, like Tables 9 and 10
  std::vector<TableRow> end;
  std::vector<std::string> ranking;  // offensive plays by mean final weight, best first
};

// One applicability context (the set of offensive plays that applied at a selection) and the
// oracle's choice in it.
struct ApplicabilityContext {
  std::vector<std::string> plays;  // playbook order
  int selections = 0;              // over every rule's runs
  std::string best;                // the play with the highest baseline value in it
  double value = 0.0;
};

struct Oracle {
  double reward_per_selection = 0.0;           // mean of b_t over every rule's selections
  RunRate reward_per_minute;                   // sum of b_t per minute, per run
  std::vector<ApplicabilityContext> contexts;  // most selections first
};

struct OpponentRegret {
  std::string opponent;
  std::vector<PlayBaseline> baselines;  // best first
  MedianTest median_test;
  Oracle oracle;
  std::vector<double> times_s;  // the weight trajectories' times
  std::vector<RuleResult> rules;
};

struct RuleRanking {
  std::string rule;
  RankingTest test;  // the null's results from the baselines (docs/regret.md)
  // The check: the null's results from this rule's own runs, pooled over the opponents, so that a
  // difference between the adaptive and the baseline teams' results cannot cause a rejection.
  RankingTest own_results;
};

struct RegretReport {
  std::vector<OpponentRegret> opponents;
  BestPlayTest best_play;             // between the opponents
  std::vector<RuleRanking> rankings;  // Tables 9 and 10, per rule, between the opponents
  double alpha = 0.05;
};

struct RegretSetup {
  std::filesystem::path team;
  std::vector<std::filesystem::path> opponents;
  std::vector<std::uint64_t> seeds;
  std::vector<stp::plays::RuleKind> rules;  // empty: the team's own rule
  MatchConfig match;
  Json match_json = Json::object();
};

// The tournament: teams "adaptive_<rule>" per rule, then "fixed<k>" per offensive entry k, then
// the opponents; every team but the opponents plays every opponent.
Result<TournamentSpec> regret_spec(const RegretSetup& setup);

// The report from the finished tournament's journal (lines with records, spec.journal_records).
// The permutation tests are seeded from the spec's digest, so a journal always gives the same
// p-values.
RegretReport regret_report(const TournamentSpec& spec, const std::vector<Json>& entries);

Json to_json(const RegretReport& report);
std::string format_regret(const RegretReport& report);

}  // namespace arena
