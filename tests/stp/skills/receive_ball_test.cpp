// ReceiveBall (stp/skills/receive_ball.cpp, paper Fig. 5): meeting a pass at the nearest point
// of its path, facing the ball to settle it (giving way as it arrives) or the target to one-touch
// it on (the bisector when configured, never too sharp a turn); waiting at the tactic's point
// before the pass; a pass that stops short is fetched by GotoBall.
#include "stp/skills/receive_ball.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/wire/angle.h"
#include "skill_test_world.h"
#include "stp/skills/skill_geometry.h"
#include "stp/skills/skill_machine.h"

namespace stp::skills {
namespace {

using namespace stp::skills::test;

constexpr double kTol = 1e-9;

SkillRequest receive(Vec2 wait, std::optional<Vec2> deflect = std::nullopt) {
  SkillRequest r;
  r.machine = Machine::kReceive;
  r.params.tactic = TacticKind::kPass;
  r.params.target_m = wait;
  r.params.deflect_to_m = deflect;
  return r;
}

TEST(ReceiveBallTest, MeetsThePassOnItsLineFacingTheBall) {
  // The ball rolls along y = 0.3 at 2 m/s toward x = 0; the robot waits at the origin.
  auto b = belief_with({0.0, 0.0}, 0.0, Vec2{-1.0, 0.3}, Vec2{2.0, 0.0});
  SkillMachine m;
  const nav::RobotCommand c = m.execute(receive({0.0, 0.0}), b, kId);
  ASSERT_EQ(m.skill(), Skill::kReceiveBall);
  // Straight across onto the path, facing the ball: the ball will meet the front at
  // (-kTouch, 0.3), 0.9 m (0.45 s) away, too early to give way yet.
  EXPECT_EQ(c.mode, nav::CommandMode::kMove);  // 0.3 m away: straight there
  EXPECT_NEAR(c.target_m.x, 0.0, kTol);
  EXPECT_NEAR(c.target_m.y, 0.3, kTol);
  EXPECT_NEAR(std::abs(c.theta_rad), std::numbers::pi, kTol);
  EXPECT_TRUE(c.dribble);
  EXPECT_EQ(c.kick_speed_mps, 0.0);
  // The next frame, on the path, the target stays put (it does not creep along the path).
  next_frame(b);
  robot_of(b).pos_m = c.target_m;
  robot_of(b).theta_rad = std::numbers::pi;
  b.ball.pos_m = {-0.9, 0.3};
  const nav::RobotCommand again = m.execute(receive({0.0, 0.0}), b, kId);
  EXPECT_NEAR(again.target_m.x, 0.0, kTol);
  EXPECT_NEAR(again.target_m.y, 0.3, kTol);
}

TEST(ReceiveBallTest, GivesWayJustBeforeTheBallArrives) {
  // 0.5 m (0.25 s at 2 m/s) from the front: the robot backs off 0.15 m along the path.
  auto b = belief_with({0.0, 0.3}, std::numbers::pi, Vec2{-0.5 - kTouch, 0.3}, Vec2{2.0, 0.0});
  SkillMachine m;
  const nav::RobotCommand c = m.execute(receive({0.0, 0.0}), b, kId);
  EXPECT_NEAR(c.target_m.x, 0.15, kTol);
  EXPECT_NEAR(c.target_m.y, 0.3, kTol);
}

// The pass comes from the upper right toward the origin; the goal is at (1.4, 0): a one-touch
// of about 50 degrees.
const Vec2 kFrom{1.0, 1.0};
const Vec2 kPassVel = Vec2{-1.0, -1.0} * std::sqrt(2.0);
const Vec2 kGoal{1.4, 0.0};

TEST(ReceiveBallTest, OneTouchFacesTheTargetAndArmsTheKicker) {
  // The simulated kicker sends the ball along the heading whatever its incoming motion.
  auto b = belief_with({0.0, 0.0}, 0.5, kFrom, kPassVel);
  SkillMachine m;
  const nav::RobotCommand c = m.execute(receive({0.0, 0.0}, kGoal), b, kId);
  const Vec2 face = unit_vector(c.theta_rad);
  const Vec2 meet = c.target_m + face * kTouch;            // where the ball meets the front
  EXPECT_NEAR((meet - kFrom).cross(kPassVel), 0.0, kTol);  // on the ball's path
  // Facing the goal from there (to the 1e-4 rad the fixed-point rounds leave).
  EXPECT_NEAR(sim::wire::wrap_angle(heading_of(kGoal - meet) - c.theta_rad), 0.0, 1e-4);
  EXPECT_GT(face.dot(kGoal - meet), 0.0);
  EXPECT_NEAR(c.kick_speed_mps, 4.0, kTol);
  EXPECT_FALSE(c.dribble);
}

TEST(ReceiveBallTest, OneTouchCanFaceTheBisector) {
  auto b = belief_with({0.0, 0.0}, 0.5, kFrom, kPassVel);
  SkillConfig cfg;
  cfg.one_touch_incoming_weight = 1.0;
  SkillMachine m(cfg);
  const nav::RobotCommand c = m.execute(receive({0.0, 0.0}, kGoal), b, kId);
  const Vec2 meet = c.target_m + unit_vector(c.theta_rad) * kTouch;
  const double in = std::numbers::pi / 4;  // toward the incoming ball
  const double out = heading_of(kGoal - meet);
  // The heading is as far from the incoming direction as from the outgoing one.
  EXPECT_NEAR(sim::wire::wrap_angle(in - c.theta_rad), -sim::wire::wrap_angle(out - c.theta_rad),
              1e-4);
  EXPECT_GT(std::abs(sim::wire::wrap_angle(in - c.theta_rad)), 0.3);
}

TEST(ReceiveBallTest, AOneTouchTooSharpTurnsOnlySoFar) {
  // From -x to a goal at +x is a 168 degree turn: the front turns 1 rad off the incoming ball
  // at most, or the ball would hit the robot's side.
  auto b = belief_with({0.0, 0.0}, 0.0, Vec2{-1.0, 0.3}, Vec2{2.0, 0.0});
  SkillMachine m;
  const nav::RobotCommand c = m.execute(receive({0.0, 0.0}, kGoal), b, kId);
  EXPECT_NEAR(c.theta_rad, sim::wire::wrap_angle(std::numbers::pi + 1.0), kTol);
}

TEST(ReceiveBallTest, ASettledBallIsHeldWhereItIs) {
  // Settled 0.4 m from the waiting point: stay there with the dribbler on, no dash back.
  const Vec2 at{0.4, 0.0};
  const Vec2 ball = ball_at_front(at, std::numbers::pi, 0.005);
  auto b = belief_with(at, std::numbers::pi, ball);
  SkillMachine m;
  const nav::RobotCommand c = m.execute(receive({0.0, 0.0}), b, kId);
  EXPECT_EQ(m.skill(), Skill::kReceiveBall);
  EXPECT_EQ(c.mode, nav::CommandMode::kMove);
  EXPECT_NEAR(c.target_m.x, at.x - 0.005, kTol);  // only closing the 5 mm gap to the bar
  EXPECT_NEAR(c.target_m.y, at.y, kTol);
  EXPECT_TRUE(c.dribble);
  EXPECT_NEAR(c.max_speed_mps, 1.0, kTol);
}

TEST(ReceiveBallTest, BeforeThePassItWaitsFacingTheBall) {
  auto b = belief_with({0.3, 0.3}, 0.0, Vec2{-1.0, 0.0});  // the passer still has it
  SkillMachine m;
  const nav::RobotCommand c = m.execute(receive({0.5, 0.0}), b, kId);
  EXPECT_EQ(m.skill(), Skill::kReceiveBall);
  EXPECT_EQ(c.mode, nav::CommandMode::kNavigate);
  EXPECT_EQ(c.target_m, (Vec2{0.5, 0.0}));
  EXPECT_NEAR(std::abs(c.theta_rad), std::numbers::pi, kTol);
}

TEST(ReceiveBallTest, APassThatStopsShortIsFetched) {
  auto b = belief_with({0.0, 0.0}, 0.0, Vec2{-1.0, 0.0}, Vec2{2.0, 0.0});
  SkillMachine m;
  const SkillRequest r = receive({0.0, 0.0});
  m.execute(r, b, kId);
  ASSERT_EQ(m.skill(), Skill::kReceiveBall);
  next_frame(b);
  b.ball.pos_m = {-0.3, 0.0};
  b.ball.vel_mps = {0.1, 0.0};
  m.execute(r, b, kId);
  EXPECT_EQ(m.skill(), Skill::kGotoBall);
  EXPECT_EQ(m.stats().count(Skill::kReceiveBall, Cause::kBallStopped, Skill::kGotoBall), 1);
  // Kicked again toward us: back to receiving.
  next_frame(b);
  b.ball.vel_mps = {1.0, 0.0};
  m.execute(r, b, kId);
  EXPECT_EQ(m.skill(), Skill::kReceiveBall);
  EXPECT_EQ(m.stats().count(Skill::kGotoBall, Cause::kBallComing, Skill::kReceiveBall), 1);
}

}  // namespace
}  // namespace stp::skills
