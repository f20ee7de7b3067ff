// BumpToGoal (stp/skills/bump_to_goal.cpp, paper Table 11): lined up behind a ball near the
// target, the shoot tactic pushes it straight through; a target that moves far away ends it.
#include "stp/skills/bump_to_goal.h"

#include <gtest/gtest.h>

#include "skill_test_world.h"
#include "stp/skills/skill_machine.h"

namespace stp::skills {
namespace {

using namespace stp::skills::test;

constexpr double kTol = 1e-9;

TEST(BumpToGoalTest, PushesABallNearTheTargetStraightThrough) {
  // The ball 0.4 m from the aim point, the robot right behind it, 50 mm short of touching.
  const Vec2 ball{1.0, 0.0};
  auto b = belief_with({1.0 - kTouch - 0.05, 0.0}, 0.0, ball);
  SkillMachine m;
  const nav::RobotCommand c = m.execute(move_ball({1.4, 0.0}, KickMode::kKickIfWeCan), b, kId);
  ASSERT_EQ(m.skill(), Skill::kBumpToGoal);
  EXPECT_EQ(m.stats().count(Skill::kGotoBall, Cause::kCanBump, Skill::kBumpToGoal), 1);
  EXPECT_EQ(c.mode, nav::CommandMode::kMove);
  EXPECT_NEAR(c.target_m.x, 1.3, kTol);
  EXPECT_NEAR(c.target_m.y, 0.0, kTol);
  EXPECT_NEAR(c.max_speed_mps, 1.5, kTol);
  EXPECT_FALSE(c.dribble);
}

TEST(BumpToGoalTest, OnlyTheShootAndChargeTacticsBump) {
  const Vec2 ball{1.0, 0.0};
  auto b = belief_with({1.0 - kTouch - 0.05, 0.0}, 0.0, ball);
  SkillMachine m;
  m.execute(move_ball({1.4, 0.0}, KickMode::kKickIfWeCan, TacticKind::kPass), b, kId);
  EXPECT_EQ(m.skill(), Skill::kGotoBall);
  SkillMachine charge;
  // Charging bumps whatever the distance to the target.
  charge.execute(move_ball({2.0, 0.0}, KickMode::kKickIfWeCan, TacticKind::kCharge), b, kId);
  EXPECT_EQ(charge.skill(), Skill::kBumpToGoal);
}

TEST(BumpToGoalTest, ATargetTooFarEndsTheBump) {
  const Vec2 ball{1.0, 0.0};
  auto b = belief_with({1.0 - kTouch - 0.05, 0.0}, 0.0, ball);
  SkillMachine m;
  m.execute(move_ball({1.4, 0.0}, KickMode::kKickIfWeCan), b, kId);
  ASSERT_EQ(m.skill(), Skill::kBumpToGoal);
  next_frame(b);
  m.execute(move_ball({1.7, 0.0}, KickMode::kKickIfWeCan), b, kId);  // 0.7 m: keep bumping
  EXPECT_EQ(m.skill(), Skill::kBumpToGoal);
  next_frame(b);
  m.execute(move_ball({1.9, 0.0}, KickMode::kKickIfWeCan), b, kId);  // 0.9 m > 0.8 m
  EXPECT_EQ(m.skill(), Skill::kGotoBall);
  EXPECT_EQ(m.stats().count(Skill::kBumpToGoal, Cause::kTargetTooFar, Skill::kGotoBall), 1);
}

}  // namespace
}  // namespace stp::skills
