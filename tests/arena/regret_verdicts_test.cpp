// Tests for the regret report's verdicts (arena/batch/regret_verdicts.cpp): each
// test on synthetic data with a known effect finds it, and on data without one its false-positive
// rate at alpha 0.05 over many repetitions stays within the binomial bound (the 99.9 % quantile of
// Binomial(repetitions, 0.05), so that a correct test fails this check once in a thousand
// seeds); the permutation tests give the same p from the same seed.
#include "arena/batch/regret_verdicts.h"

#include <gtest/gtest.h>

#include <boost/math/distributions/binomial.hpp>

#include "sim/wire/random_stream.h"

namespace arena {
namespace {

using sim::wire::RandomStream;
using stp::plays::PlayResult;

// The largest number of false positives a level-0.05 test may show in `repetitions`.
int binomial_bound(int repetitions) {
  return static_cast<int>(boost::math::quantile(boost::math::binomial(repetitions, 0.05), 0.999));
}

// "p0", "p1", ...: built by appending, since GCC 12 warns falsely (-Wrestrict) on "p" + string.
std::string play_name(std::size_t j) {
  std::string name = "p";
  name += std::to_string(j);
  return name;
}

// A reward from the outcome table, succeeded with probability p_succeed, else completed,
// aborted or failed in fixed shares: rewards as the matches give them (ties, four values).
double reward(RandomStream& rng, double p_succeed) {
  const double u = rng.uniform();
  if (u < p_succeed) return 1.0;
  if (u < p_succeed + 0.3) return 0.75;
  if (u < p_succeed + 0.8) return 0.25;
  return 0.0;
}

std::vector<double> rewards(RandomStream& rng, int n, double p_succeed) {
  std::vector<double> out;
  for (int i = 0; i < n; ++i) out.push_back(reward(rng, p_succeed));
  return out;
}

TEST(MedianPlayTest, FindsAPlayClearlyBetterThanTheMedian) {
  RandomStream rng(1, "median-effect");
  std::vector<PlaySample> plays;
  for (int j = 0; j < 5; ++j)
    plays.push_back({play_name(static_cast<std::size_t>(j)), rewards(rng, 40, 0.05)});
  plays.push_back({"good", rewards(rng, 40, 0.18)});
  for (double& r : plays.back().rewards) r = std::max(r, 0.75);  // never worse than completed
  const MedianTest t = median_play_test(plays, 999, 7);
  EXPECT_TRUE(t.verdict.significant) << verdict_line(t.verdict);
  EXPECT_EQ(t.verdict.verdict.rfind("good is significantly better than the median play", 0), 0u)
      << t.verdict.verdict;
  EXPECT_EQ(t.rows.size(), 5u);
  EXPECT_EQ(t.rows.front().play, "good");
  EXPECT_EQ(t.verdict.n, 240);
  EXPECT_LT(t.verdict.p, 0.05);
}

// Five equal plays: the best of them beats the median by chance every time, which a t-table p
// would call significant far too often; the rank-calibrated permutation p does not.
TEST(MedianPlayTest, EqualPlaysAreFlaggedAtMostAtTheLevel) {
  constexpr int kRepetitions = 120;
  int false_positives = 0;
  int naive = 0;  // what the t distribution's p with Holm would have said
  for (int rep = 0; rep < kRepetitions; ++rep) {
    RandomStream rng(static_cast<std::uint64_t>(rep), "median-null");
    std::vector<PlaySample> plays;
    for (int j = 0; j < 5; ++j)
      plays.push_back({play_name(static_cast<std::size_t>(j)), rewards(rng, 20, 0.1)});
    const MedianTest t = median_play_test(plays, 199, static_cast<std::uint64_t>(rep));
    false_positives += t.verdict.significant;
    std::vector<double> p;
    for (const PlayVsMedian& r : t.rows) p.push_back(r.welch.p_greater);
    const std::vector<double> holm = holm_adjust(p);
    naive += *std::min_element(holm.begin(), holm.end()) < 0.05;
  }
  EXPECT_LE(false_positives, binomial_bound(kRepetitions)) << naive << " naive";
}

TEST(MedianPlayTest, TooFewPlaysAreNotTested) {
  const MedianTest t = median_play_test({{"a", {1.0, 0.0}}, {"b", {0.25}}}, 99, 1);
  EXPECT_FALSE(t.verdict.significant);
  EXPECT_EQ(t.verdict.verdict.rfind("not tested", 0), 0u);
}

std::vector<OpponentSamples> two_opponents(RandomStream& rng, const std::vector<double>& wall,
                                           const std::vector<double>& press, int n) {
  std::vector<OpponentSamples> out = {{"wall", {}}, {"press", {}}};
  for (std::size_t j = 0; j < wall.size(); ++j) {
    out[0].plays.push_back({play_name(static_cast<std::size_t>(j)), rewards(rng, n, wall[j])});
    out[1].plays.push_back({play_name(static_cast<std::size_t>(j)), rewards(rng, n, press[j])});
  }
  return out;
}

TEST(BestPlayPermutationTest, FindsDifferentBestPlaysAndIsReproducibleFromItsSeed) {
  RandomStream rng(3, "best-effect");
  // p0 is best against wall, p2 against press; p1 in between everywhere.
  const std::vector<OpponentSamples> data =
      two_opponents(rng, {0.2, 0.1, 0.0}, {0.0, 0.1, 0.2}, 60);
  const BestPlayTest t = best_play_permutation_test(data, 999, 42);
  EXPECT_TRUE(t.verdict.significant) << verdict_line(t.verdict);
  EXPECT_EQ(t.best, (std::vector<std::string>{"p0", "p2"}));
  EXPECT_EQ(t.verdict.verdict, "the best play differs between the opponents (wall: p0, press: p2)");
  EXPECT_EQ(t.verdict.n, 360);
  EXPECT_EQ(t.seed, 42u);
  // The same seed gives the same p, bit for bit; another seed a p from another stream.
  const BestPlayTest again = best_play_permutation_test(data, 999, 42);
  EXPECT_EQ(again.verdict.p, t.verdict.p);
  EXPECT_EQ(again.verdict.statistic, t.verdict.statistic);
  const BestPlayTest other = best_play_permutation_test(data, 999, 43);
  EXPECT_EQ(other.verdict.statistic, t.verdict.statistic);
  EXPECT_LT(other.verdict.p, 0.05);
  // p = (1 + count) / (1 + permutations) is never 0.
  EXPECT_GE(t.verdict.p, 1.0 / 1000);
}

TEST(BestPlayPermutationTest, TheSamePlaysAgainstBothOpponentsAreFlaggedAtMostAtTheLevel) {
  constexpr int kRepetitions = 200;
  int false_positives = 0;
  for (int rep = 0; rep < kRepetitions; ++rep) {
    RandomStream rng(static_cast<std::uint64_t>(rep), "best-null");
    // The plays differ (p0 best) and so may the sample sizes, but not between the opponents.
    const std::vector<OpponentSamples> data =
        two_opponents(rng, {0.12, 0.1, 0.1, 0.08}, {0.12, 0.1, 0.1, 0.08}, 20 + rep % 7);
    false_positives +=
        best_play_permutation_test(data, 199, static_cast<std::uint64_t>(rep)).verdict.significant;
  }
  EXPECT_LE(false_positives, binomial_bound(kRepetitions));
}

TEST(BestPlayPermutationTest, PlaysNotSelectedAgainstEveryOpponentAreLeftOut) {
  std::vector<OpponentSamples> data = {{"wall", {{"a", {1.0, 0.25}}, {"b", {0.75}}, {"c", {}}}},
                                       {"press", {{"a", {0.25}}, {"b", {1.0}}, {"c", {1.0}}}}};
  const BestPlayTest t = best_play_permutation_test(data, 99, 1);
  EXPECT_EQ(t.plays, (std::vector<std::string>{"a", "b"}));
}

// Runs of K offensive plays (entries 0 .. K - 1) selected in a random order, with results drawn
// with succeeded probability p[entry] (else failed).
std::vector<ReplayRun> runs_of(RandomStream& rng, int runs, int length,
                               const std::vector<double>& p) {
  std::vector<ReplayRun> out;
  for (int r = 0; r < runs; ++r) {
    ReplayRun run;
    for (int k = 0; k < length; ++k) {
      const std::size_t e = rng.below(p.size());
      run.push_back({e, {rng.bernoulli(p[e]) ? PlayResult::kSucceeded : PlayResult::kFailed}, 0.5});
    }
    out.push_back(run);
  }
  return out;
}

std::vector<std::vector<PlayResult>> pool_of(RandomStream& rng, int n, double p) {
  std::vector<std::vector<PlayResult>> out;
  for (int i = 0; i < n; ++i)
    out.push_back({rng.bernoulli(p) ? PlayResult::kSucceeded : PlayResult::kFailed});
  return out;
}

TEST(RankingNullTest, OpposedOpponentsRankThePlaysDifferently) {
  RandomStream rng(5, "ranking-effect");
  const std::vector<double> wall = {0.9, 0.6, 0.4, 0.1};
  const std::vector<double> press = {0.1, 0.4, 0.6, 0.9};
  const std::vector<std::vector<ReplayRun>> runs = {runs_of(rng, 4, 40, wall),
                                                    runs_of(rng, 4, 40, press)};
  // The baselines of both opponents pooled: each play succeeds half of the time.
  std::vector<std::vector<std::vector<PlayResult>>> pool;
  for (int j = 0; j < 4; ++j) pool.push_back(pool_of(rng, 80, 0.5));
  const std::vector<double> initial(4, 1.0);
  const RankingTest t =
      ranking_null_test(stp::plays::AdaptationConfig{}, initial, {0, 1, 2, 3}, runs, pool, 199, 9);
  EXPECT_TRUE(t.verdict.significant) << verdict_line(t.verdict);
  EXPECT_GT(t.verdict.statistic, 0.8);  // nearly reversed rankings
  EXPECT_GT(t.mean_final_weights[0][0], t.mean_final_weights[0][3]);
  EXPECT_LT(t.mean_final_weights[1][0], t.mean_final_weights[1][3]);
  EXPECT_EQ(t.verdict.n, 8);
  const RankingTest again =
      ranking_null_test(stp::plays::AdaptationConfig{}, initial, {0, 1, 2, 3}, runs, pool, 199, 9);
  EXPECT_EQ(again.verdict.p, t.verdict.p);
}

TEST(RankingNullTest, OpponentsThatDifferInNothingAreFlaggedAtMostAtTheLevel) {
  constexpr int kRepetitions = 100;
  int false_positives = 0;
  const std::vector<double> same = {0.45, 0.35, 0.3};
  for (int rep = 0; rep < kRepetitions; ++rep) {
    RandomStream rng(static_cast<std::uint64_t>(rep), "ranking-null");
    const std::vector<std::vector<ReplayRun>> runs = {runs_of(rng, 3, 12, same),
                                                      runs_of(rng, 3, 12, same)};
    std::vector<std::vector<std::vector<PlayResult>>> pool;
    for (double p : same) pool.push_back(pool_of(rng, 60, p));
    false_positives += ranking_null_test(stp::plays::AdaptationConfig{}, {1.0, 1.0, 1.0}, {0, 1, 2},
                                         runs, pool, 99, static_cast<std::uint64_t>(rep))
                           .verdict.significant;
  }
  EXPECT_LE(false_positives, binomial_bound(kRepetitions));
}

TEST(RankingNullTest, TheFixedRuleIsNotTested) {
  stp::plays::AdaptationConfig none;
  none.rule = stp::plays::RuleKind::kFixed;
  RandomStream rng(1, "x");
  const std::vector<double> p = {0.5, 0.5};
  const RankingTest t = ranking_null_test(none, {1.0, 1.0}, {0, 1},
                                          {runs_of(rng, 1, 3, p), runs_of(rng, 1, 3, p)}, {}, 9, 1);
  EXPECT_FALSE(t.verdict.significant);
  EXPECT_EQ(t.verdict.verdict.rfind("not tested", 0), 0u);
}

TEST(TestVerdictTest, TheLineAndTheJsonCarryTestStatisticPAndN) {
  TestVerdict v;
  v.test = "a test";
  v.statistic_name = "T";
  v.statistic = 0.25;
  v.p = 0.0123;
  v.n = 12;
  v.n_unit = "runs";
  v.verdict = "something holds";
  EXPECT_EQ(verdict_line(v), "something holds (a test; T = 0.250, p = 0.012, n = 12 runs)");
  const Json j = to_json(v);
  for (const char* key : {"test", "statistic", "p", "n", "verdict", "significant"})
    EXPECT_TRUE(j.contains(key)) << key;
}

}  // namespace
}  // namespace arena
