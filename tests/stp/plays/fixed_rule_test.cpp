// Tests for the `none` rule (stp/plays/fixed_rule.cpp): the playbook's weights never change,
// whatever the results, and selection is by those weights.
#include "stp/plays/fixed_rule.h"

#include <gtest/gtest.h>

namespace stp::plays {
namespace {

TEST(FixedRuleTest, WeightsNeverChange) {
  FixedRule rule({2.0, 0.5, 1.0});
  for (int i = 0; i < 50; ++i) {
    EXPECT_TRUE(rule.update(i % 3, i % 2 ? PlayResult::kSucceeded : PlayResult::kFailed, 0.3));
  }
  EXPECT_EQ(rule.weights(), (std::vector<double>{2.0, 0.5, 1.0}));
  EXPECT_FALSE(rule.update(3, PlayResult::kSucceeded, 0.3));
}

TEST(FixedRuleTest, SelectsByThePlaybookWeights) {
  const FixedRule rule({2.0, 0.5, 1.0});
  const std::vector<double> p = rule.probabilities({true, false, true});
  EXPECT_DOUBLE_EQ(p[0], 2.0 / 3.0);
  EXPECT_EQ(p[1], 0.0);
  EXPECT_DOUBLE_EQ(p[2], 1.0 / 3.0);
}

}  // namespace
}  // namespace stp::plays
