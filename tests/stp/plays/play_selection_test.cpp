// Tests for play selection (stp/plays/play_selection.cpp, paper section 5.4): frequencies match
// the normalised weights of the applicable plays, plays outside the mask are never chosen, one
// draw per selection, and bad weights fall back to a uniform choice instead of failing.
#include "stp/plays/play_selection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "stp/plays/adaptation_rule.h"

namespace stp::plays {
namespace {

using sim::wire::RandomStream;

// Pearson's chi-square of observed counts against expected probabilities (those > 0 only).
double chi_square(const std::vector<int>& counts, const std::vector<double>& p, int draws) {
  double chi2 = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p[i] <= 0.0) continue;
    const double expected = p[i] * draws;
    chi2 += (counts[i] - expected) * (counts[i] - expected) / expected;
  }
  return chi2;
}

TEST(PlaySelectionTest, ProbabilitiesAreWeightsOverTheApplicableSum) {
  const std::vector<double> p = selection_probabilities({1, 2, 3, 4}, {true, true, false, true});
  ASSERT_EQ(p.size(), 4u);
  EXPECT_DOUBLE_EQ(p[0], 1.0 / 7.0);
  EXPECT_DOUBLE_EQ(p[1], 2.0 / 7.0);
  EXPECT_EQ(p[2], 0.0);
  EXPECT_DOUBLE_EQ(p[3], 4.0 / 7.0);
}

// 700000 draws from weights 1, 2, (3 not applicable), 4: expected counts 100000, 200000, 0,
// 400000. Two degrees of freedom; 13.82 is the 99.9 % quantile of chi-square(2), so a correct
// sampler passes for all but one seed in a thousand (the seed is fixed, so the result is too).
// A sampler off by 0.003 in one probability (0.1459 instead of 1/7, the difference taken from
// the last play) gives a chi-square of about 2 + 700000 * (0.003^2 / (1/7) + 0.003^2 / (4/7))
// = 57 on average: far above the threshold.
TEST(PlaySelectionTest, FrequenciesMatchNormalisedWeights) {
  const std::vector<double> w = {1, 2, 3, 4};
  const std::vector<bool> mask = {true, true, false, true};
  RandomStream rng(7, "selection-test");
  constexpr int kDraws = 700000;
  std::vector<int> counts(4, 0);
  for (int i = 0; i < kDraws; ++i) {
    const std::optional<PlaySelection> s = select_play(w, mask, rng);
    ASSERT_TRUE(s.has_value());
    ++counts[s->play];
  }
  EXPECT_EQ(counts[2], 0) << "a play that is not applicable was chosen";
  const double chi2 = chi_square(counts, selection_probabilities(w, mask), kDraws);
  EXPECT_LT(chi2, 13.82) << counts[0] << " " << counts[1] << " " << counts[3];
}

TEST(PlaySelectionTest, ReportsTheProbabilityOfTheChosenPlay) {
  RandomStream rng(1, "selection-test");
  for (int i = 0; i < 100; ++i) {
    const std::optional<PlaySelection> s = select_play({1, 3}, {true, true}, rng);
    ASSERT_TRUE(s.has_value());
    EXPECT_DOUBLE_EQ(s->probability, s->play == 0 ? 0.25 : 0.75);
  }
  const std::optional<PlaySelection> only = select_play({1, 3}, {false, true}, rng);
  ASSERT_TRUE(only.has_value());
  EXPECT_EQ(only->play, 1u);
  EXPECT_EQ(only->probability, 1.0);
}

// Determinism (DESIGN.md section 4): one uniform draw per selection whatever the weights, and
// none when nothing is applicable, so a change of weights never shifts later draws.
TEST(PlaySelectionTest, TakesOneDrawPerSelectionAndNoneWithoutCandidates) {
  RandomStream rng(3, "selection-test");
  RandomStream twin = rng;
  ASSERT_TRUE(select_play({5, 1, 1e-9}, {true, true, true}, rng).has_value());
  twin.uniform();
  EXPECT_EQ(rng.next_u64(), twin.next_u64());

  EXPECT_FALSE(select_play({1, 2}, {false, false}, rng).has_value());
  EXPECT_FALSE(select_play({}, {}, rng).has_value());
  EXPECT_EQ(rng.next_u64(), twin.next_u64());
}

// The inverse-CDF draw: with weights 1 and 3, a uniform below 1/4 chooses play 0, and the
// play follows from the stream's next uniform alone (2000 seeds: a boundary misplaced by
// 0.005 is crossed by some seed's uniform with probability 1 - 0.995^2000 > 0.9999).
TEST(PlaySelectionTest, ChoosesByTheCumulativeWeights) {
  for (std::uint64_t seed = 0; seed < 2000; ++seed) {
    RandomStream rng(seed, "selection-test");
    RandomStream peek = rng;
    const double u = peek.uniform();
    const std::optional<PlaySelection> s = select_play({1, 0, 3}, {true, true, true}, rng);
    ASSERT_TRUE(s.has_value());
    EXPECT_EQ(s->play, u < 0.25 ? 0u : 2u) << "u = " << u;
  }
}

TEST(PlaySelectionTest, BadWeightsFallBackToUniformOverTheApplicablePlays) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  // A NaN or negative weight counts as 0; the positive one takes everything.
  EXPECT_EQ(selection_probabilities({nan, -1, 2}, {true, true, true}),
            (std::vector<double>{0, 0, 1}));
  // No usable weight at all: every applicable play equally likely.
  EXPECT_EQ(selection_probabilities({0, nan, inf}, {true, false, true}),
            (std::vector<double>{0.5, 0, 0.5}));
  // A mask shorter than the weights: the plays past its end are not applicable.
  EXPECT_EQ(selection_probabilities({1, 1, 1}, {true}), (std::vector<double>{1, 0, 0}));
  EXPECT_EQ(selection_probabilities({1, 1}, {false, false}), (std::vector<double>{0, 0}));
}

// A rule's own distribution is what select() draws from: Exp3 with gamma = 0.6 on weights 1, 3
// plays (0.4 * 1/4 + 0.3, 0.4 * 3/4 + 0.3) = (0.4, 0.6), not the weights' (0.25, 0.75).
// 20000 draws: expected counts 8000 and 12000, one degree of freedom, 10.83 the 99.9 % quantile.
TEST(PlaySelectionTest, RuleSelectionFollowsTheRulesDistribution) {
  AdaptationConfig config;
  config.rule = RuleKind::kExp3;
  config.exp3.gamma = 0.6;
  const AdaptationRule rule(config, {1, 3});
  const std::vector<bool> mask = {true, true};
  const std::vector<double> p = rule.probabilities(mask);
  EXPECT_DOUBLE_EQ(p[0], 0.4);
  EXPECT_DOUBLE_EQ(p[1], 0.6);
  RandomStream rng(11, "selection-test");
  constexpr int kDraws = 20000;
  std::vector<int> counts(2, 0);
  for (int i = 0; i < kDraws; ++i) {
    const std::optional<PlaySelection> s = rule.select(mask, rng);
    ASSERT_TRUE(s.has_value());
    ++counts[s->play];
    EXPECT_DOUBLE_EQ(s->probability, p[s->play]);
  }
  EXPECT_LT(chi_square(counts, p, kDraws), 10.83) << counts[0] << " " << counts[1];
}

}  // namespace
}  // namespace stp::plays
