// Tests for randomized weighted majority (stp/plays/rwm_rule.cpp): selection by the normalised
// weights, the importance-weighted beta^(loss / p) update by hand, the tuned beta, and refusal
// of impossible probabilities.
#include "stp/plays/rwm_rule.h"

#include <gtest/gtest.h>

#include <cmath>

namespace stp::plays {
namespace {

TEST(RwmRuleTest, SelectsByTheNormalisedWeights) {
  const RwmRule rule(RwmConfig{0.9}, {1, 3, 4});
  const std::vector<double> p = rule.probabilities({true, true, false});
  EXPECT_DOUBLE_EQ(p[0], 0.25);
  EXPECT_DOUBLE_EQ(p[1], 0.75);
  EXPECT_EQ(p[2], 0.0);
}

// beta = 1/2: a failure (loss 1) chosen with p = 1/2 multiplies by (1/2)^2 = 1/4, so the
// weights 1, 1 become 1/4, 1 and the distribution (0.2, 0.8); a completion (loss 1/4) chosen
// with p = 0.8 multiplies by (1/2)^(0.3125); a success (loss 0) changes nothing.
TEST(RwmRuleTest, UpdateIsBetaToTheImportanceWeightedLoss) {
  RwmRule rule(RwmConfig{0.5}, {1, 1});
  ASSERT_TRUE(rule.update(0, PlayResult::kFailed, 0.5));
  EXPECT_DOUBLE_EQ(rule.probabilities({true, true})[0], 0.2);
  EXPECT_DOUBLE_EQ(rule.weights()[0], 0.4);  // proportional to (1/4, 1), summing to 2
  EXPECT_DOUBLE_EQ(rule.weights()[1], 1.6);

  ASSERT_TRUE(rule.update(1, PlayResult::kCompleted, 0.8));
  EXPECT_DOUBLE_EQ(rule.weights()[1] / rule.weights()[0], std::pow(0.5, 0.3125) / 0.25);

  const std::vector<double> before = rule.weights();
  ASSERT_TRUE(rule.update(1, PlayResult::kSucceeded, 0.3));
  EXPECT_EQ(rule.weights(), before);
  // An abort (loss 3/4) at p = 3/4 is one full factor of beta.
  ASSERT_TRUE(rule.update(0, PlayResult::kAborted, 0.75));
  EXPECT_DOUBLE_EQ(rule.weights()[1] / rule.weights()[0], std::pow(0.5, 0.3125) / 0.125);
}

TEST(RwmRuleTest, RefusesImpossibleProbabilitiesAndUnknownPlays) {
  RwmRule rule(RwmConfig{}, {1, 1});
  EXPECT_FALSE(rule.update(0, PlayResult::kFailed, 0.0));
  EXPECT_FALSE(rule.update(0, PlayResult::kFailed, -0.5));
  EXPECT_FALSE(rule.update(0, PlayResult::kFailed, 2.0));
  EXPECT_FALSE(rule.update(5, PlayResult::kFailed, 0.5));
  EXPECT_EQ(rule.weights(), (std::vector<double>{1, 1}));
}

// e^-eta with eta = sqrt(2 ln K / (T K)) (Bubeck and Cesa-Bianchi 2012, Theorem 3.1).
TEST(RwmRuleTest, TunedBetaAndValidation) {
  EXPECT_NEAR(rwm_tuned_beta(5, 100), std::exp(-std::sqrt(2 * std::log(5.0) / 500)), 1e-12);
  EXPECT_NEAR(rwm_tuned_beta(5, 100), 0.9229, 1e-4);  // the default beta, 0.92, rounded
  EXPECT_EQ(rwm_tuned_beta(1, 100), 0.5);
  EXPECT_FALSE(RwmConfig{}.validate().has_value());
  EXPECT_EQ(RwmConfig{1.0}.validate().value_or(""), "beta must be in (0, 1), got 1");
  EXPECT_TRUE(RwmConfig{0.0}.validate().has_value());
}

// Losses only shrink weights; a play hammered at a tiny probability goes to weight 0 in the
// distribution but nothing becomes NaN, and the other plays share everything.
TEST(RwmRuleTest, HugeImportanceWeightsStayFinite) {
  RwmRule rule(RwmConfig{0.5}, {1, 1, 1});
  for (int i = 0; i < 1000; ++i) rule.update(0, PlayResult::kFailed, 1e-300);
  const std::vector<double> p = rule.probabilities({true, true, true});
  EXPECT_EQ(p[0], 0.0);
  EXPECT_DOUBLE_EQ(p[1], 0.5);
  EXPECT_DOUBLE_EQ(p[2], 0.5);
  EXPECT_EQ(rule.probabilities({true, false, false}), (std::vector<double>{1, 0, 0}));
}

}  // namespace
}  // namespace stp::plays
