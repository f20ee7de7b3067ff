// The statistics behind tournament standings and `arena ab`: how sure we are that one playbook
// or team config beats another, from goal differences measured on seeds.
// The paper judges STP by competition results (Sect. 6.1); a simulator can replay the same
// seeds for both sides, so comparisons here are paired: A and B play the same seed, colour and
// opponent, and only their difference matters.
//
// Every function is pure; the bootstrap draws only from the sim::wire::RandomStream passed in
// (DESIGN.md section 4), so a result is a function of its inputs and the stream's state. Where
// there is no answer (an empty sample, a level outside (0, 1)) a function returns nothing.
//
// The distributions (normal, binomial, Student's t) are Boost.Math's. Written here is only what
// no library offers in this form: the exact null distribution of Wilcoxon's W+ with its
// conventions, the seeded bootstrap, Wilson's interval, Holm's adjustment and the sample size.
//
// Conventions, chosen once here:
//  - Wilcoxon signed-rank: zero differences are dropped before ranking (Wilcoxon's original
//    convention, scipy's zero_method="wilcox"); tied |d| get the average of their ranks. Exact
//    null distribution (by counting subsets of ranks) when 1 <= n <= 30 and no |d| are tied;
//    otherwise the normal approximation with continuity correction (0.5) and the tie
//    correction of the variance, sum(t^3 - t) / 48. Two-sided p = min(1, 2 min(P(W+ <= w),
//    P(W+ >= w))).
//  - Sign test: exact binomial with p = 1/2, zeros dropped, two-sided p = min(1, 2 P(X <= k))
//    with k the smaller of the two counts.
//  - Bootstrap: percentile interval (Efron and Tibshirani 1993, ch. 13) with the quantiles of
//    the resampled means interpolated linearly between order statistics (Hyndman and Fan 1996,
//    type 7, R's default). Each resample draws n indices with RandomStream::below(n).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "sim/wire/random_stream.h"

namespace arena {

struct Interval {
  double low = 0.0;
  double high = 0.0;
  bool contains(double x) const { return low <= x && x <= high; }
  bool operator==(const Interval&) const = default;
};

// Standard normal distribution function (Boost.Math); NaN for NaN.
double normal_cdf(double x);
// Its inverse (Boost.Math). -inf at p <= 0, +inf at p >= 1, NaN for NaN.
double normal_quantile(double p);

// The arithmetic mean; nothing for an empty sample.
std::optional<double> mean(std::span<const double> sample);
// The sample standard deviation (divisor n - 1); nothing for fewer than 2 values.
std::optional<double> sample_standard_deviation(std::span<const double> sample);

// Percentile bootstrap interval of the mean at `level` (0.95 for 95 %) from `resamples`
// resamples. Nothing for an empty sample, resamples < 1 or a level outside (0, 1). The result
// depends on the order of `sample` (index i is drawn, not value x): sort first when the order
// is arbitrary. A constant sample gives that constant at both ends.
std::optional<Interval> bootstrap_mean_interval(std::span<const double> sample, double level,
                                                int resamples, sim::wire::RandomStream& rng);
// The same on the paired differences b_i - a_i (the shorter span sets the number of pairs).
std::optional<Interval> paired_bootstrap_mean_interval(std::span<const double> a,
                                                       std::span<const double> b, double level,
                                                       int resamples, sim::wire::RandomStream& rng);

// Wilson score interval for a proportion of `successes` in `trials` (E. B. Wilson, "Probable
// inference, the law of succession, and statistical inference", JASA 22, 1927), without
// continuity correction: the interval R's prop.test(correct = FALSE) gives. Unlike the
// normal (Wald) interval it stays inside [0, 1] and is not empty at 0 or n successes.
// Nothing when trials < 1, successes outside [0, trials] or level outside (0, 1).
std::optional<Interval> wilson_interval(std::int64_t successes, std::int64_t trials,
                                        double level = 0.95);

// The difference of two independent proportions, s_b/n_b - s_a/n_a, by Newcombe's hybrid score
// interval from the two Wilson intervals (R. G. Newcombe, "Interval estimation for the
// difference between independent proportions: comparison of eleven methods", Statistics in
// Medicine 17, 1998, method 10): with p the proportions and [l, u] their Wilson intervals,
//   [d - sqrt((p_b - l_b)^2 + (u_a - p_a)^2),  d + sqrt((u_b - p_b)^2 + (p_a - l_a)^2)].
// Nothing when either side has no trials or its counts are out of range.
std::optional<Interval> newcombe_difference_interval(std::int64_t successes_a,
                                                     std::int64_t trials_a,
                                                     std::int64_t successes_b,
                                                     std::int64_t trials_b, double level = 0.95);

enum class WilcoxonMethod { kNoData, kExact, kNormalApproximation };

struct WilcoxonResult {
  int n = 0;              // nonzero differences, the ones ranked
  int zeros_dropped = 0;  // differences equal to 0
  double w_plus = 0.0;    // sum of the ranks of the positive differences
  double w_minus = 0.0;   // sum of the ranks of the negative differences
  double p_value = 1.0;   // two-sided; 1 when nothing is left to rank
  WilcoxonMethod method = WilcoxonMethod::kNoData;
};
// Wilcoxon signed-rank test of "the differences are symmetric about 0" (F. Wilcoxon,
// "Individual comparisons by ranking methods", Biometrics Bulletin 1, 1945), conventions in
// the header comment.
WilcoxonResult wilcoxon_signed_rank(std::span<const double> differences);

// Exact two-sided sign test: the probability under Binomial(n, 1/2), n = positives + negatives,
// of a split at least as uneven as the one seen (Boost.Math's binomial distribution). 1 when
// n = 0.
double sign_test_p_value(std::int64_t positives, std::int64_t negatives);

// Pairs needed for a paired comparison to detect a mean difference `effect` with standard
// deviation `sd` of the differences, two-sided at `alpha` with the given power (normal
// approximation): n = ((z_{1 - alpha/2} + z_{power}) sd / effect)^2, rounded up, at least 1.
// Nothing when effect is 0 or the numbers are not finite or out of range, or when n would not
// fit an int64 (an effect too small to detect by any feasible run).
std::optional<std::int64_t> paired_sample_size(double effect, double sd, double alpha = 0.05,
                                               double power = 0.8);

struct ComparisonConfig {
  double alpha = 0.05;  // significance level; the CI is at level 1 - alpha
  double power = 0.8;   // for the number of seeds that would be needed
  int bootstrap_resamples = 10000;
};

enum class Verdict { kABetter, kBBetter, kNoDifference };

// The paired comparison of `arena ab` from a_i, b_i: the goal differences of A and of B on the
// same seed, colour and opponent. The difference is b_i - a_i, so a positive mean difference
// means B scored better than A.
struct PairedComparison {
  int pairs = 0;     // min(|a|, |b|); values of the longer input past it are ignored
  int unpaired = 0;  // ||a| - |b||
  std::optional<double> mean_a;
  std::optional<double> mean_b;
  std::optional<double> mean_difference;  // mean of b_i - a_i
  std::optional<double> difference_sd;    // sample standard deviation of b_i - a_i
  std::optional<Interval> difference_ci;  // bootstrap, at level 1 - alpha
  int b_better_pairs = 0;                 // b_i > a_i
  int a_better_pairs = 0;                 // b_i < a_i
  int tied_pairs = 0;                     // b_i == a_i
  WilcoxonResult wilcoxon;
  double sign_test_p = 1.0;
  // Pairs that would detect the observed mean difference with the observed spread (see
  // paired_sample_size); nothing when the difference is 0 or fewer than 2 pairs were seen.
  std::optional<std::int64_t> seeds_needed;
  // Significant when Wilcoxon's p < alpha and the CI excludes 0; the side of the CI says who
  // is better. Otherwise kNoDifference.
  Verdict verdict = Verdict::kNoDifference;
  // "A better", "B better", or "no significant difference at this sample size (about N seeds
  // would be needed to detect the observed effect of X goals)", X = |mean difference| to two
  // decimals. The parenthesis says instead why there is no N when the effect is 0, too small,
  // or fewer than 2 pairs were seen, and says "run more seeds" when N is not more than the
  // pairs already run (the normal approximation is optimistic for few or tied pairs).
  std::string verdict_text;
};

PairedComparison compare_paired(std::span<const double> a, std::span<const double> b,
                                const ComparisonConfig& config, sim::wire::RandomStream& rng);

// The regression gate of CI: B (the candidate) is significantly worse than A (the baseline).
bool gate_fails(const PairedComparison& comparison);

// Holm's step-down adjustment of m p-values for the family-wise error rate (S. Holm, "A simple
// sequentially rejective multiple test procedure", Scand. J. Statist. 6, 1979): with the p-values
// sorted, p_(1) <= ... <= p_(m), the adjusted p_(i) is max_{j <= i} min(1, (m - j + 1) p_(j));
// rejecting every hypothesis whose adjusted p is below alpha keeps the probability of any false
// rejection at most alpha whatever the dependence between the tests. The result is in the input's
// order (R's p.adjust(method = "holm")); ties keep their input order.
std::vector<double> holm_adjust(std::span<const double> p_values);

// Welch's two-sample t-test of the means of a and b without assuming equal variances (B. L.
// Welch, "The generalization of Student's problem when several different population variances
// are involved", Biometrika 34, 1947): t = (mean a - mean b) / sqrt(s_a^2 / n_a + s_b^2 / n_b)
// with the Welch-Satterthwaite degrees of freedom, p from Student's t distribution
// (Boost.Math). Nothing when either sample has fewer than 2 values. When both samples are
// constant (no spread) t is +-inf for different means (p 0 on the side of the difference) and
// 0 for equal ones (p 1 two-sided, 0.5 one-sided).
struct WelchResult {
  int n_a = 0;
  int n_b = 0;
  double mean_difference = 0.0;  // mean a - mean b
  double t = 0.0;
  double df = 0.0;
  double p_two_sided = 1.0;
  double p_greater = 1.0;  // H1: mean a > mean b
};
std::optional<WelchResult> welch_t_test(std::span<const double> a, std::span<const double> b);

// Kendall's distance between two orderings of the same items given by scores (higher first):
// the fraction of item pairs ordered oppositely, a pair tied in one ordering and not in the
// other counting 1/2 (0: the same ranking, 1: reversed). Nothing for fewer than 2 items or
// different sizes.
std::optional<double> kendall_distance(std::span<const double> x, std::span<const double> y);

// Quantile p of a sample, interpolated between order statistics (Hyndman and Fan 1996 type 7);
// nothing for an empty sample or p outside [0, 1].
std::optional<double> sample_quantile(std::span<const double> sample, double p);

}  // namespace arena
