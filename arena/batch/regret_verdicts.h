// The tested verdicts of the regret report (paper section 5.4 and Tables 9 and
// 10; docs/regret.md has the formulas): every sentence the report says about plays, opponents and
// rules comes from one of the tests below, with its statistic, p-value and sample size, and is
// decided at alpha after the correction it names.
//
//  - median_play_test: against one opponent, is some fixed play significantly better than the
//    median play? One-sided Welch t statistics of each play's baseline rewards per selection
//    against the median play's, with p-values from a rank-calibrated permutation null and Holm's
//    correction over the plays compared.
//  - best_play_permutation_test: is the best play different between opponents? A permutation test
//    of "the opponent does not matter to any play's reward": within each play the baseline
//    rewards are shuffled across the opponents (sizes kept), and the statistic is the reward per
//    selection gained by choosing the best play per opponent over the single play best on the
//    pooled data, T = sum_o [max_j m_o(j) - m_o(j*)]. Seeded, so a journal gives the same p.
//  - ranking_null_test: are the final weights' rankings (Tables 9 and 10) different between the
//    opponents beyond what the selection counts explain? The observed statistic is the mean
//    Kendall distance between the opponents' rankings of the plays by mean final weight; the null
//    replays each adaptive run's own sequence of selections (so its counts) through the rule with
//    every offensive play's results drawn from that play's baseline results pooled over the
//    opponents, so that opponents differ in nothing but chance and counts.
//  - a rule against `none` is a paired comparison by seed and colour (statistics.h,
//    compare_paired) with Holm over the opponents, built in regret.cpp from the same verdict.
//
// Selections within one match are not independent (the state carries over), so the per-selection
// tests are somewhat optimistic; the paired rule test and the permutation tests on whole runs are
// not. docs/regret.md says so too.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "arena/batch/statistics.h"
#include "arena/io/json_reader.h"
#include "stp/plays/adaptation_rule.h"

namespace arena {

// One verdict as the report and regret.json give it.
struct TestVerdict {
  std::string test;            // the test and its correction
  std::string statistic_name;  // "t", "T", "W+", "mean Kendall distance"
  double statistic = 0.0;
  double p = 1.0;  // the p-value the verdict is decided on (after the correction)
  int n = 0;
  std::string n_unit;  // what n counts: "selections", "pairs (seed x colour)", ...
  double alpha = 0.05;
  bool tested = true;  // false: too little data; the sentence says why, and there is no p
  bool significant = false;
  std::string verdict;  // the sentence, with the numbers
};
Json to_json(const TestVerdict& v);
// "verdict (test; statistic = x, p = y, n = z unit)" for the text report.
std::string verdict_line(const TestVerdict& v);

struct PlaySample {
  std::string play;
  std::vector<double> rewards;  // per selection
};

struct PlayVsMedian {
  std::string play;
  WelchResult welch;           // the play minus the median play
  double p_permutation = 1.0;  // one-sided, calibrated for the play's rank
  double p_holm = 1.0;
  bool significant = false;
};

struct MedianTest {
  std::string median_play;         // empty when fewer than 2 plays have 2 selections
  std::vector<PlayVsMedian> rows;  // best mean first
  int permutations = 0;
  std::uint64_t seed = 0;
  TestVerdict verdict;
};
// The median play: the (floor(K / 2) + 1)-th best by mean reward among the K plays with at least
// 2 selections (the lower middle for even K). Plays with fewer selections are not tested. Each
// other play's Welch t against it is referred to its null by permutation: the play labels are
// shuffled over all the selections (sizes kept), the plays ranked and the median chosen again,
// and the observed t of the play ranked r is compared with the permuted t of rank r. (A t-table
// p would be wrong here: the best of K equal plays beats the median by chance, and choosing the
// median from the data is part of the test.) Holm over the K - 1 plays.
MedianTest median_play_test(const std::vector<PlaySample>& plays, int permutations,
                            std::uint64_t seed, double alpha = 0.05);

struct OpponentSamples {
  std::string opponent;
  std::vector<PlaySample> plays;  // the same plays in the same order for every opponent
};

struct BestPlayTest {
  std::vector<std::string> best;   // by opponent, in the input order
  std::string pooled_best;         // j*, best on the rewards of all opponents together
  std::vector<std::string> plays;  // the plays tested (selected under every opponent)
  int permutations = 0;
  std::uint64_t seed = 0;
  TestVerdict verdict;
};
BestPlayTest best_play_permutation_test(const std::vector<OpponentSamples>& opponents,
                                        int permutations, std::uint64_t seed, double alpha = 0.05);

// One play record of a run for the weight replay: the entry, the results its weight was updated
// with in order (0, 1 or 2) and its selection probability.
struct ReplayRecord {
  std::size_t entry = 0;
  std::vector<stp::plays::PlayResult> updates;
  double probability = 1.0;
};
using ReplayRun = std::vector<ReplayRecord>;

struct RankingTest {
  // By opponent: the mean final weight of each offensive play over its runs, observed.
  std::vector<std::vector<double>> mean_final_weights;
  int replays = 0;
  std::uint64_t seed = 0;
  double null_mean = 0.0;  // the statistic's mean under the null
  TestVerdict verdict;
};
// `offensive`: the entries of the offensive plays; `pool[j]`: the update lists of offensive play
// j's records in the baseline runs, all opponents together (a play without any keeps its own
// results in the replay); `pool_source` says where they come from, for the verdict. `runs[o]`:
// opponent o's adaptive runs.
RankingTest ranking_null_test(
    const stp::plays::AdaptationConfig& adaptation, const std::vector<double>& initial,
    const std::vector<std::size_t>& offensive, const std::vector<std::vector<ReplayRun>>& runs,
    const std::vector<std::vector<std::vector<stp::plays::PlayResult>>>& pool, int replays,
    std::uint64_t seed, double alpha = 0.05,
    const std::string& pool_source = "the baselines of all opponents pooled");

// The final weights of a run replayed through the rule (nothing replayed: the initial weights).
std::vector<double> replay_final_weights(const stp::plays::AdaptationConfig& adaptation,
                                         const std::vector<double>& initial, const ReplayRun& run);

// "1.2e-05", "0.0312", "0.41": a p-value to the digits that matter.
std::string p_text(double p);

}  // namespace arena
