// The skill state machine executor (stp/skills/skill_machine.cpp, paper section 3.2 and Table 1):
// a new machine starts at its first skill as a Command transition, the same machine continues,
// parameters apply every frame, transitions chain within a frame up to the bound, skills stay
// inside their machine, time in a skill comes from belief.time, and the MoveBall sequences of
// Table 4 and Fig. 8 (GotoBall -> Kick / DriveToGoal, DriveToGoal -> GotoBall).
#include "stp/skills/skill_machine.h"

#include <gtest/gtest.h>

#include <numbers>

#include "skill_test_world.h"

namespace stp::skills {
namespace {

using namespace stp::skills::test;

constexpr double kTol = 1e-9;

SkillRequest position_at(Vec2 target, double theta = 0.0) {
  SkillRequest r;
  r.machine = Machine::kPosition;
  r.params.target_m = target;
  r.params.theta_rad = theta;
  return r;
}

TEST(SkillMachineTest, MachinesListTheirSkillsFirstSkillFirst) {
  EXPECT_EQ(first_skill(Machine::kMoveBall), Skill::kGotoBall);
  EXPECT_EQ(machine_skills(Machine::kMoveBall).size(), 7u);
  EXPECT_TRUE(machine_has(Machine::kMoveBall, Skill::kSpinAtBall));
  EXPECT_FALSE(machine_has(Machine::kMoveBall, Skill::kPosition));
  EXPECT_EQ(first_skill(Machine::kDribbleToPoint), Skill::kGotoBall);
  EXPECT_FALSE(machine_has(Machine::kDribbleToPoint, Skill::kKick));
  EXPECT_EQ(first_skill(Machine::kGoalie), Skill::kBlock);
  EXPECT_TRUE(machine_has(Machine::kGoalie, Skill::kKick));
  EXPECT_EQ(first_skill(Machine::kReceive), Skill::kReceiveBall);
  EXPECT_EQ(first_skill(Machine::kPosition), Skill::kPosition);
  EXPECT_EQ(first_skill(Machine::kStop), Skill::kStop);
  EXPECT_EQ(first_skill(Machine::kVelocity), Skill::kVelocity);
  EXPECT_EQ(first_skill(Machine::kBlock), Skill::kBlock);
}

TEST(SkillMachineTest, TheFirstFrameStartsAtTheFirstSkillWithoutATransition) {
  auto b = belief_with({0, 0}, 0.0, Vec2{1, 1});
  SkillMachine m;
  EXPECT_FALSE(m.machine());
  m.execute(position_at({0.5, 0.5}), b, kId);
  EXPECT_EQ(m.machine(), Machine::kPosition);
  EXPECT_EQ(m.skill(), Skill::kPosition);
  EXPECT_TRUE(m.stats().empty());
  EXPECT_TRUE(m.frame_transitions().empty());
}

TEST(SkillMachineTest, ANewMachineRestartsAtItsFirstSkillAsACommandTransition) {
  auto b = belief_with({-0.8, 0.4}, 0.0, Vec2{0.0, 0.0});
  SkillMachine m;
  m.execute(position_at({-0.8, 0.4}), b, kId);
  next_frame(b);
  m.execute(move_ball({1.4, 0.0}, KickMode::kKickIfWeCan), b, kId);
  EXPECT_EQ(m.machine(), Machine::kMoveBall);
  EXPECT_EQ(m.skill(), Skill::kGotoBall);
  EXPECT_EQ(m.stats().count(Skill::kPosition, Cause::kCommand, Skill::kGotoBall), 1);
  EXPECT_EQ(m.stats().total(), 1);
  ASSERT_EQ(m.frame_transitions().size(), 1u);
  EXPECT_EQ(m.frame_transitions()[0],
            (TransitionRecord{Skill::kPosition, Cause::kCommand, Skill::kGotoBall, b.time}));
  EXPECT_EQ(m.entry().since, b.time);
  EXPECT_EQ(m.entry().from, Skill::kPosition);
  // And back: Table 11's "GotoBall, Command, Position".
  next_frame(b);
  m.execute(position_at({-0.8, 0.4}), b, kId);
  EXPECT_EQ(m.skill(), Skill::kPosition);
  EXPECT_EQ(m.stats().count(Skill::kGotoBall, Cause::kCommand, Skill::kPosition), 1);
}

TEST(SkillMachineTest, TheSameMachineContinuesAtItsCurrentSkill) {
  const Vec2 at{0, 0};
  auto b = belief_with(at, 0.0, ball_at_front(at, 0.0, 0.005));
  SkillMachine m;
  const SkillRequest r = move_ball({1.4, 0.0}, KickMode::kNoKick);
  m.execute(r, b, kId);
  ASSERT_EQ(m.skill(), Skill::kDriveToGoal);
  const sim::wire::Time began = m.entry().since;
  next_frame(b, 3);
  m.execute(r, b, kId);
  EXPECT_EQ(m.skill(), Skill::kDriveToGoal);  // not back at GotoBall
  EXPECT_TRUE(m.frame_transitions().empty());
  EXPECT_EQ(m.stats().total(), 1);  // only the first frame's WithinDriveRange
  EXPECT_EQ(m.entry().since, began);
  EXPECT_NEAR(m.time_in_skill_s(b), 24.0 / 240.0, kTol);
}

TEST(SkillMachineTest, RestartIsANewTacticOnTheSameMachine) {
  const Vec2 at{0, 0};
  auto b = belief_with(at, 0.0, ball_at_front(at, 0.0, 0.005));
  SkillMachine m;
  const SkillRequest r = move_ball({1.4, 0.0}, KickMode::kNoKick);
  m.execute(r, b, kId);
  ASSERT_EQ(m.skill(), Skill::kDriveToGoal);
  m.restart();
  next_frame(b);
  m.execute(r, b, kId);
  // Back to GotoBall by command, which hands the ball straight back to DriveToGoal.
  ASSERT_EQ(m.frame_transitions().size(), 2u);
  EXPECT_EQ(m.frame_transitions()[0].cause, Cause::kCommand);
  EXPECT_EQ(m.frame_transitions()[0].to, Skill::kGotoBall);
  EXPECT_EQ(m.frame_transitions()[1].cause, Cause::kWithinDriveRange);
  next_frame(b);
  m.execute(r, b, kId);
  EXPECT_TRUE(m.frame_transitions().empty());  // restart is once
}

TEST(SkillMachineTest, ParametersApplyEveryFrame) {
  auto b = belief_with({0, 0}, 0.0, Vec2{1, 1});
  SkillMachine m;
  nav::RobotCommand c = m.execute(position_at({1.0, 0.0}, 0.5), b, kId);
  EXPECT_EQ(c.mode, nav::CommandMode::kNavigate);
  EXPECT_EQ(c.target_m, (Vec2{1.0, 0.0}));
  EXPECT_NEAR(c.theta_rad, 0.5, kTol);
  next_frame(b);
  SkillRequest r = position_at({0.0, 1.0}, -0.5);
  r.params.avoid_ball = true;
  r.params.ball_keep_out_m = 0.5;
  r.params.max_speed_mps = 1.2;
  c = m.execute(r, b, kId);
  EXPECT_EQ(c.target_m, (Vec2{0.0, 1.0}));
  EXPECT_NEAR(c.theta_rad, -0.5, kTol);
  EXPECT_TRUE(c.avoid_ball);
  EXPECT_NEAR(c.ball_keep_out_m, 0.5, kTol);
  EXPECT_NEAR(c.max_speed_mps, 1.2, kTol);
  EXPECT_TRUE(m.stats().empty());
  // face_ball: toward the ball at (1, 1) from the robot at the origin.
  r.params.face_ball = true;
  c = m.execute(r, b, kId);
  EXPECT_NEAR(c.theta_rad, std::numbers::pi / 4, kTol);
}

TEST(SkillMachineTest, BallOnTheFrontAndAimedKickIfWeCanReachesKick) {
  const Vec2 at{0, 0};
  const Vec2 ball = ball_at_front(at, 0.0, 0.005);
  auto b = belief_with(at, 0.0, ball);
  SkillMachine m;
  const nav::RobotCommand c = m.execute(move_ball({1.4, 0.0}, KickMode::kKickIfWeCan), b, kId);
  EXPECT_EQ(m.skill(), Skill::kKick);
  EXPECT_EQ(m.stats().count(Skill::kGotoBall, Cause::kGotAShot, Skill::kKick), 1);
  EXPECT_NEAR(c.kick_speed_mps, 4.0, kTol);
  EXPECT_TRUE(c.dribble);
  EXPECT_EQ(c.mode, nav::CommandMode::kMove);
  // Closing the last 20 mm to the plate, slowly, holding the aim.
  EXPECT_NEAR(c.target_m.x, ball.x - (kTouch - 0.02), kTol);
  EXPECT_NEAR(c.target_m.y, 0.0, kTol);
  EXPECT_NEAR(c.theta_rad, 0.0, kTol);
  EXPECT_NEAR(c.max_speed_mps, 0.5, kTol);
}

TEST(SkillMachineTest, KickSpeedIsCappedAtTheKickersMaximum) {
  const Vec2 at{0, 0};
  auto b = belief_with(at, 0.0, ball_at_front(at, 0.0, 0.005));
  SkillMachine m;
  SkillRequest r = move_ball({1.4, 0.0}, KickMode::kKickIfWeCan);
  r.params.kick_speed_mps = 6.0;
  EXPECT_NEAR(m.execute(r, b, kId).kick_speed_mps, 4.0, kTol);
  r.params.kick_speed_mps = 2.5;  // a pass
  next_frame(b);
  EXPECT_NEAR(m.execute(r, b, kId).kick_speed_mps, 2.5, kTol);
}

TEST(SkillMachineTest, NoKickDrivesTheBallWithTheDribbler) {
  const Vec2 at{0, 0};
  const Vec2 ball = ball_at_front(at, 0.0, 0.005);
  auto b = belief_with(at, 0.0, ball);
  SkillMachine m;
  const nav::RobotCommand c = m.execute(move_ball({1.4, 0.0}, KickMode::kNoKick), b, kId);
  EXPECT_EQ(m.skill(), Skill::kDriveToGoal);
  EXPECT_EQ(m.stats().count(Skill::kGotoBall, Cause::kWithinDriveRange, Skill::kDriveToGoal), 1);
  EXPECT_EQ(c.kick_speed_mps, 0.0);
  EXPECT_TRUE(c.dribble);
  EXPECT_EQ(c.mode, nav::CommandMode::kNavigate);  // Table 4: command.navigate <- true
  // Toward a point 0.4 m ahead of the ball, at dribbling speed and turn rate.
  EXPECT_NEAR(c.target_m.x, ball.x + 0.4 - kTouch, kTol);
  EXPECT_NEAR(c.target_m.y, 0.0, kTol);
  EXPECT_NEAR(c.max_speed_mps, 1.0, kTol);
  EXPECT_NEAR(c.max_omega_radps, 2.5, kTol);
}

TEST(SkillMachineTest, DriveToGoalHandsBackToGotoBallWhenTheBallSlidesToTheSide) {
  const Vec2 at{0, 0};
  auto b = belief_with(at, 0.0, ball_at_front(at, 0.0, 0.005));
  SkillMachine m;
  const SkillRequest r = move_ball({1.4, 0.0}, KickMode::kNoKick);
  m.execute(r, b, kId);
  ASSERT_EQ(m.skill(), Skill::kDriveToGoal);
  next_frame(b);
  b.ball.pos_m = ball_at_front(at, 0.0, 0.005, 0.08);  // off the front, seen
  m.execute(r, b, kId);
  EXPECT_EQ(m.skill(), Skill::kGotoBall);
  EXPECT_EQ(m.stats().count(Skill::kDriveToGoal, Cause::kBallTooFarToSide, Skill::kGotoBall), 1);
}

TEST(SkillMachineTest, DriveToGoalKeepsAHiddenBallThatTrackingBelievesHeld) {
  const Vec2 at{0, 0};
  auto b = belief_with(at, 0.0, ball_at_front(at, 0.0, 0.005));
  SkillMachine m;
  const SkillRequest r = move_ball({1.4, 0.0}, KickMode::kNoKick);
  m.execute(r, b, kId);
  ASSERT_EQ(m.skill(), Skill::kDriveToGoal);
  next_frame(b);
  b.ball.seen = false;
  b.ball.age_s = 0.3;
  b.ball.on_dribbler_of = tracking::RobotRef{tracking::Side::kOwn, kId};
  m.execute(r, b, kId);
  EXPECT_EQ(m.skill(), Skill::kDriveToGoal);
}

TEST(SkillMachineTest, DriveToGoalKicksOnceTheShotIsLinedUp) {
  // The ball on the front, the target 90 degrees to the left: drive (pivot) first.
  const Vec2 at{0, 0};
  const Vec2 ball = ball_at_front(at, 0.0, 0.005);
  auto b = belief_with(at, 0.0, ball);
  SkillMachine m;
  const SkillRequest r = move_ball(ball + Vec2{0.0, 1.0}, KickMode::kKickIfWeCan);
  nav::RobotCommand c = m.execute(r, b, kId);
  ASSERT_EQ(m.skill(), Skill::kDriveToGoal);
  // Pivoting: the heading leads by 2.5 rad/s x 1/30 s, the centre on the touching circle.
  const double h = 2.5 / 30;
  EXPECT_EQ(c.mode, nav::CommandMode::kMove);
  EXPECT_NEAR(c.theta_rad, h, kTol);
  EXPECT_NEAR(c.target_m.x, ball.x - kTouch * std::cos(h), kTol);
  EXPECT_NEAR(c.target_m.y, ball.y - kTouch * std::sin(h), kTol);
  EXPECT_EQ(c.kick_speed_mps, 0.0);
  // Turned round: the robot now faces the target with the ball still on its front.
  next_frame(b);
  robot_of(b).theta_rad = std::numbers::pi / 2;
  robot_of(b).pos_m = ball - Vec2{0.0, kTouch + 0.005};
  c = m.execute(r, b, kId);
  EXPECT_EQ(m.skill(), Skill::kKick);
  EXPECT_EQ(m.stats().count(Skill::kDriveToGoal, Cause::kCanKick, Skill::kKick), 1);
  EXPECT_GT(c.kick_speed_mps, 0.0);
}

TEST(SkillMachineTest, TimeInTheSkillComesFromTheBeliefsTicks) {
  // The ball stays on the front but the kick never fires: after 0.5 s (120 ticks) Kick gives
  // up, and DriveToGoal waits 0.3 s (72 ticks) before it tries again.
  const Vec2 at{0, 0};
  auto b = belief_with(at, 0.0, ball_at_front(at, 0.0, 0.005));
  SkillMachine m;
  const SkillRequest r = move_ball({1.4, 0.0}, KickMode::kKickIfWeCan);
  m.execute(r, b, kId);
  ASSERT_EQ(m.skill(), Skill::kKick);
  b.time = sim::wire::Time{120};
  m.execute(r, b, kId);
  EXPECT_EQ(m.skill(), Skill::kKick);  // 0.5 s is not more than 0.5 s
  b.time = sim::wire::Time{128};
  m.execute(r, b, kId);
  EXPECT_EQ(m.skill(), Skill::kDriveToGoal);
  EXPECT_EQ(m.stats().count(Skill::kKick, Cause::kTimeout, Skill::kDriveToGoal), 1);
  b.time = sim::wire::Time{192};  // 64 ticks in DriveToGoal
  m.execute(r, b, kId);
  EXPECT_EQ(m.skill(), Skill::kDriveToGoal);
  b.time = sim::wire::Time{200};  // 72 ticks
  m.execute(r, b, kId);
  EXPECT_EQ(m.skill(), Skill::kKick);
}

TEST(SkillMachineTest, TheKickerRechargesAfterASeenKick) {
  const Vec2 at{0, 0};
  const Vec2 on_front = ball_at_front(at, 0.0, 0.005);
  auto b = belief_with(at, 0.0, on_front);
  SkillMachine m;
  const SkillRequest r = move_ball({1.4, 0.0}, KickMode::kKickIfWeCan);
  ASSERT_GT(m.execute(r, b, kId).kick_speed_mps, 0.0);
  // Next frame the ball flies off along the heading at 3.5 m/s: kicked.
  next_frame(b);
  b.ball.pos_m = {0.25, 0.0};
  b.ball.vel_mps = {3.5, 0.0};
  m.execute(r, b, kId);
  EXPECT_EQ(m.skill(), Skill::kGotoBall);
  EXPECT_EQ(m.stats().count(Skill::kKick, Cause::kBallNotOnFront, Skill::kGotoBall), 1);
  ASSERT_TRUE(m.sensors());
  EXPECT_FALSE(m.sensors()->kicker_ready);
  // A ball back on the front at once cannot be kicked: carry it instead.
  next_frame(b);
  b.ball.pos_m = on_front;
  b.ball.vel_mps = {};
  m.execute(r, b, kId);
  EXPECT_EQ(m.skill(), Skill::kDriveToGoal);
  // 0.5 s after the kick the kicker is ready again.
  b.time = sim::wire::Time{kTicksPerFrame + 120};
  m.execute(r, b, kId);
  EXPECT_EQ(m.skill(), Skill::kKick);
}

TEST(SkillMachineTest, DribbleToPointNeverKicks) {
  const Vec2 at{0, 0};
  auto b = belief_with(at, 0.0, ball_at_front(at, 0.0, 0.005));
  SkillMachine m;
  SkillRequest r;
  r.machine = Machine::kDribbleToPoint;
  r.params.target_m = {1.0, 0.0};
  r.params.kick = KickMode::kKickIfWeCan;  // ignored by this machine
  const nav::RobotCommand c = m.execute(r, b, kId);
  EXPECT_EQ(m.skill(), Skill::kDribbleToPosition);
  EXPECT_EQ(m.stats().count(Skill::kGotoBall, Cause::kGotBall, Skill::kDribbleToPosition), 1);
  EXPECT_EQ(c.kick_speed_mps, 0.0);
  EXPECT_TRUE(c.dribble);
}

TEST(SkillMachineTest, TheChainBoundStopsAnOscillationWithinAFrame) {
  // Mis-tuned: DriveToGoal gives the ball up at any side offset, GotoBall drives it at up to
  // 30 mm. A ball 10 mm off centre makes the two hand over to each other for ever.
  SkillConfig cfg;
  cfg.drive_exit_side_m = 0.0;
  const Vec2 at{0, 0};
  auto b = belief_with(at, 0.0, ball_at_front(at, 0.0, 0.005, 0.01));
  SkillMachine m(cfg);
  m.execute(move_ball({1.4, 0.0}, KickMode::kNoKick), b, kId);
  ASSERT_EQ(m.frame_transitions().size(), 3u);
  EXPECT_EQ(m.frame_transitions()[0].to, Skill::kDriveToGoal);
  EXPECT_EQ(m.frame_transitions()[1].to, Skill::kGotoBall);
  EXPECT_EQ(m.frame_transitions()[2].to, Skill::kDriveToGoal);
  EXPECT_EQ(m.skill(), Skill::kDriveToGoal);
  EXPECT_EQ(m.diagnostics().chain_limit_hits, 1);
  // The loop detector saw it.
  bool two_node = false;
  for (const LoopReport& l : m.loops().reports())
    two_node = two_node || (l.kind == LoopKind::kTwoNode && l.a == Skill::kGotoBall &&
                            l.b == Skill::kDriveToGoal);
  EXPECT_TRUE(two_node);
}

TEST(SkillMachineTest, AMissingRobotGetsAStopAndKeepsItsState) {
  const Vec2 at{0, 0};
  auto b = belief_with(at, 0.0, ball_at_front(at, 0.0, 0.005));
  SkillMachine m;
  const SkillRequest r = move_ball({1.4, 0.0}, KickMode::kNoKick);
  m.execute(r, b, kId);
  ASSERT_EQ(m.skill(), Skill::kDriveToGoal);
  next_frame(b);
  const nav::RobotCommand c = m.execute(r, b, kId + 1);
  EXPECT_EQ(c.mode, nav::CommandMode::kStop);
  EXPECT_EQ(m.diagnostics().robot_missing, 1);
  EXPECT_EQ(m.skill(), Skill::kDriveToGoal);
}

}  // namespace
}  // namespace stp::skills
