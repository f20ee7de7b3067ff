// Tests for the outcome -> reward table (stp/plays/outcome_reward.cpp): the documented values,
// ordered, in [0, 1], symmetric about 1/2 (a zero-sum game), and losses are 1 - reward.
#include "stp/plays/outcome_reward.h"

#include <gtest/gtest.h>

namespace stp::plays {
namespace {

TEST(OutcomeRewardTest, TableValues) {
  EXPECT_EQ(outcome_reward(PlayResult::kSucceeded), 1.0);
  EXPECT_EQ(outcome_reward(PlayResult::kCompleted), 0.75);
  EXPECT_EQ(outcome_reward(PlayResult::kAborted), 0.25);
  EXPECT_EQ(outcome_reward(PlayResult::kFailed), 0.0);
}

TEST(OutcomeRewardTest, SymmetricAndLossIsOneMinusReward) {
  EXPECT_EQ(outcome_reward(PlayResult::kSucceeded) + outcome_reward(PlayResult::kFailed), 1.0);
  EXPECT_EQ(outcome_reward(PlayResult::kCompleted) + outcome_reward(PlayResult::kAborted), 1.0);
  for (PlayResult r : {PlayResult::kSucceeded, PlayResult::kCompleted, PlayResult::kAborted,
                       PlayResult::kFailed}) {
    EXPECT_EQ(outcome_loss(r), 1.0 - outcome_reward(r)) << to_string(r);
  }
}

}  // namespace
}  // namespace stp::plays
