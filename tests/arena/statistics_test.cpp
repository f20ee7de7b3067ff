// Tests for the statistics of tournaments and A/B comparisons (arena/batch/statistics.cpp): normal
// quantiles against published values, mean and standard deviation, the Wilson interval of
// 8/10 against R's prop.test, Wilcoxon p-values from Darwin's data (Fisher 1935, the example of
// scipy.stats.wilcoxon), from the exact table for n = 10 and from the tie-corrected normal
// approximation on Wikipedia's example, exact sign-test values, the percentile bootstrap
// (constant samples, determinism, coverage near 95 %), the sample-size formula and the verdicts
// of compare_paired on clear-cut data.
#include "arena/batch/statistics.h"

#include <gtest/gtest.h>

#include <boost/math/distributions/binomial.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace arena {
namespace {

using sim::wire::RandomStream;

// Reference quantiles: Python's statistics.NormalDist().inv_cdf (Wichura's AS241, accurate to
// about 1e-16), an algorithm independent of Boost.Math's.
TEST(NormalQuantileTest, MatchesPublishedQuantiles) {
  EXPECT_NEAR(normal_quantile(0.975), 1.959964, 1e-6);  // the familiar 1.96
  EXPECT_NEAR(normal_quantile(0.975), 1.9599639845400536, 1e-13);
  EXPECT_NEAR(normal_quantile(0.8), 0.8416212335729144, 1e-13);
  EXPECT_NEAR(normal_quantile(0.02), -2.0537489106318225, 1e-13);  // far in the lower tail
  EXPECT_NEAR(normal_quantile(1e-10), -6.361340902404056, 1e-11);
  EXPECT_NEAR(normal_quantile(0.999999), 4.753424308817089, 1e-10);
  EXPECT_EQ(normal_quantile(0.5), 0.0);
  EXPECT_EQ(normal_quantile(0.25), -normal_quantile(0.75));  // 1 - 0.75 is exact
}

TEST(NormalQuantileTest, EdgesAreInfiniteAndNaNStaysNaN) {
  EXPECT_EQ(normal_quantile(0.0), -std::numeric_limits<double>::infinity());
  EXPECT_EQ(normal_quantile(1.0), std::numeric_limits<double>::infinity());
  EXPECT_EQ(normal_quantile(-0.5), -std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isnan(normal_quantile(std::numeric_limits<double>::quiet_NaN())));
}

TEST(NormalCdfTest, IsTheInverseOfTheQuantile) {
  EXPECT_EQ(normal_cdf(0.0), 0.5);
  EXPECT_NEAR(normal_cdf(1.959964), 0.975, 1e-7);
  EXPECT_NEAR(normal_cdf(-1.0), 0.15865525393145707, 1e-15);
  for (double p : {1e-6, 0.001, 0.01, 0.1, 0.25, 0.5, 0.6, 0.9, 0.99, 0.999}) {
    EXPECT_NEAR(normal_cdf(normal_quantile(p)), p, 1e-14 + 1e-12 * p) << p;
  }
}

// 2, 4, 4, 4, 5, 5, 7, 9: mean 5, squared deviations sum to 32, sample sd sqrt(32 / 7).
TEST(MeanTest, MeanAndSampleStandardDeviation) {
  const std::vector<double> x = {2, 4, 4, 4, 5, 5, 7, 9};
  EXPECT_EQ(mean(x), 5.0);
  EXPECT_NEAR(*sample_standard_deviation(x), std::sqrt(32.0 / 7.0), 1e-15);
  EXPECT_FALSE(mean(std::vector<double>{}));
  const std::vector<double> one = {3.0};
  EXPECT_EQ(mean(one), 3.0);
  EXPECT_FALSE(sample_standard_deviation(one));
}

// R: prop.test(8, 10, correct = FALSE)$conf.int = 0.4901625 0.9433178; by hand with
// z = 1.959964: centre (0.8 + z^2/20) / (1 + z^2/10) = 0.716740, half width 0.226577.
TEST(WilsonIntervalTest, EightOfTenMatchesPublishedInterval) {
  const std::optional<Interval> ci = wilson_interval(8, 10);
  ASSERT_TRUE(ci);
  EXPECT_NEAR(ci->low, 0.4901625, 1e-7);
  EXPECT_NEAR(ci->high, 0.9433178, 1e-7);
}

// At 0 successes the interval is [0, z^2 / (n + z^2)], not the empty Wald interval [0, 0].
TEST(WilsonIntervalTest, NoSuccessesStillGiveAnInterval) {
  const std::optional<Interval> ci = wilson_interval(0, 10);
  ASSERT_TRUE(ci);
  EXPECT_EQ(ci->low, 0.0);
  EXPECT_NEAR(ci->high, 0.27753279986288915, 1e-12);
  const std::optional<Interval> all = wilson_interval(10, 10);
  EXPECT_NEAR(all->low, 1.0 - 0.27753279986288915, 1e-12);
  EXPECT_EQ(all->high, 1.0);
  // A higher level gives a wider interval.
  EXPECT_LT(wilson_interval(8, 10, 0.99)->low, 0.4901625);
  EXPECT_GT(wilson_interval(8, 10, 0.99)->high, 0.9433178);
}

TEST(WilsonIntervalTest, NothingForImpossibleCounts) {
  EXPECT_FALSE(wilson_interval(0, 0));
  EXPECT_FALSE(wilson_interval(11, 10));
  EXPECT_FALSE(wilson_interval(-1, 10));
  EXPECT_FALSE(wilson_interval(5, 10, 1.0));
}

// Newcombe (1998), Table II, method 10, to his four decimals: 56/70 - 48/80 gives
// [0.0524, 0.3339], 9/10 - 3/10 [0.1705, 0.8090], 6/7 - 2/7 [0.0582, 0.8062] and
// 5/56 - 0/29 [-0.0381, 0.1926]; the difference is b - a.
TEST(NewcombeIntervalTest, MatchesThePublishedHybridScoreIntervals) {
  struct Case {
    std::int64_t sb, nb, sa, na;
    double low, high;
  };
  for (const Case& c : {Case{56, 70, 48, 80, 0.0524, 0.3339}, Case{9, 10, 3, 10, 0.1705, 0.8090},
                        Case{6, 7, 2, 7, 0.0582, 0.8062}, Case{5, 56, 0, 29, -0.0381, 0.1926}}) {
    const std::optional<Interval> ci = newcombe_difference_interval(c.sa, c.na, c.sb, c.nb);
    ASSERT_TRUE(ci);
    EXPECT_NEAR(ci->low, c.low, 5e-5) << c.sb << "/" << c.nb;
    EXPECT_NEAR(ci->high, c.high, 5e-5) << c.sb << "/" << c.nb;
  }
  // Swapping the sides mirrors the interval; no trials on a side gives none.
  const std::optional<Interval> mirrored = newcombe_difference_interval(56, 70, 48, 80);
  EXPECT_NEAR(mirrored->low, -0.3339, 5e-5);
  EXPECT_NEAR(mirrored->high, -0.0524, 5e-5);
  EXPECT_FALSE(newcombe_difference_interval(0, 0, 3, 10));
  EXPECT_FALSE(newcombe_difference_interval(3, 10, 11, 10));
}

// Darwin's Zea mays, cross- minus self-fertilised heights in eighths of an inch (Fisher 1935,
// The Design of Experiments, sect. 17); scipy.stats.wilcoxon documents statistic 24 and the
// exact two-sided p-value 0.041259765625 for them. Negative: -48 (rank 10) and -67 (rank 14).
TEST(WilcoxonSignedRankTest, DarwinsDataGiveThePublishedExactPValue) {
  const std::vector<double> d = {6, 8, 14, 16, 23, 24, 28, 29, 41, -48, 49, 56, 60, -67, 75};
  const WilcoxonResult w = wilcoxon_signed_rank(d);
  EXPECT_EQ(w.method, WilcoxonMethod::kExact);
  EXPECT_EQ(w.n, 15);
  EXPECT_EQ(w.w_minus, 24.0);
  EXPECT_EQ(w.w_plus, 96.0);
  EXPECT_DOUBLE_EQ(w.p_value, 0.041259765625);
}

// n = 10 by hand: subsets of {1..10} with sum <= 6 number 1+1+1+2+2+3+4 = 14, so W- = 6 has
// p = 2 * 14 / 1024; sum <= 8 adds 5 + 6 (p = 50/1024 < 0.05) and sum 9 adds 8 (66/1024 >
// 0.05), which is the tabled critical value 8 for n = 10, two-sided 0.05.
TEST(WilcoxonSignedRankTest, TenPairsMatchTheExactTable) {
  const auto with_negative_ranks = [](std::vector<int> negative) {
    std::vector<double> d;
    for (int r = 1; r <= 10; ++r) {
      const bool neg = std::find(negative.begin(), negative.end(), r) != negative.end();
      d.push_back(neg ? -r : r);
    }
    return wilcoxon_signed_rank(d);
  };
  EXPECT_DOUBLE_EQ(with_negative_ranks({}).p_value, 2.0 / 1024.0);
  EXPECT_DOUBLE_EQ(with_negative_ranks({1, 2, 3}).p_value, 28.0 / 1024.0);
  EXPECT_DOUBLE_EQ(with_negative_ranks({1, 7}).p_value, 50.0 / 1024.0);
  EXPECT_DOUBLE_EQ(with_negative_ranks({9}).p_value, 66.0 / 1024.0);
  // The mirror image has the same two-sided p.
  EXPECT_DOUBLE_EQ(with_negative_ranks({4, 5, 6, 7, 8, 9, 10}).p_value, 28.0 / 1024.0);
  EXPECT_EQ(with_negative_ranks({1, 2, 3}).w_minus, 6.0);
}

// Wikipedia's example (article "Wilcoxon signed-rank test"): differences 15, -7, 5, 20, 0, -9,
// 17, -12, 5, -10. The 0 is dropped (n = 9); the two 5s share rank 1.5, so W+ = 1.5 + 1.5 + 7
// + 8 + 9 = 27, W- = 18. Normal approximation: mean 22.5, variance 9*10*19/24 - (8 - 2)/48 =
// 71.125, z = (4.5 - 0.5) / sqrt(71.125) = 0.474295, p = 2 (1 - Phi(z)) = 0.635289.
TEST(WilcoxonSignedRankTest, TiesUseTheCorrectedNormalApproximation) {
  const std::vector<double> d = {15, -7, 5, 20, 0, -9, 17, -12, 5, -10};
  const WilcoxonResult w = wilcoxon_signed_rank(d);
  EXPECT_EQ(w.method, WilcoxonMethod::kNormalApproximation);
  EXPECT_EQ(w.n, 9);
  EXPECT_EQ(w.zeros_dropped, 1);
  EXPECT_EQ(w.w_plus, 27.0);
  EXPECT_EQ(w.w_minus, 18.0);
  EXPECT_NEAR(w.p_value, 0.6352893188352069, 1e-12);
}

// 1..40 all positive (no ties, but n > 30): W+ = 820, mean 410, variance 40*41*81/24 = 5535,
// z = 409.5 / sqrt(5535) = 5.504211, p = erfc(z / sqrt 2) = 3.70825e-8 (Python's math.erfc).
TEST(WilcoxonSignedRankTest, LargeSamplesUseTheNormalApproximation) {
  std::vector<double> d;
  for (int i = 1; i <= 40; ++i) d.push_back(i);
  const WilcoxonResult w = wilcoxon_signed_rank(d);
  EXPECT_EQ(w.method, WilcoxonMethod::kNormalApproximation);
  EXPECT_EQ(w.w_plus, 820.0);
  EXPECT_NEAR(w.p_value, 3.708246916797926e-08, 1e-20);
}

TEST(WilcoxonSignedRankTest, NothingToRankGivesOne) {
  const std::vector<double> zeros = {0, 0, 0};
  const WilcoxonResult w = wilcoxon_signed_rank(zeros);
  EXPECT_EQ(w.method, WilcoxonMethod::kNoData);
  EXPECT_EQ(w.zeros_dropped, 3);
  EXPECT_EQ(w.p_value, 1.0);
  EXPECT_EQ(wilcoxon_signed_rank({}).p_value, 1.0);
  // One pair: W+ is 0 or 1 with probability 1/2 each, p = min(1, 2 * 1/2).
  const std::vector<double> one = {3.0};
  EXPECT_EQ(wilcoxon_signed_rank(one).p_value, 1.0);
}

// P(X <= k) for Binomial(10, 1/2): k = 0: 1/1024, k = 1: 11/1024, k = 2: 56/1024; k = 4: 386.
TEST(SignTestTest, ExactBinomialValues) {
  EXPECT_DOUBLE_EQ(sign_test_p_value(10, 0), 2.0 / 1024.0);
  EXPECT_DOUBLE_EQ(sign_test_p_value(9, 1), 22.0 / 1024.0);
  EXPECT_DOUBLE_EQ(sign_test_p_value(2, 8), 112.0 / 1024.0);
  EXPECT_DOUBLE_EQ(sign_test_p_value(6, 4), 772.0 / 1024.0);
  EXPECT_EQ(sign_test_p_value(5, 5), 1.0);
  EXPECT_EQ(sign_test_p_value(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(sign_test_p_value(3, 1), sign_test_p_value(1, 3));
}

// 900 against 1100: 2^-2000 underflows a double, the log-space sum does not. Reference: the
// exact sum in integer arithmetic (Python: 2 * sum(comb(2000, i) for i <= 900) / 2**2000).
TEST(SignTestTest, LargeCountsDoNotUnderflow) {
  EXPECT_NEAR(sign_test_p_value(1100, 900) / 8.457089535503927e-06, 1.0, 1e-9);
  EXPECT_EQ(sign_test_p_value(1000, 1000), 1.0);
}

TEST(BootstrapTest, ConstantSampleGivesTheConstant) {
  RandomStream rng(7, "bootstrap");
  const std::vector<double> x(9, 3.5);
  const std::optional<Interval> ci = bootstrap_mean_interval(x, 0.95, 1000, rng);
  ASSERT_TRUE(ci);
  EXPECT_EQ(*ci, (Interval{3.5, 3.5}));
}

TEST(BootstrapTest, DeterministicPerStream) {
  const std::vector<double> x = {-2, 0, 1, 1, 3, -1, 4, 0, 2};
  RandomStream first(11, "bootstrap");
  RandomStream again(11, "bootstrap");
  RandomStream other(12, "bootstrap");
  const Interval a = *bootstrap_mean_interval(x, 0.95, 2000, first);
  EXPECT_EQ(a, *bootstrap_mean_interval(x, 0.95, 2000, again));
  EXPECT_NE(a, *bootstrap_mean_interval(x, 0.95, 2000, other));
  EXPECT_LT(a.low, 8.0 / 9.0);
  EXPECT_GT(a.high, 8.0 / 9.0);
}

// Sample {0, 1}: a resample's mean is 0, 0.5 or 1 with probability 1/4, 1/2, 1/4. The 95 %
// interval takes the 2.5 % and 97.5 % points, [0, 1]; a 60 % interval the 20 % and 80 % points,
// still [0, 1] (a tail of 1 - level instead of (1 - level) / 2 would give [0.5, 0.5]); a 40 %
// interval the 30 % and 70 % points, both 0.5.
TEST(BootstrapTest, EndsArePercentilesOfTheResampledMeans) {
  const std::vector<double> x = {0.0, 1.0};
  RandomStream rng(3, "bootstrap");
  EXPECT_EQ(*bootstrap_mean_interval(x, 0.95, 10000, rng), (Interval{0.0, 1.0}));
  EXPECT_EQ(*bootstrap_mean_interval(x, 0.6, 10000, rng), (Interval{0.0, 1.0}));
  EXPECT_EQ(*bootstrap_mean_interval(x, 0.4, 10000, rng), (Interval{0.5, 0.5}));
}

// 400 samples of 30 from N(1, 2^2): the percentile interval should hold the true mean in about
// 95 % of them (a little less at n = 30: the percentile bootstrap is known to under-cover
// slightly), and its width should be near 2 * 1.96 * 2 / sqrt(30) = 1.43.
TEST(BootstrapTest, CoversTheTrueMeanAbout95PercentOfTheTime) {
  RandomStream data(2024, "coverage/data");
  RandomStream rng(2024, "coverage/bootstrap");
  int covered = 0;
  double width = 0.0;
  const int trials = 400;
  for (int t = 0; t < trials; ++t) {
    std::vector<double> x(30);
    for (double& v : x) v = data.normal(1.0, 2.0);
    const Interval ci = *bootstrap_mean_interval(x, 0.95, 1000, rng);
    covered += ci.contains(1.0) ? 1 : 0;
    width += (ci.high - ci.low) / trials;
  }
  const double coverage = static_cast<double>(covered) / trials;
  EXPECT_GT(coverage, 0.90);
  EXPECT_LT(coverage, 0.985);
  EXPECT_NEAR(width, 1.43, 0.15);
}

TEST(BootstrapTest, NothingWithoutDataOrWithABadLevel) {
  RandomStream rng(1, "bootstrap");
  EXPECT_FALSE(bootstrap_mean_interval({}, 0.95, 100, rng));
  const std::vector<double> x = {1, 2};
  EXPECT_FALSE(bootstrap_mean_interval(x, 0.95, 0, rng));
  EXPECT_FALSE(bootstrap_mean_interval(x, 1.0, 100, rng));
  EXPECT_FALSE(bootstrap_mean_interval(x, 0.0, 100, rng));
}

// The paired version resamples b_i - a_i: b = a + 1 everywhere gives exactly [1, 1], and any
// sample equals the unpaired bootstrap of its differences on the same stream.
TEST(BootstrapTest, PairedResamplesTheDifferences) {
  RandomStream rng(5, "bootstrap");
  const std::vector<double> a = {1, -2, 3, 0};
  const std::vector<double> b = {2, -1, 4, 1};
  EXPECT_EQ(*paired_bootstrap_mean_interval(a, b, 0.95, 500, rng), (Interval{1.0, 1.0}));
  const std::vector<double> c = {0, 1, 5, -3};
  const std::vector<double> d = {-1, 3, 5, 1};  // differences c -> d: -1, 2, 0, 4
  const std::vector<double> diff = {-1, 2, 0, 4};
  RandomStream r1(9, "paired");
  RandomStream r2(9, "paired");
  EXPECT_EQ(*paired_bootstrap_mean_interval(c, d, 0.9, 500, r1),
            *bootstrap_mean_interval(diff, 0.9, 500, r2));
}

// (z_0.975 + z_0.8)^2 = 2.801585^2 = 7.848880: sd/effect = 1 -> 8, 2 -> 31.40 -> 32,
// 3 -> 70.64 -> 71.
TEST(PairedSampleSizeTest, FormulaValues) {
  EXPECT_EQ(paired_sample_size(1.0, 1.0), 8);
  EXPECT_EQ(paired_sample_size(1.0, 2.0), 32);
  EXPECT_EQ(paired_sample_size(0.5, 1.0), 32);
  EXPECT_EQ(paired_sample_size(-0.5, 1.5), 71);  // the sign of the effect does not matter
  EXPECT_EQ(paired_sample_size(0.2, 1.0327955589886446), 210);  // 209.30
  // A stricter alpha needs more: (z_0.995 + z_0.8)^2 = (2.575829 + 0.841621)^2 = 11.68 -> 12.
  EXPECT_EQ(paired_sample_size(1.0, 1.0, 0.01), 12);
}

TEST(PairedSampleSizeTest, NoneWithoutAnEffect) {
  EXPECT_FALSE(paired_sample_size(0.0, 1.0));
  EXPECT_FALSE(paired_sample_size(1e-12, 1.0));  // 7.8e24 pairs: past any feasible run
  EXPECT_FALSE(paired_sample_size(std::numeric_limits<double>::quiet_NaN(), 1.0));
  EXPECT_FALSE(paired_sample_size(1.0, 1.0, 0.0));
  EXPECT_EQ(paired_sample_size(1.0, 0.0), 1);  // no spread: one pair shows it
}

ComparisonConfig fast_config() {
  ComparisonConfig c;
  c.bootstrap_resamples = 2000;
  return c;
}

// a_i cycles -1, 0, 1; b_i = a_i + 1 or + 2 (alternating): every pair favours B by 1.5 on
// average, the CI lies inside [1, 2] and the signed-rank p is tiny.
TEST(ComparePairedTest, BBetterOnClearCutData) {
  std::vector<double> a;
  std::vector<double> b;
  for (int i = 0; i < 20; ++i) {
    a.push_back(i % 3 - 1);
    b.push_back(a.back() + 1 + i % 2);
  }
  RandomStream rng(1, "ab");
  const PairedComparison c = compare_paired(a, b, fast_config(), rng);
  EXPECT_EQ(c.pairs, 20);
  EXPECT_EQ(c.unpaired, 0);
  EXPECT_NEAR(*c.mean_a, -1.0 / 20.0, 1e-15);  // 7 x -1, 7 x 0, 6 x 1
  EXPECT_NEAR(*c.mean_b, -1.0 / 20.0 + 1.5, 1e-15);
  EXPECT_NEAR(*c.mean_difference, 1.5, 1e-15);
  EXPECT_GE(c.difference_ci->low, 1.0);
  EXPECT_LE(c.difference_ci->high, 2.0);
  EXPECT_EQ(c.b_better_pairs, 20);
  EXPECT_LT(c.wilcoxon.p_value, 1e-4);
  EXPECT_DOUBLE_EQ(c.sign_test_p, 2.0 / 1048576.0);  // 2 * 2^-20
  EXPECT_EQ(c.verdict, Verdict::kBBetter);
  EXPECT_EQ(c.verdict_text, "B better");
  EXPECT_FALSE(gate_fails(c));
}

TEST(ComparePairedTest, BWorseFailsTheGate) {
  std::vector<double> a;
  std::vector<double> b;
  for (int i = 0; i < 20; ++i) {
    b.push_back(i % 3 - 1);
    a.push_back(b.back() + 1 + i % 2);
  }
  RandomStream rng(1, "ab");
  const PairedComparison c = compare_paired(a, b, fast_config(), rng);
  EXPECT_NEAR(*c.mean_difference, -1.5, 1e-15);  // b - a
  EXPECT_EQ(c.a_better_pairs, 20);
  EXPECT_EQ(c.verdict, Verdict::kABetter);
  EXPECT_EQ(c.verdict_text, "A better");
  EXPECT_TRUE(gate_fails(c));
}

// Differences six +1 and four -1 (a = 0): mean 0.2, sd sqrt(9.6 / 9) = 1.032796, so
// (2.801585 * 1.032796 / 0.2)^2 = 209.3 -> 210 seeds; Wilcoxon (all |d| tied) p = 0.565,
// sign test 772/1024.
TEST(ComparePairedTest, NoDifferenceSaysHowManySeedsWouldBeNeeded) {
  const std::vector<double> a(10, 0.0);
  const std::vector<double> b = {1, -1, 1, -1, 1, -1, 1, -1, 1, 1};
  RandomStream rng(2, "ab");
  const PairedComparison c = compare_paired(a, b, fast_config(), rng);
  EXPECT_NEAR(*c.difference_sd, 1.0327955589886446, 1e-12);
  EXPECT_NEAR(c.wilcoxon.p_value, 0.5653186374272073, 1e-12);
  EXPECT_DOUBLE_EQ(c.sign_test_p, 772.0 / 1024.0);
  EXPECT_EQ(c.seeds_needed, 210);
  EXPECT_EQ(c.verdict, Verdict::kNoDifference);
  EXPECT_EQ(c.verdict_text,
            "no significant difference at this sample size (about 210 seeds would be needed "
            "to detect the observed effect of 0.20 goals)");
  EXPECT_FALSE(gate_fails(c));
}

TEST(ComparePairedTest, IdenticalResultsHaveNoEffect) {
  const std::vector<double> a = {1, 0, -2, 3};
  RandomStream rng(3, "ab");
  const PairedComparison c = compare_paired(a, a, fast_config(), rng);
  EXPECT_EQ(*c.mean_difference, 0.0);
  EXPECT_EQ(c.tied_pairs, 4);
  EXPECT_EQ(c.wilcoxon.method, WilcoxonMethod::kNoData);
  EXPECT_FALSE(c.seeds_needed);
  EXPECT_EQ(c.verdict, Verdict::kNoDifference);
  EXPECT_NE(c.verdict_text.find("0 goals"), std::string::npos);
}

// +1 on each of 3 seeds: the CI is [1, 1], but the signed-rank test cannot reach 0.05 with 3
// tied pairs (p = 0.149), so the verdict waits for more seeds, and the text does not claim
// that 1 seed would do though the formula (sd 0) says so.
TEST(ComparePairedTest, SignificanceNeedsTheRankTestToo) {
  const std::vector<double> a = {0, 0, 0};
  const std::vector<double> b = {1, 1, 1};
  RandomStream rng(4, "ab");
  const PairedComparison c = compare_paired(a, b, fast_config(), rng);
  EXPECT_EQ(*c.difference_ci, (Interval{1.0, 1.0}));
  EXPECT_GT(c.wilcoxon.p_value, 0.05);
  EXPECT_EQ(c.verdict, Verdict::kNoDifference);
  EXPECT_NE(c.verdict_text.find("run more seeds"), std::string::npos);
}

TEST(ComparePairedTest, UnequalLengthsUseThePairsOnly) {
  const std::vector<double> a = {0, 0, 0, 5, 5};
  const std::vector<double> b = {1, 2, 3};
  RandomStream rng(5, "ab");
  const PairedComparison c = compare_paired(a, b, fast_config(), rng);
  EXPECT_EQ(c.pairs, 3);
  EXPECT_EQ(c.unpaired, 2);
  EXPECT_EQ(*c.mean_a, 0.0);
  EXPECT_EQ(*c.mean_difference, 2.0);
  const PairedComparison none = compare_paired({}, {}, fast_config(), rng);
  EXPECT_EQ(none.pairs, 0);
  EXPECT_FALSE(none.mean_difference);
  EXPECT_EQ(none.verdict, Verdict::kNoDifference);
}

TEST(ComparePairedTest, DeterministicPerStream) {
  const std::vector<double> a = {0, 1, -1, 2, 0, 1, 3, -2};
  const std::vector<double> b = {1, 1, 0, 2, 2, 0, 3, 0};
  RandomStream r1(8, "ab");
  RandomStream r2(8, "ab");
  const PairedComparison x = compare_paired(a, b, fast_config(), r1);
  const PairedComparison y = compare_paired(a, b, fast_config(), r2);
  EXPECT_EQ(*x.difference_ci, *y.difference_ci);
  EXPECT_EQ(x.verdict_text, y.verdict_text);
}

// R: p.adjust(c(0.01, 0.04, 0.03, 0.2), "holm") is 0.04 0.09 0.09 0.20 (the step-down maximum
// lifts 0.08 to 0.09).
TEST(HolmTest, MatchesRsPAdjust) {
  const std::vector<double> p = {0.01, 0.04, 0.03, 0.2};
  const std::vector<double> h = holm_adjust(p);
  ASSERT_EQ(h.size(), 4u);
  EXPECT_DOUBLE_EQ(h[0], 0.04);
  EXPECT_DOUBLE_EQ(h[1], 0.09);
  EXPECT_DOUBLE_EQ(h[2], 0.09);
  EXPECT_DOUBLE_EQ(h[3], 0.2);
  EXPECT_EQ(holm_adjust(std::vector<double>{0.5, 0.9}), (std::vector<double>{1.0, 1.0}));
  EXPECT_TRUE(holm_adjust(std::vector<double>{}).empty());
}

// The largest number of false positives a level-0.05 procedure may show in `repetitions`: the
// 99.9 % quantile of Binomial(repetitions, 0.05).
int binomial_bound(int repetitions) {
  return static_cast<int>(boost::math::quantile(boost::math::binomial(repetitions, 0.05), 0.999));
}

// Welch: for two samples of 5 with equal variances 2.5 the degrees of freedom are exactly 8 and
// t = -2; R's t.test gives p = 0.08052 (two-sided), pt(-2, 8) = 0.04026.
TEST(WelchTest, KnownValue) {
  const std::vector<double> a = {1, 2, 3, 4, 5};
  const std::vector<double> b = {3, 4, 5, 6, 7};
  const std::optional<WelchResult> r = welch_t_test(a, b);
  ASSERT_TRUE(r);
  EXPECT_DOUBLE_EQ(r->t, -2.0);
  EXPECT_NEAR(r->df, 8.0, 1e-12);
  EXPECT_NEAR(r->p_two_sided, 0.0805162, 1e-6);
  EXPECT_NEAR(r->p_greater, 1.0 - 0.0402581, 1e-6);
  EXPECT_FALSE(welch_t_test(std::vector<double>{1.0}, b));
  const std::vector<double> c = {2, 2, 2};
  EXPECT_DOUBLE_EQ(welch_t_test(c, c)->p_two_sided, 1.0);
  EXPECT_DOUBLE_EQ(welch_t_test(std::vector<double>{3, 3}, c)->p_greater, 0.0);
}

// Welch's test on normal samples of unequal sizes and variances: with no difference it rejects at
// most at the level; with a difference of one standard deviation on 40 and 12 values nearly always.
TEST(WelchTest, FalsePositiveRateAndPower) {
  constexpr int kRepetitions = 2000;
  RandomStream rng(11, "welch");
  int false_positives = 0, detected = 0;
  for (int rep = 0; rep < kRepetitions; ++rep) {
    std::vector<double> a, b, c;
    for (int i = 0; i < 12; ++i) a.push_back(rng.normal(0.0, 1.0));
    for (int i = 0; i < 30; ++i) b.push_back(rng.normal(0.0, 3.0));
    for (int i = 0; i < 40; ++i) c.push_back(rng.normal(1.0, 1.0));
    false_positives += welch_t_test(a, b)->p_two_sided < 0.05;
    detected += welch_t_test(c, a)->p_greater < 0.05;
  }
  EXPECT_LE(false_positives, binomial_bound(kRepetitions));
  EXPECT_GE(false_positives, kRepetitions / 50) << "far below the level: the p is wrong";
  EXPECT_GT(detected, kRepetitions * 8 / 10);
}

// Wilcoxon's signed-rank test with Holm over three opponents (the A/B and regret verdicts): under
// the null the family rejects anything at most at the level; with a shift in one opponent it
// finds it.
TEST(WilcoxonHolmTest, FamilyWiseFalsePositiveRateAndPower) {
  constexpr int kRepetitions = 1000;
  RandomStream rng(12, "wilcoxon-holm");
  int false_positives = 0, detected = 0;
  for (int rep = 0; rep < kRepetitions; ++rep) {
    std::vector<double> null_p, shifted_p;
    for (int o = 0; o < 3; ++o) {
      std::vector<double> d, e;
      for (int i = 0; i < 16; ++i) {
        // Goal differences: integers, with ties and zeros, as the matches give them.
        d.push_back(std::round(rng.normal(0.0, 2.0)));
        e.push_back(std::round(rng.normal(o == 0 ? 2.0 : 0.0, 2.0)));
      }
      null_p.push_back(wilcoxon_signed_rank(d).p_value);
      shifted_p.push_back(wilcoxon_signed_rank(e).p_value);
    }
    const std::vector<double> h = holm_adjust(null_p);
    false_positives += *std::min_element(h.begin(), h.end()) < 0.05;
    detected += holm_adjust(shifted_p)[0] < 0.05;
  }
  EXPECT_LE(false_positives, binomial_bound(kRepetitions));
  EXPECT_GT(detected, kRepetitions * 8 / 10);
}

TEST(KendallDistanceTest, SameReversedAndTies) {
  const std::vector<double> x = {3, 2, 1};
  EXPECT_DOUBLE_EQ(*kendall_distance(x, x), 0.0);
  EXPECT_DOUBLE_EQ(*kendall_distance(x, std::vector<double>{1, 2, 3}), 1.0);
  // One swapped pair of three.
  EXPECT_DOUBLE_EQ(*kendall_distance(x, std::vector<double>{2, 3, 1}), 1.0 / 3);
  // A tie in one ordering only counts a half: (0, 1) tied, (0, 2) and (1, 2) agree.
  EXPECT_DOUBLE_EQ(*kendall_distance(x, std::vector<double>{2, 2, 1}), 0.5 / 3);
  EXPECT_FALSE(kendall_distance(std::vector<double>{1}, std::vector<double>{1}));
}

TEST(SampleQuantileTest, Type7) {
  const std::vector<double> v = {4, 1, 3, 2};
  EXPECT_DOUBLE_EQ(*sample_quantile(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(*sample_quantile(v, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(*sample_quantile(v, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(*sample_quantile(v, 0.1), 1.3);
  EXPECT_FALSE(sample_quantile(std::vector<double>{}, 0.5));
}

}  // namespace
}  // namespace arena
