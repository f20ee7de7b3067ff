// StealBall (stp/skills/steal_ball.cpp, paper Table 11 and Fig. 8 (a)-(b)): entered from
// GotoBall when an opponent holds the ball, it drives into the ball from the side toward our
// target and gives up when the ball leaves the opponent or us.
#include "stp/skills/steal_ball.h"

#include <gtest/gtest.h>

#include "skill_test_world.h"
#include "stp/skills/skill_machine.h"

namespace stp::skills {
namespace {

using namespace stp::skills::test;

constexpr double kTol = 1e-9;
constexpr double kReach = 0.09 + 0.0215;  // robot radius + ball radius

TEST(StealBallTest, DrivesIntoTheBallAcrossTheOpponentsLine) {
  // The opponent sits on the ball from above (+y), 18.5 mm gap; we come from -x, the target +x.
  auto b = belief_with({-0.35, 0.0}, 0.0, Vec2{0.0, 0.0});
  b.opponents.push_back(opponent_at(3, {0.0, kReach + 0.0185}));
  SkillMachine m;
  const SkillRequest r = move_ball({1.4, 0.0}, KickMode::kKickIfWeCan, TacticKind::kSteal);
  const nav::RobotCommand c = m.execute(r, b, kId);
  ASSERT_EQ(m.skill(), Skill::kStealBall);
  EXPECT_EQ(m.stats().count(Skill::kGotoBall, Cause::kCanSteal, Skill::kStealBall), 1);
  // Across the opponent's line (0, -1): along +x, on the target's side; straight through.
  EXPECT_EQ(c.mode, nav::CommandMode::kMove);
  EXPECT_NEAR(c.target_m.x, 0.06, kTol);
  EXPECT_NEAR(c.target_m.y, 0.0, kTol);
  EXPECT_NEAR(c.theta_rad, 0.0, kTol);
  EXPECT_TRUE(c.dribble);
  EXPECT_NEAR(c.max_speed_mps, 1.0, kTol);
}

TEST(StealBallTest, FromTheWrongSideItStagesFirst) {
  auto b = belief_with({0.3, 0.0}, 0.0, Vec2{0.0, 0.0});
  b.opponents.push_back(opponent_at(3, {0.0, kReach + 0.0185}));
  SkillMachine m;
  const nav::RobotCommand c =
      m.execute(move_ball({1.4, 0.0}, KickMode::kKickIfWeCan, TacticKind::kSteal), b, kId);
  ASSERT_EQ(m.skill(), Skill::kStealBall);
  EXPECT_EQ(c.mode, nav::CommandMode::kNavigate);
  EXPECT_TRUE(c.avoid_ball);
  EXPECT_NEAR(c.target_m.x, -(kTouch + 0.1), kTol);
  EXPECT_NEAR(c.target_m.y, 0.0, kTol);
}

TEST(StealBallTest, GivesUpWhenTheOpponentLosesTheBall) {
  auto b = belief_with({-0.35, 0.0}, 0.0, Vec2{0.0, 0.0});
  b.opponents.push_back(opponent_at(3, {0.0, kReach + 0.0185}));
  SkillMachine m;
  const SkillRequest r = move_ball({1.4, 0.0}, KickMode::kKickIfWeCan, TacticKind::kSteal);
  m.execute(r, b, kId);
  ASSERT_EQ(m.skill(), Skill::kStealBall);
  next_frame(b);
  b.opponents[0].pos_m = {0.0, kReach + 0.07};  // 70 mm: still on it (hysteresis, 80 mm)
  m.execute(r, b, kId);
  EXPECT_EQ(m.skill(), Skill::kStealBall);
  next_frame(b);
  b.opponents[0].pos_m = {0.0, kReach + 0.2};
  m.execute(r, b, kId);
  EXPECT_EQ(m.skill(), Skill::kGotoBall);
  EXPECT_EQ(m.stats().count(Skill::kStealBall, Cause::kBallAwayFromOpp, Skill::kGotoBall), 1);
}

TEST(StealBallTest, GivesUpWhenTheBallGetsAwayFromUs) {
  auto b = belief_with({-0.35, 0.0}, 0.0, Vec2{0.0, 0.0});
  b.opponents.push_back(opponent_at(3, {0.0, kReach + 0.0185}));
  SkillMachine m;
  const SkillRequest r = move_ball({1.4, 0.0}, KickMode::kKickIfWeCan, TacticKind::kSteal);
  m.execute(r, b, kId);
  ASSERT_EQ(m.skill(), Skill::kStealBall);
  next_frame(b);
  robot_of(b).pos_m = {-0.65, 0.0};  // pushed away: 0.65 m > 0.6 m
  m.execute(r, b, kId);
  EXPECT_EQ(m.skill(), Skill::kGotoBall);
  EXPECT_EQ(m.stats().count(Skill::kStealBall, Cause::kBallAwayFromMe, Skill::kGotoBall), 1);
}

}  // namespace
}  // namespace stp::skills
