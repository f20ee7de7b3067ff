// Tests for the CMDragons play-weight rule (stp/plays/cmdragons_rule.cpp): the weight is
// w0 * 4^(S-F) * (4/3)^(C-A) exactly while it stays inside its bounds, the floor and the
// ceiling hold and forget the history beyond them, only the play that ran changes, and the
// config names its bad field.
#include "stp/plays/cmdragons_rule.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace stp::plays {
namespace {

PlayResult result_of(char c) {
  switch (c) {
    case 'S':
      return PlayResult::kSucceeded;
    case 'C':
      return PlayResult::kCompleted;
    case 'A':
      return PlayResult::kAborted;
    default:
      return PlayResult::kFailed;
  }
}

TEST(CmdragonsRuleTest, OneResultMultipliesByItsFactor) {
  const CmdragonsConfig config;
  for (const auto& [c, factor] : {std::pair{'S', 4.0}, std::pair{'C', 4.0 / 3.0},
                                  std::pair{'A', 0.75}, std::pair{'F', 0.25}}) {
    CmdragonsRule rule(config, {2.0, 1.0});
    ASSERT_TRUE(rule.update(0, result_of(c), 0.5));
    EXPECT_DOUBLE_EQ(rule.weights()[0], 2.0 * factor) << c;
    EXPECT_EQ(rule.weights()[1], 1.0) << "another play changed on " << c;
  }
}

// 60 results in a fixed pattern that keeps 4^(S-F) (4/3)^(C-A) between 1/16 * (3/4)^4 and
// 4^3 * (4/3)^5, inside the default floor (0.01) and a ceiling of 1e6 (above the default 16, so
// that the closed form is exercised over a wide range) for w0 = 1.5. After every result the
// weight equals the closed form bit for bit.
TEST(CmdragonsRuleTest, WeightIsTheClosedFormExactly) {
  const std::string pattern = "SCCAFSCACCSAFFCASSCAAFACCFSSAFCACFSCAAFSCCSAFFSACCAASFFCSACS";
  ASSERT_EQ(pattern.size(), 60u);
  CmdragonsConfig wide;
  wide.max_weight = 1e6;
  CmdragonsRule rule(wide, {1.5, 1.0});
  int s = 0, c = 0, a = 0, f = 0;
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    const char r = pattern[i];
    s += r == 'S';
    c += r == 'C';
    a += r == 'A';
    f += r == 'F';
    ASSERT_GE(s - f, -2) << "the pattern must stay above the floor";
    ASSERT_LE(s - f, 3);
    ASSERT_GE(c - a, -4);
    ASSERT_LE(c - a, 5);
    ASSERT_TRUE(rule.update(0, result_of(r), 1.0));
    EXPECT_EQ(rule.weights()[0], 1.5 * std::pow(4.0, s - f) * std::pow(4.0 / 3.0, c - a))
        << "after " << i + 1 << " results";
  }
  EXPECT_EQ(rule.weights()[1], 1.0);
}

// A success and a failure cancel exactly, as do a completion and an abort, however many there
// are: the weight is recomputed from its counts, so it does not drift.
TEST(CmdragonsRuleTest, OppositeResultsCancelWithoutDrift) {
  CmdragonsRule rule(CmdragonsConfig{}, {0.3});
  for (int i = 0; i < 1000; ++i) {
    rule.update(0, PlayResult::kCompleted, 1.0);
    rule.update(0, PlayResult::kSucceeded, 1.0);
    rule.update(0, PlayResult::kAborted, 1.0);
    rule.update(0, PlayResult::kFailed, 1.0);
  }
  EXPECT_EQ(rule.weights()[0], 0.3);
}

// From 1: 1/4, 1/16, 1/64, then 1/256 < 0.01 is held at the floor; a success afterwards starts
// from the floor (0.04), not from 1/256 (the history below the floor is forgotten).
TEST(CmdragonsRuleTest, FloorHoldsAndForgetsTheHistoryBelowIt) {
  CmdragonsRule rule(CmdragonsConfig{}, {1.0});
  const double expected[] = {0.25, 0.0625, 0.015625, 0.01, 0.01};
  for (double e : expected) {
    rule.update(0, PlayResult::kFailed, 1.0);
    EXPECT_DOUBLE_EQ(rule.weights()[0], e);
  }
  rule.update(0, PlayResult::kSucceeded, 1.0);
  EXPECT_DOUBLE_EQ(rule.weights()[0], 0.04);
  rule.update(0, PlayResult::kAborted, 1.0);
  EXPECT_DOUBLE_EQ(rule.weights()[0], 0.03);
  rule.update(0, PlayResult::kAborted, 1.0);  // 0.0225
  rule.update(0, PlayResult::kAborted, 1.0);  // 0.016875
  rule.update(0, PlayResult::kAborted, 1.0);  // 0.01265625
  rule.update(0, PlayResult::kAborted, 1.0);  // 0.0094921875 < 0.01
  EXPECT_DOUBLE_EQ(rule.weights()[0], 0.01);
}

TEST(CmdragonsRuleTest, CeilingHoldsAndForgetsTheHistoryAboveIt) {
  CmdragonsConfig config;
  config.max_weight = 100.0;
  CmdragonsRule rule(config, {1.0});
  for (int i = 0; i < 3; ++i) rule.update(0, PlayResult::kSucceeded, 1.0);
  EXPECT_DOUBLE_EQ(rule.weights()[0], 64.0);
  rule.update(0, PlayResult::kSucceeded, 1.0);  // 256 > 100
  EXPECT_DOUBLE_EQ(rule.weights()[0], 100.0);
  rule.update(0, PlayResult::kSucceeded, 1.0);
  EXPECT_DOUBLE_EQ(rule.weights()[0], 100.0);
  rule.update(0, PlayResult::kFailed, 1.0);
  EXPECT_DOUBLE_EQ(rule.weights()[0], 25.0);
}

TEST(CmdragonsRuleTest, StartingWeightsAreClampedIntoTheBounds) {
  const CmdragonsRule rule(CmdragonsConfig{}, {1e9, 0.0, 0.5});
  EXPECT_EQ(rule.weights(), (std::vector<double>{16.0, 0.01, 0.5}));
}

// The documented default bounds (cmdragons_rule.h): two net successes above 1 reach the ceiling
// of 16 and no number of successes or completions passes it; a play that keeps completing
// (x4/3, the way a defensive play climbed to 875 before the ceiling) stops there too.
TEST(CmdragonsRuleTest, DefaultCeilingIsSixteen) {
  CmdragonsRule rule(CmdragonsConfig{}, {1.0, 1.0});
  rule.update(0, PlayResult::kSucceeded, 1.0);
  rule.update(0, PlayResult::kSucceeded, 1.0);
  EXPECT_DOUBLE_EQ(rule.weights()[0], 16.0);
  rule.update(0, PlayResult::kSucceeded, 1.0);
  EXPECT_DOUBLE_EQ(rule.weights()[0], 16.0);
  for (int i = 0; i < 40; ++i) rule.update(1, PlayResult::kCompleted, 1.0);
  EXPECT_DOUBLE_EQ(rule.weights()[1], 16.0);
  rule.update(1, PlayResult::kFailed, 1.0);
  rule.update(1, PlayResult::kFailed, 1.0);
  EXPECT_DOUBLE_EQ(rule.weights()[1], 1.0) << "two failures bring a play at the ceiling back to 1";
}

// When every outcome is a failure every play falls to the floor and stays there, and the plays
// at the floor are chosen uniformly: the team keeps trying all of them; the first success lifts
// one play to 4 times the others' chance.
TEST(CmdragonsRuleTest, AllFailuresLeaveEveryPlayAtTheFloorChosenUniformly) {
  CmdragonsRule rule(CmdragonsConfig{}, {1.0, 2.0, 0.5});
  for (int round = 0; round < 20; ++round)
    for (std::size_t play = 0; play < 3; ++play) rule.update(play, PlayResult::kFailed, 1.0);
  EXPECT_EQ(rule.weights(), (std::vector<double>{0.01, 0.01, 0.01}));
  const std::vector<double> p = rule.probabilities({true, true, true});
  for (double x : p) EXPECT_DOUBLE_EQ(x, 1.0 / 3.0);
  rule.update(1, PlayResult::kSucceeded, 1.0);
  const std::vector<double> q = rule.probabilities({true, true, true});
  EXPECT_DOUBLE_EQ(q[1], 4.0 / 6.0);
  EXPECT_DOUBLE_EQ(q[0], 1.0 / 6.0);
}

TEST(CmdragonsRuleTest, SelectsByWeightAndIgnoresTheProbability) {
  CmdragonsRule rule(CmdragonsConfig{}, {1.0, 1.0, 1.0});
  EXPECT_TRUE(rule.update(2, PlayResult::kSucceeded, 0.0));  // a probability it does not use
  const std::vector<double> p = rule.probabilities({true, false, true});
  EXPECT_DOUBLE_EQ(p[0], 0.2);
  EXPECT_EQ(p[1], 0.0);
  EXPECT_DOUBLE_EQ(p[2], 0.8);
  EXPECT_FALSE(rule.update(3, PlayResult::kSucceeded, 1.0));
  EXPECT_EQ(rule.weights(), (std::vector<double>{1.0, 1.0, 4.0}));
}

TEST(CmdragonsRuleTest, ValidateNamesTheBadField) {
  EXPECT_FALSE(CmdragonsConfig{}.validate().has_value());
  const auto first_word = [](CmdragonsConfig c) {
    const std::optional<std::string> bad = c.validate();
    return bad ? bad->substr(0, bad->find(' ')) : std::string("none");
  };
  CmdragonsConfig c;
  c.success_factor = 1.0;
  EXPECT_EQ(first_word(c), "success_factor");
  c = {};
  c.completion_factor = 0.9;
  EXPECT_EQ(first_word(c), "completion_factor");
  c = {};
  c.min_weight = 0.0;
  EXPECT_EQ(first_word(c), "min_weight");
  c = {};
  c.max_weight = c.min_weight;
  EXPECT_EQ(first_word(c), "max_weight");
  c = {};
  c.completion_factor = 1.0;  // completions and aborts ignored: allowed
  EXPECT_EQ(first_word(c), "none");
}

}  // namespace
}  // namespace stp::plays
