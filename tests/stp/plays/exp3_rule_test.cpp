// Tests for Exp3 (stp/plays/exp3_rule.cpp): the mixed distribution over the applicable plays,
// the importance-weighted update computed by hand, the tuned gamma of Auer et al., refusal of
// impossible probabilities, and weights that stay finite over long runs. (Its regret on a
// stochastic bandit, against its bound, is tested through the bandit tool in
// tests/arena/bandit_test.cpp.)
#include "stp/plays/exp3_rule.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace stp::plays {
namespace {

Exp3Rule make(double gamma, std::vector<double> w) {
  return Exp3Rule(Exp3Config{gamma}, w);
}

TEST(Exp3RuleTest, MixesWeightsWithUniformExploration) {
  // (1 - 0.3) w / 4 + 0.3 / 3
  const std::vector<double> p = make(0.3, {1, 1, 2}).probabilities({true, true, true});
  EXPECT_DOUBLE_EQ(p[0], 0.275);
  EXPECT_DOUBLE_EQ(p[1], 0.275);
  EXPECT_DOUBLE_EQ(p[2], 0.45);
}

// Sleeping plays: the distribution is over the applicable ones (k = 2), exploration included.
TEST(Exp3RuleTest, DistributionIsOverTheApplicablePlaysOnly) {
  const std::vector<double> p = make(0.3, {1, 1, 2}).probabilities({true, false, true});
  EXPECT_DOUBLE_EQ(p[0], 0.7 / 3.0 + 0.15);
  EXPECT_EQ(p[1], 0.0);
  EXPECT_DOUBLE_EQ(p[2], 0.7 * 2.0 / 3.0 + 0.15);
  EXPECT_EQ(make(0.3, {1, 1}).probabilities({false, false}), (std::vector<double>{0, 0}));
}

// gamma = 0.5, N = 2 plays: a success chosen with p = 0.5 multiplies the weight by
// exp(0.5 * (1 / 0.5) / 2) = e^0.5; a completion (reward 0.75) chosen with p = 0.25 by
// exp(0.5 * 3 / 2) = e^0.75; a failure (reward 0) changes nothing.
TEST(Exp3RuleTest, UpdateIsImportanceWeightedByTheSelectionProbability) {
  Exp3Rule rule = make(0.5, {1, 1});
  ASSERT_TRUE(rule.update(0, PlayResult::kSucceeded, 0.5));
  const double e = std::exp(0.5);
  EXPECT_DOUBLE_EQ(rule.weights()[0], 2.0 * e / (1.0 + e));  // sums to the starting total 2
  EXPECT_DOUBLE_EQ(rule.weights()[1], 2.0 / (1.0 + e));
  EXPECT_DOUBLE_EQ(rule.probabilities({true, true})[0], 0.5 * e / (1.0 + e) + 0.25);

  ASSERT_TRUE(rule.update(1, PlayResult::kCompleted, 0.25));
  const double ratio = std::exp(0.5) / std::exp(0.75);  // w0 / w1
  EXPECT_DOUBLE_EQ(rule.weights()[0] / rule.weights()[1], ratio);

  const std::vector<double> before = rule.weights();
  ASSERT_TRUE(rule.update(0, PlayResult::kFailed, 0.1));
  EXPECT_EQ(rule.weights(), before);
}

TEST(Exp3RuleTest, RefusesImpossibleProbabilitiesAndUnknownPlays) {
  Exp3Rule rule = make(0.2, {1, 1});
  EXPECT_FALSE(rule.update(0, PlayResult::kSucceeded, 0.0));
  EXPECT_FALSE(rule.update(0, PlayResult::kSucceeded, 1.5));
  EXPECT_FALSE(rule.update(0, PlayResult::kSucceeded, std::nan("")));
  EXPECT_FALSE(rule.update(2, PlayResult::kSucceeded, 0.5));
  EXPECT_EQ(rule.weights(), (std::vector<double>{1, 1}));
}

// Corollary 3.2: gamma = min(1, sqrt(K ln K / ((e - 1) g))).
TEST(Exp3RuleTest, TunedGammaIsAuerEtAlsCorollary) {
  EXPECT_NEAR(exp3_tuned_gamma(5, 100), std::sqrt(5 * std::log(5.0) / (1.718281828 * 100)), 1e-9);
  EXPECT_NEAR(exp3_tuned_gamma(5, 100), 0.2164, 1e-4);  // the default gamma, 0.2, rounded
  EXPECT_EQ(exp3_tuned_gamma(5, 1), 1.0);               // clamped
  EXPECT_EQ(exp3_tuned_gamma(1, 1000), 1.0);            // one arm: nothing to learn
  EXPECT_FALSE(Exp3Config{}.validate().has_value());
  EXPECT_EQ(Exp3Config{0.0}.validate().value_or(""), "gamma must be in (0, 1], got 0");
  EXPECT_TRUE(Exp3Config{1.5}.validate().has_value());
  EXPECT_FALSE(Exp3Config{1.0}.validate().has_value());
}

// 100000 successes of the same play chosen at the smallest probability Exp3 can give it
// (gamma / K) would take its weight to e^100000; the weights stay finite and the distribution
// a distribution, the winner taking all but the exploration share.
TEST(Exp3RuleTest, WeightsStayFiniteOverLongRuns) {
  Exp3Rule rule = make(0.1, {1, 1, 1});
  for (int i = 0; i < 100000; ++i) rule.update(1, PlayResult::kSucceeded, 0.1 / 3.0);
  const std::vector<double> p = rule.probabilities({true, true, true});
  EXPECT_NEAR(p[1], 0.9 + 0.1 / 3.0, 1e-12);
  EXPECT_NEAR(p[0], 0.1 / 3.0, 1e-12);
  EXPECT_NEAR(p[0] + p[1] + p[2], 1.0, 1e-12);
  for (double w : rule.weights()) EXPECT_TRUE(std::isfinite(w));
}

}  // namespace
}  // namespace stp::plays
