// The pinned ball (ball_sensors.h's ball_pinned, one of the hard cases): a ball at the robot
// that a wall or an opponent holds from the other side and that stays still while the robot
// pushes. DriveToGoal, PullOffWall, StealBall and GotoBall then spin it free (SpinAtBall, with
// Table 11's SpinOffWall at a wall and BallPinned against an opponent); a spin that fails is
// followed by a back-off; a steal that takes too long starts anew (Timeout).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "skill_test_world.h"
#include "stp/skills/ball_sensors.h"
#include "stp/skills/skill_geometry.h"
#include "stp/skills/skill_machine.h"
#include "stp/skills/spin_at_ball.h"

namespace stp::skills {
namespace {

using namespace stp::skills::test;

constexpr double kTol = 1e-9;
constexpr double kUp = std::numbers::pi / 2;
constexpr double kReach = 0.09 + 0.0215;  // robot radius + ball radius
constexpr int kPinnedFrames = 18;         // pinned_s = 0.6 s at 30 Hz

BallSensors sensors_after(world::Belief& b, int frames, const SkillRequest& r) {
  const SkillConfig cfg;
  std::optional<BallSensors> s;
  for (int i = 0; i <= frames; ++i) {
    if (i > 0) next_frame(b);
    s = compute_ball_sensors(b, robot_of(b), r.machine, r.params, cfg, s ? &*s : nullptr,
                             std::nullopt);
  }
  return *s;
}

TEST(BallPinnedTest, AStillBallOnTheFrontAtAWallIsPinnedAfterPinnedS) {
  const Vec2 ball{0.0, 1.15 - kBallR};
  auto b = belief_with(ball - Vec2{0.0, kTouch + 0.003}, kUp, ball);
  const SkillRequest r = move_ball({1.4, 0.0}, KickMode::kKickIfWeCan);
  EXPECT_FALSE(sensors_after(b, kPinnedFrames - 2, r).ball_pinned);
  auto b2 = belief_with(ball - Vec2{0.0, kTouch + 0.003}, kUp, ball);
  const BallSensors s = sensors_after(b2, kPinnedFrames, r);
  EXPECT_TRUE(s.ball_at_wall);
  EXPECT_TRUE(s.ball_pinned);
  EXPECT_NEAR(s.ball_still_s, 0.6, 1e-6);
}

TEST(BallPinnedTest, ABallThatMovesIsNotPinnedAndAFreeBallNeverIs) {
  const SkillRequest r = move_ball({1.4, 0.0}, KickMode::kKickIfWeCan);
  const SkillConfig cfg;
  // In the open, no opponent: still on the front, but nothing holds it.
  auto open = belief_with({0.0, 0.0}, 0.0, ball_at_front({0.0, 0.0}, 0.0, 0.003));
  EXPECT_FALSE(sensors_after(open, 2 * kPinnedFrames, r).ball_pinned);
  // At the wall, but moving 1 cm a frame (0.3 m/s): the still timer restarts every 2 frames.
  const Vec2 ball{0.0, 1.15 - kBallR};
  auto b = belief_with(ball - Vec2{0.0, kTouch + 0.003}, kUp, ball);
  std::optional<BallSensors> s;
  for (int i = 0; i < 2 * kPinnedFrames; ++i) {
    next_frame(b);
    b.ball.pos_m.x += 0.01;
    robot_of(b).pos_m.x += 0.01;
    s = compute_ball_sensors(b, robot_of(b), r.machine, r.params, cfg, s ? &*s : nullptr,
                             std::nullopt);
    EXPECT_FALSE(s->ball_pinned) << i;
  }
}

TEST(BallPinnedTest, DriveToGoalSpinsABallPinnedByAnOpponent) {
  // The ball on our front in the open, an opponent's front against it from the other side.
  const Vec2 robot{0.0, 0.0};
  const Vec2 ball = ball_at_front(robot, 0.0, 0.003);
  auto b = belief_with(robot, 0.0, ball);
  b.opponents.push_back(opponent_at(4, ball + Vec2{kTouch + 0.002, 0.0}));
  SkillMachine m;
  const SkillRequest r = move_ball({1.4, 0.0}, KickMode::kNoKick);
  m.execute(r, b, kId);
  ASSERT_EQ(m.skill(), Skill::kDriveToGoal);
  for (int i = 0; i < kPinnedFrames - 1; ++i) {
    next_frame(b);
    m.execute(r, b, kId);
    ASSERT_EQ(m.skill(), Skill::kDriveToGoal) << i;
  }
  next_frame(b);
  const nav::RobotCommand c = m.execute(r, b, kId);
  EXPECT_EQ(m.skill(), Skill::kSpinAtBall);
  EXPECT_EQ(m.stats().count(Skill::kDriveToGoal, Cause::kBallPinned, Skill::kSpinAtBall), 1);
  // It spins and presses toward the ball (straight ahead, turned back by half a frame's turn).
  EXPECT_EQ(c.mode, nav::CommandMode::kVelocity);
  EXPECT_NEAR(std::abs(c.omega_radps), 8.0, kTol);
  EXPECT_NEAR(std::hypot(c.vx_mps, c.vy_mps), 0.4, 1e-9);
  EXPECT_GT(c.vx_mps, 0.38);
  EXPECT_LT(c.vy_mps * c.omega_radps, 0.0);
}

TEST(BallPinnedTest, PullOffWallSpinsABallThatDoesNotComeOffTheWall) {
  const Vec2 ball{0.3, 1.15 - kBallR};
  auto b = belief_with(ball - Vec2{0.0, kTouch + 0.003}, kUp, ball);
  SkillMachine m;
  const SkillRequest r = move_ball({1.4, 0.0}, KickMode::kKickIfWeCan);
  m.execute(r, b, kId);
  ASSERT_EQ(m.skill(), Skill::kPullOffWall);
  for (int i = 0; i < kPinnedFrames; ++i) {
    next_frame(b);
    m.execute(r, b, kId);
  }
  EXPECT_EQ(m.skill(), Skill::kSpinAtBall);
  EXPECT_EQ(m.stats().count(Skill::kPullOffWall, Cause::kSpinOffWall, Skill::kSpinAtBall), 1);
  // The target is along the wall toward +x: r = (0, 1), n ~ (1, -0.6): cross < 0, clockwise.
  SkillConfig cfg;
  const BallSensors s = *m.sensors();
  const SkillContext ctx{b, robot_of(b), Machine::kMoveBall, r.params, s, m.entry(), 0.0, cfg};
  EXPECT_EQ(spin_direction(ctx), -1.0);
}

TEST(BallPinnedTest, AFailedSpinBacksOffBeforeTryingAgain) {
  const Vec2 ball{0.3, 1.15 - kBallR};
  const Vec2 robot = ball - Vec2{0.0, kTouch + 0.003};
  auto b = belief_with(robot, kUp, ball);
  SkillMachine m;
  const SkillRequest r = move_ball({1.4, 0.0}, KickMode::kKickIfWeCan);
  for (int i = 0; i <= kPinnedFrames; ++i) {
    if (i > 0) next_frame(b);
    m.execute(r, b, kId);
  }
  ASSERT_EQ(m.skill(), Skill::kSpinAtBall);
  // Nothing moves for the spin's 1 s: Timeout, then GotoBall backs away from the ball.
  nav::RobotCommand c;
  for (int i = 0; i < 31; ++i) {
    next_frame(b);
    c = m.execute(r, b, kId);
  }
  ASSERT_EQ(m.skill(), Skill::kGotoBall);
  EXPECT_EQ(m.stats().count(Skill::kSpinAtBall, Cause::kTimeout, Skill::kGotoBall), 1);
  EXPECT_EQ(c.mode, nav::CommandMode::kMove);
  EXPECT_NEAR(c.target_m.x, ball.x, 1e-6);
  EXPECT_NEAR(c.target_m.y, ball.y - (kTouch + 0.12), 1e-6);
  EXPECT_FALSE(c.dribble);
  // While it backs off (0.5 s) it does not take the ball again, though it is on the front.
  for (int i = 0; i < 10; ++i) {
    next_frame(b);
    m.execute(r, b, kId);
    EXPECT_EQ(m.skill(), Skill::kGotoBall) << i;
  }
}

TEST(BallPinnedTest, AStealThatDoesNotGetTheBallStartsAnew) {
  // The opponent holds the ball from above; we stand off to the side, out of reach of it.
  auto b = belief_with({-0.3, -0.2}, 0.0, Vec2{0.0, 0.0});
  b.opponents.push_back(opponent_at(3, {0.0, kReach + 0.0185}));
  SkillMachine m;
  const SkillRequest r = move_ball({1.4, 0.0}, KickMode::kNoKick, TacticKind::kSteal);
  m.execute(r, b, kId);
  ASSERT_EQ(m.skill(), Skill::kStealBall);
  for (int i = 0; i < 61; ++i) {
    next_frame(b);
    m.execute(r, b, kId);
  }
  EXPECT_EQ(m.stats().count(Skill::kStealBall, Cause::kTimeout, Skill::kGotoBall), 1);
}

TEST(BallPinnedTest, AStealAlongAWallKeepsItsPointsOffTheWall) {
  // The opponent presses the ball into the +y wall from below: both sides across its line run
  // along the wall, so the robot comes in along it, its centre wall_clearance_m off it.
  const Vec2 ball{0.0, 1.15 - kBallR};
  auto b = belief_with({-0.35, 0.95}, 0.0, ball);
  b.opponents.push_back(opponent_at(3, ball - Vec2{0.0, kReach + 0.002}));
  SkillMachine m;
  const nav::RobotCommand c =
      m.execute(move_ball({1.4, 0.0}, KickMode::kNoKick, TacticKind::kSteal), b, kId);
  ASSERT_EQ(m.skill(), Skill::kStealBall);
  EXPECT_LE(c.target_m.y, 1.15 - 0.11 + kTol);
  EXPECT_NEAR(c.theta_rad, 0.0, kTol);  // along the wall toward the target
}

TEST(BallPinnedTest, SegmentClearOfRobots) {
  auto b = belief_with({0.0, 0.0}, 0.0, std::nullopt);
  EXPECT_TRUE(segment_clear_of_robots(b, kId, {0.0, 0.0}, {0.3, 0.0}, 0.19));
  b.opponents.push_back(opponent_at(2, {0.15, 0.1}));
  EXPECT_FALSE(segment_clear_of_robots(b, kId, {0.0, 0.0}, {0.3, 0.0}, 0.19));
  EXPECT_TRUE(segment_clear_of_robots(b, kId, {0.0, 0.0}, {0.3, 0.0}, 0.09));
  const Vec2 p = keep_off_walls(b.field, {1.5, -1.2}, 0.11);
  EXPECT_NEAR(p.x, 1.4 - 0.11, kTol);
  EXPECT_NEAR(p.y, -(1.15 - 0.11), kTol);
}

TEST(BallPinnedTest, BlockNavigatesAroundARobotInTheWay) {
  auto b = belief_with({0.0, 0.0}, 0.0, Vec2{1.0, 0.0});
  SkillRequest r;
  r.machine = Machine::kBlock;
  r.params.target_m = {0.25, 0.0};
  SkillMachine m;
  EXPECT_EQ(m.execute(r, b, kId).mode, nav::CommandMode::kMove);
  world::OwnRobot mate;
  mate.id = 2;
  mate.pos_m = {0.2, 0.05};
  b.own.push_back(mate);
  next_frame(b);
  EXPECT_EQ(m.execute(r, b, kId).mode, nav::CommandMode::kNavigate);
}

}  // namespace
}  // namespace stp::skills
