// Skill transition statistics (stp/skills/transition_stats.cpp, paper Table 11): counting,
// the percentages per skill, the table as text, the rows for JSON, merging.
#include "stp/skills/transition_stats.h"

#include <gtest/gtest.h>

#include <map>

namespace stp::skills {
namespace {

using S = Skill;
using C = Cause;

// The counts of the paper's Table 11 (the RoboDragons game).
TransitionStats table11() {
  TransitionStats t;
  t.add(S::kGotoBall, C::kCommand, S::kPosition, 209);
  t.add(S::kGotoBall, C::kGotAShot, S::kKick, 3);
  t.add(S::kGotoBall, C::kWithinDriveRange, S::kDriveToGoal, 67);
  t.add(S::kGotoBall, C::kCanSteal, S::kStealBall, 33);
  t.add(S::kGotoBall, C::kSpinOffWall, S::kSpinAtBall, 3);
  t.add(S::kGotoBall, C::kCanBump, S::kBumpToGoal, 20);
  t.add(S::kStealBall, C::kCommand, S::kPosition, 1);
  t.add(S::kStealBall, C::kBallAwayFromMe, S::kGotoBall, 14);
  t.add(S::kStealBall, C::kBallAwayFromOpp, S::kGotoBall, 18);
  t.add(S::kDriveToGoal, C::kCanKick, S::kKick, 15);
  t.add(S::kDriveToGoal, C::kBallTooFarToSide, S::kGotoBall, 52);
  t.add(S::kBumpToGoal, C::kCommand, S::kPosition, 1);
  t.add(S::kBumpToGoal, C::kTargetTooFar, S::kGotoBall, 19);
  t.add(S::kKick, C::kCommand, S::kPosition, 1);
  t.add(S::kKick, C::kBallNotOnFront, S::kGotoBall, 17);
  t.add(S::kSpinAtBall, C::kCommand, S::kPosition, 1);
  t.add(S::kSpinAtBall, C::kBallMoved, S::kGotoBall, 2);
  t.add(S::kPosition, C::kCommand, S::kGotoBall, 212);
  return t;
}

TEST(TransitionStatsTest, CountsBySkillCauseAndNextSkill) {
  TransitionStats t;
  t.add(S::kGotoBall, C::kWithinDriveRange, S::kDriveToGoal);
  t.add(S::kGotoBall, C::kWithinDriveRange, S::kDriveToGoal);
  t.add(S::kDriveToGoal, C::kCanKick, S::kKick);
  EXPECT_EQ(t.count(S::kGotoBall, C::kWithinDriveRange, S::kDriveToGoal), 2);
  EXPECT_EQ(t.count(S::kDriveToGoal, C::kCanKick, S::kKick), 1);
  EXPECT_EQ(t.count(S::kDriveToGoal, C::kBallTooFarToSide, S::kGotoBall), 0);
  EXPECT_EQ(t.total_from(S::kGotoBall), 2);
  EXPECT_EQ(t.total(), 3);
}

TEST(TransitionStatsTest, RowsReproduceTable11sPercentages) {
  const std::vector<TransitionRow> rows = table11().rows();
  ASSERT_EQ(rows.size(), 18u);
  // Table 11's order and its printed percentages (two decimals).
  EXPECT_EQ(rows[0],
            (TransitionRow{S::kGotoBall, C::kCommand, S::kPosition, 209, rows[0].percent, true}));
  EXPECT_NEAR(rows[0].percent, 62.39, 0.005);
  EXPECT_NEAR(rows[2].percent, 20.00, 0.005);
  EXPECT_FALSE(rows[1].first_of_skill);
  EXPECT_EQ(rows[6].skill, S::kStealBall);
  EXPECT_TRUE(rows[6].first_of_skill);
  EXPECT_NEAR(rows[7].percent, 42.42, 0.005);
  EXPECT_NEAR(rows[10].percent, 77.61, 0.005);  // DriveToGoal, BallTooFarToSide
  EXPECT_NEAR(rows[14].percent, 94.44, 0.005);  // Kick, BallNotOnFront
  EXPECT_EQ(rows[17].skill, S::kPosition);
  EXPECT_NEAR(rows[17].percent, 100.0, 1e-12);
}

TEST(TransitionStatsTest, PercentagesAddToAHundredPerSkill) {
  std::map<S, double> sum;
  for (const TransitionRow& r : table11().rows()) sum[r.skill] += r.percent;
  ASSERT_EQ(sum.size(), 7u);
  for (const auto& [skill, percent] : sum) EXPECT_NEAR(percent, 100.0, 1e-9) << to_string(skill);
}

TEST(TransitionStatsTest, PrintsAsTable11) {
  TransitionStats t;
  t.add(S::kPosition, C::kCommand, S::kGotoBall, 212);
  t.add(S::kStealBall, C::kBallAwayFromOpp, S::kGotoBall, 18);
  t.add(S::kStealBall, C::kCommand, S::kPosition, 1);
  t.add(S::kStealBall, C::kBallAwayFromMe, S::kGotoBall, 14);
  const std::string expected =
      "Skill      Cause            Transition  Count  Percent\n"
      "StealBall  Command          Position        1    3.03%\n"
      "           BallAwayFromMe   GotoBall       14   42.42%\n"
      "           BallAwayFromOpp  GotoBall       18   54.55%\n"
      "Position   Command          GotoBall      212  100.00%\n";
  EXPECT_EQ(t.table(), expected);
}

TEST(TransitionStatsTest, AnEmptyTableIsItsHeader) {
  EXPECT_EQ(TransitionStats{}.table(), "Skill  Cause  Transition  Count  Percent\n");
  EXPECT_TRUE(TransitionStats{}.rows().empty());
}

TEST(TransitionStatsTest, MergeAddsCounts) {
  TransitionStats a;
  a.add(S::kKick, C::kBallNotOnFront, S::kGotoBall, 2);
  TransitionStats b;
  b.add(S::kKick, C::kBallNotOnFront, S::kGotoBall, 3);
  b.add(S::kPosition, C::kCommand, S::kGotoBall, 1);
  a.merge(b);
  EXPECT_EQ(a.count(S::kKick, C::kBallNotOnFront, S::kGotoBall), 5);
  EXPECT_EQ(a.count(S::kPosition, C::kCommand, S::kGotoBall), 1);
  EXPECT_EQ(a.total(), 6);
  EXPECT_EQ(b.total(), 4);  // the source is unchanged
  // Merging per-robot tables in either order gives the same team table.
  TransitionStats ab = table11();
  ab.merge(b);
  TransitionStats ba = b;
  ba.merge(table11());
  EXPECT_EQ(ab, ba);
  EXPECT_EQ(ab.table(), ba.table());
}

}  // namespace
}  // namespace stp::skills
