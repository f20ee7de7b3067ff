// GotoBall (stp/skills/goto_ball.cpp, paper Table 11 and Fig. 8): staging behind the ball on
// the target line while avoiding it, the straight final approach through the funnel, the wall
// approach, and its transitions out (the ones to Kick and DriveToGoal are in
// skill_machine_test.cpp).
#include "stp/skills/goto_ball.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "skill_test_world.h"
#include "stp/skills/skill_machine.h"

namespace stp::skills {
namespace {

using namespace stp::skills::test;

constexpr double kTol = 1e-9;
constexpr double kStage = kTouch + 0.1;  // touching position plus approach_gap_m

TEST(GotoBallTest, FromTheWrongSideGoesBehindTheBallAvoidingIt) {
  // The robot is between the ball and the target (their goal): it must go round the ball.
  auto b = belief_with({0.5, 0.0}, std::numbers::pi, Vec2{0.0, 0.0});
  SkillMachine m;
  const nav::RobotCommand c = m.execute(move_ball({1.4, 0.0}, KickMode::kKickIfWeCan), b, kId);
  EXPECT_EQ(m.skill(), Skill::kGotoBall);
  EXPECT_EQ(c.mode, nav::CommandMode::kNavigate);
  EXPECT_TRUE(c.avoid_ball);
  EXPECT_NEAR(c.ball_margin_m, 0.03, kTol);
  EXPECT_NEAR(c.target_m.x, -kStage, kTol);
  EXPECT_NEAR(c.target_m.y, 0.0, kTol);
  EXPECT_NEAR(c.theta_rad, 0.0, kTol);  // already turning to face the target
  EXPECT_FALSE(c.dribble);
  EXPECT_EQ(c.kick_speed_mps, 0.0);
}

TEST(GotoBallTest, StagesOnTheLineFromTheTargetThroughTheBall) {
  // Target (1.0, 0.75) from the ball at the origin: unit (0.8, 0.6).
  auto b = belief_with({-0.5, 0.5}, 0.0, Vec2{0.0, 0.0});
  SkillMachine m;
  const nav::RobotCommand c = m.execute(move_ball({1.0, 0.75}, KickMode::kKickIfWeCan), b, kId);
  EXPECT_EQ(c.mode, nav::CommandMode::kNavigate);
  EXPECT_NEAR(c.target_m.x, -0.8 * kStage, kTol);
  EXPECT_NEAR(c.target_m.y, -0.6 * kStage, kTol);
  EXPECT_NEAR(c.theta_rad, std::atan2(0.6, 0.8), kTol);
}

TEST(GotoBallTest, BehindAndFacingItDrivesStraightIntoTheBallSlowly) {
  // 20 mm off the line, 250 mm behind: aim 3 x 20 mm further back than the touch point
  // (less the 15 mm push), so the robot slides onto the line before it touches.
  auto b = belief_with({-0.25, 0.02}, 0.0, Vec2{0.0, 0.0});
  SkillMachine m;
  const nav::RobotCommand c = m.execute(move_ball({1.4, 0.0}, KickMode::kKickIfWeCan), b, kId);
  EXPECT_EQ(c.mode, nav::CommandMode::kMove);
  EXPECT_FALSE(c.avoid_ball);
  EXPECT_NEAR(c.target_m.x, -(kTouch - 0.015 + 3 * 0.02), kTol);
  EXPECT_NEAR(c.target_m.y, 0.0, kTol);
  EXPECT_NEAR(c.max_speed_mps, 0.8, kTol);
  EXPECT_TRUE(c.dribble);  // 0.25 m from the ball: the dribbler is on within 0.3 m
}

TEST(GotoBallTest, FacingAwayItTurnsBeforeTheFinalApproach) {
  // Right behind the ball but facing 90 degrees off: stage and turn first.
  auto b = belief_with({-0.25, 0.0}, std::numbers::pi / 2, Vec2{0.0, 0.0});
  SkillMachine m;
  const nav::RobotCommand c = m.execute(move_ball({1.4, 0.0}, KickMode::kKickIfWeCan), b, kId);
  EXPECT_EQ(c.mode, nav::CommandMode::kNavigate);
  EXPECT_NEAR(c.target_m.x, -kStage, kTol);
  EXPECT_NEAR(c.theta_rad, 0.0, kTol);
}

TEST(GotoBallTest, ABallAgainstTheWallIsApproachedFacingTheWall) {
  // The ball 20 mm off the +y wall, the target down the field: the staging point on the target
  // line would be outside the field, so the robot comes straight at the wall.
  auto b = belief_with({0.0, 0.5}, std::numbers::pi / 2, Vec2{0.0, 1.13});
  SkillMachine m;
  const nav::RobotCommand c = m.execute(move_ball({1.4, 0.0}, KickMode::kKickIfWeCan), b, kId);
  EXPECT_EQ(c.mode, nav::CommandMode::kNavigate);
  EXPECT_NEAR(c.target_m.x, 0.0, kTol);
  EXPECT_NEAR(c.target_m.y, 1.13 - kStage, kTol);
  EXPECT_NEAR(c.theta_rad, std::numbers::pi / 2, kTol);
}

TEST(GotoBallTest, MeetsARollingBallWhereItWillBe) {
  // The ball rolls at 0.5 m/s along +y, 1 m away: the line is drawn through where it will be
  // after 1 m / 1.5 m/s = 0.667 s, capped at 0.6 s: 0.3 m on.
  auto b = belief_with({-1.0, 0.0}, 0.0, Vec2{0.0, 0.0}, Vec2{0.0, 0.5});
  SkillMachine m;
  const nav::RobotCommand c = m.execute(move_ball({1.4, 0.3}, KickMode::kKickIfWeCan), b, kId);
  EXPECT_EQ(c.mode, nav::CommandMode::kNavigate);
  EXPECT_NEAR(c.target_m.x, -kStage, kTol);
  EXPECT_NEAR(c.target_m.y, 0.3, kTol);
}

TEST(GotoBallTest, WithoutABallItStandsStill) {
  auto b = belief_with({0.0, 0.0}, 0.0, std::nullopt);
  SkillMachine m;
  const nav::RobotCommand c = m.execute(move_ball({1.4, 0.0}, KickMode::kKickIfWeCan), b, kId);
  EXPECT_EQ(m.skill(), Skill::kGotoBall);
  EXPECT_EQ(c.mode, nav::CommandMode::kStop);
}

TEST(GotoBallTest, StuckBesideTheBallAtAWallItSpinsTheBallFree) {
  // Robot 0.15 m from the +y wall, the ball touching its upper-right side, nobody moving.
  const Vec2 ball{0.06, 1.105};
  auto b = belief_with({0.0, 1.0}, 0.0, ball);
  SkillMachine m;
  const SkillRequest r = move_ball({1.4, 0.0}, KickMode::kKickIfWeCan);
  m.execute(r, b, kId);
  for (int i = 0; i < 14; ++i) {  // 0.467 s: not stuck yet
    next_frame(b);
    m.execute(r, b, kId);
  }
  EXPECT_EQ(m.skill(), Skill::kGotoBall);
  next_frame(b);  // 0.5 s still
  const nav::RobotCommand c = m.execute(r, b, kId);
  ASSERT_EQ(m.skill(), Skill::kSpinAtBall);
  EXPECT_EQ(m.stats().count(Skill::kGotoBall, Cause::kSpinOffWall, Skill::kSpinAtBall), 1);
  // r = ball - robot = (0.06, 0.105); toward the target n ~ (1.34, -1.105): cross(r, n) < 0,
  // so the robot spins clockwise, its surface at the ball moving toward +x, -y. It presses
  // toward the ball at 0.4 m/s (the ball's contacts are frictionless: only the front's edge,
  // swept round into it, moves it), in its frame as turned by half a frame's spin.
  EXPECT_EQ(c.mode, nav::CommandMode::kVelocity);
  EXPECT_NEAR(c.omega_radps, -8.0, kTol);
  const Vec2 press =
      Vec2{c.vx_mps, c.vy_mps}.rotated(0.5 * c.omega_radps / 30.0);  // back to the world frame
  EXPECT_NEAR(press.x, 0.4 * 0.06 / std::hypot(0.06, 0.105), 1e-9);
  EXPECT_NEAR(press.y, 0.4 * 0.105 / std::hypot(0.06, 0.105), 1e-9);
  EXPECT_FALSE(c.dribble);
  // The ball comes free: back to GotoBall.
  next_frame(b);
  b.ball.pos_m = ball + Vec2{0.06, 0.0};
  m.execute(r, b, kId);
  EXPECT_EQ(m.skill(), Skill::kGotoBall);
  EXPECT_EQ(m.stats().count(Skill::kSpinAtBall, Cause::kBallMoved, Skill::kGotoBall), 1);
}

}  // namespace
}  // namespace stp::skills
