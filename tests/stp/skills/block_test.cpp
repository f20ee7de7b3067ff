// Block and the Goalie machine (stp/skills/block.cpp, goto_ball.cpp, kick.cpp): hold the
// evaluated point facing the ball; the goalie clears a ball lying still in the defense area
// (Block -> GotoBall -> Kick) and goes back to blocking when the ball leaves it.
#include "stp/skills/block.h"

#include <gtest/gtest.h>

#include <cmath>

#include "skill_test_world.h"
#include "stp/skills/skill_machine.h"

namespace stp::skills {
namespace {

using namespace stp::skills::test;

constexpr double kTol = 1e-9;

SkillRequest goalie(Vec2 block_at) {
  SkillRequest r;
  r.machine = Machine::kGoalie;
  r.params.tactic = TacticKind::kGoalie;
  r.params.target_m = block_at;
  r.params.face_ball = true;
  r.params.avoid_our_defense_area = false;
  return r;
}

TEST(BlockTest, HoldsThePointFacingTheBall) {
  auto b = belief_with({-1.0, 0.2}, 0.0, Vec2{0.0, 0.5});
  SkillMachine m;
  SkillRequest r;
  r.machine = Machine::kBlock;
  r.params.target_m = {-0.9, 0.1};
  r.params.face_ball = true;
  const nav::RobotCommand c = m.execute(r, b, kId);
  EXPECT_EQ(m.skill(), Skill::kBlock);
  EXPECT_EQ(c.mode, nav::CommandMode::kMove);  // 0.14 m away: straight there
  EXPECT_EQ(c.target_m, (Vec2{-0.9, 0.1}));
  EXPECT_NEAR(c.theta_rad, std::atan2(0.3, 1.0), kTol);
  r.params.target_m = {-0.5, 0.1};
  EXPECT_EQ(m.execute(r, b, kId).mode, nav::CommandMode::kNavigate);
}

TEST(BlockTest, TheGoalieClearsABallLyingInTheDefenseArea) {
  auto b = belief_with({-1.3, 0.0}, 0.0, Vec2{-1.25, 0.2});
  SkillMachine m;
  const SkillRequest r = goalie({-1.3, 0.0});
  nav::RobotCommand c = m.execute(r, b, kId);
  ASSERT_EQ(m.skill(), Skill::kGotoBall);
  EXPECT_EQ(m.stats().count(Skill::kBlock, Cause::kBallInDefenseArea, Skill::kGotoBall), 1);
  // Clearing along goal -> ball, unit (0.6, 0.8): staged 0.1965 m behind the ball on that line,
  // inside our own defense area.
  EXPECT_EQ(c.mode, nav::CommandMode::kNavigate);
  EXPECT_NEAR(c.target_m.x, -1.25 - 0.6 * (kTouch + 0.1), kTol);
  EXPECT_NEAR(c.target_m.y, 0.2 - 0.8 * (kTouch + 0.1), kTol);
  EXPECT_NEAR(c.theta_rad, std::atan2(0.8, 0.6), kTol);
  EXPECT_FALSE(c.avoid_our_defense_area);
  // On the ball and roughly aimed (0.3 rad off the clear line is within 0.6): kick.
  next_frame(b);
  const double h = std::atan2(0.8, 0.6) - 0.3;
  robot_of(b).theta_rad = h;
  robot_of(b).pos_m = b.ball.pos_m - Vec2{std::cos(h), std::sin(h)} * (kTouch + 0.005);
  c = m.execute(r, b, kId);
  EXPECT_EQ(m.skill(), Skill::kKick);
  EXPECT_GT(c.kick_speed_mps, 0.0);
  // Kicked out: the ball leaves the front and the area; back to blocking in the same frame.
  next_frame(b);
  b.ball.pos_m = {-0.9, 0.6};
  b.ball.vel_mps = {1.5, 2.0};
  m.execute(r, b, kId);
  EXPECT_EQ(m.skill(), Skill::kBlock);
  ASSERT_EQ(m.frame_transitions().size(), 2u);
  EXPECT_EQ(m.frame_transitions()[0].cause, Cause::kBallNotOnFront);
  EXPECT_EQ(m.frame_transitions()[1].cause, Cause::kBallLeftDefenseArea);
}

TEST(BlockTest, TheGoalieLeavesAMovingBallAlone) {
  auto b = belief_with({-1.3, 0.0}, 0.0, Vec2{-1.25, 0.2}, Vec2{0.0, 0.4});
  SkillMachine m;
  const SkillRequest r = goalie({-1.3, 0.0});
  m.execute(r, b, kId);
  EXPECT_EQ(m.skill(), Skill::kBlock);  // 0.4 m/s: not lying still
  // Stopped: clear it; then shot at speed: block again.
  next_frame(b);
  b.ball.vel_mps = {};
  m.execute(r, b, kId);
  ASSERT_EQ(m.skill(), Skill::kGotoBall);
  next_frame(b);
  b.ball.vel_mps = {-1.0, 0.0};
  m.execute(r, b, kId);
  EXPECT_EQ(m.skill(), Skill::kBlock);
  EXPECT_EQ(m.stats().count(Skill::kGotoBall, Cause::kBallMoving, Skill::kBlock), 1);
}

// A still ball 2 cm outside the area's front line, or 8 cm beside the area at the end wall:
// the field robots keep off it (the navigator's margin round the goalie's ball, 0.10 m), so
// the goalie's machine goes for it; 12 cm out it is theirs.
TEST(BlockTest, TheGoalieClearsAStillBallJustOutsideTheArea) {
  auto b = belief_with({-1.3, 0.0}, 0.0, Vec2{-1.13, -0.23});
  SkillMachine m;
  m.execute(goalie({-1.3, 0.0}), b, kId);
  EXPECT_EQ(m.skill(), Skill::kGotoBall);
  auto beside = belief_with({-1.3, 0.0}, 0.0, Vec2{-1.36, 0.58});
  SkillMachine k;
  k.execute(goalie({-1.3, 0.0}), beside, kId);
  EXPECT_EQ(k.skill(), Skill::kGotoBall);
  auto far = belief_with({-1.3, 0.0}, 0.0, Vec2{-1.03, -0.23});
  SkillMachine n;
  n.execute(goalie({-1.3, 0.0}), far, kId);
  EXPECT_EQ(n.skill(), Skill::kBlock);
}

// A still ball on our goal line in front of the mouth can be touched only facing our goal
// (the robot cannot stand behind the line): the goalie does not clear it, leaves a clear it
// began (BallAtOurGoal), and holds its point clear of the ball instead of pushing it in.
TEST(BlockTest, TheGoalieDoesNotPushABallOnOurGoalLineIntoTheGoal) {
  const Vec2 on_line{-1.37, 0.0};
  auto b = belief_with({-1.29, 0.1}, 0.0, on_line);
  SkillMachine m;
  const nav::RobotCommand c = m.execute(goalie({-1.29, 0.0}), b, kId);
  EXPECT_EQ(m.skill(), Skill::kBlock);
  EXPECT_TRUE(c.avoid_ball);
  EXPECT_EQ(c.mode, nav::CommandMode::kNavigate);
  // Beside the mouth, at the end wall, it is cleared as before.
  auto beside = belief_with({-1.29, 0.3}, 0.0, Vec2{-1.37, 0.45});
  SkillMachine n;
  n.execute(goalie({-1.29, 0.3}), beside, kId);
  EXPECT_EQ(n.skill(), Skill::kGotoBall);
  // Clearing a ball that rolls onto the line: back to Block, for that reason.
  auto rolling = belief_with({-1.2, 0.3}, 0.0, Vec2{-1.2, 0.2});
  SkillMachine k;
  k.execute(goalie({-1.29, 0.2}), rolling, kId);
  ASSERT_EQ(k.skill(), Skill::kGotoBall);
  rolling.ball.pos_m = on_line;
  next_frame(rolling);
  k.execute(goalie({-1.29, 0.0}), rolling, kId);
  EXPECT_EQ(k.skill(), Skill::kBlock);
  EXPECT_EQ(k.stats().count(Skill::kGotoBall, Cause::kBallAtOurGoal, Skill::kBlock), 1);
}

TEST(BlockTest, TheGoalieDoesNotClearWhileTheGameIsStopped) {
  auto b = belief_with({-1.3, 0.0}, 0.0, Vec2{-1.25, 0.2});
  b.game.run = world::RunState::kStopped;
  SkillMachine m;
  m.execute(goalie({-1.3, 0.0}), b, kId);
  EXPECT_EQ(m.skill(), Skill::kBlock);
}

}  // namespace
}  // namespace stp::skills
