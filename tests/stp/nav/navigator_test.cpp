// Tests for the navigator (stp/nav/navigator.cpp): the obstacles a command implies, the packet
// for each command mode, and determinism of the planned packet.
#include "stp/nav/navigator.h"

#include <gtest/gtest.h>

#include <cmath>

#include "stp/skills/skill_config.h"
#include "stp/tactics/goalie.h"

namespace stp::nav {
namespace {

using sim::wire::Vec2;

world::OwnRobot own_robot(int id, Vec2 pos, double theta = 0.0) {
  world::OwnRobot r;
  r.id = id;
  r.pos_m = pos;
  r.theta_rad = theta;
  r.seen = true;
  return r;
}

world::Opponent opponent(int track, Vec2 pos) {
  world::Opponent o;
  o.track_id = track;
  o.pos_m = pos;
  o.seen = true;
  return o;
}

RobotCommand command(CommandMode mode, Vec2 target = {}) {
  RobotCommand c;
  c.mode = mode;
  c.target_m = target;
  return c;
}

world::Belief belief_with(Vec2 robot, double theta = 0.0) {
  world::Belief b;
  b.own.push_back(own_robot(1, robot, theta));
  b.ball.valid = true;
  b.ball.pos_m = {0.5, 0.0};
  return b;
}

sim::wire::RandomStream stream() {
  return sim::wire::RandomStream(7, "test/nav");
}

TEST(NavigatorTest, OtherRobotsAreObstaclesAndTheRobotItselfIsNot) {
  world::Belief b = belief_with({-1.0, 0.0});
  b.own.push_back(own_robot(2, {0.0, 0.3}));
  b.opponents.push_back(opponent(5, {0.2, -0.4}));
  RobotCommand c = command(CommandMode::kNavigate);
  c.avoid_our_defense_area = false;
  c.avoid_their_defense_area = false;
  const ObstacleSet set = obstacles_for(b, 1, c, NavigatorConfig{});
  ASSERT_EQ(set.circles.size(), 2u);
  EXPECT_DOUBLE_EQ(set.circles[0].centre_m.y, 0.3);
  EXPECT_DOUBLE_EQ(set.circles[0].radius_m, 0.09 + 0.09 + 0.03);
  EXPECT_DOUBLE_EQ(set.circles[1].centre_m.x, 0.2);
  EXPECT_TRUE(set.boxes.empty());
}

TEST(NavigatorTest, BallDefenseAreasAndKeepOutFollowTheCommand) {
  const world::Belief b = belief_with({-1.0, 0.6});
  RobotCommand c = command(CommandMode::kNavigate);
  c.avoid_ball = true;
  c.ball_margin_m = 0.01;
  c.ball_keep_out_m = 0.5;
  const ObstacleSet set = obstacles_for(b, 1, c, NavigatorConfig{});
  ASSERT_EQ(set.circles.size(), 2u);  // the ball, and the keep-out circle
  EXPECT_DOUBLE_EQ(set.circles[0].radius_m, 0.0215 + 0.09 + 0.01);
  EXPECT_DOUBLE_EQ(set.circles[1].radius_m, 0.5);
  EXPECT_EQ(set.boxes.size(), 2u);
}

TEST(NavigatorTest, AZoneTheRobotIsInsideIsLeftOutSoItCanLeave) {
  // In our defense area and within the keep-out circle of a ball at (-1.2, 0).
  world::Belief b = belief_with({-1.3, 0.0});
  b.ball.pos_m = {-1.0, 0.0};
  RobotCommand c = command(CommandMode::kNavigate);
  c.ball_keep_out_m = 0.5;
  const ObstacleSet set = obstacles_for(b, 1, c, NavigatorConfig{});
  EXPECT_TRUE(set.circles.empty());
  ASSERT_EQ(set.boxes.size(), 1u);  // only theirs
  EXPECT_GT(set.boxes[0].min_m.x, 0.0);
}

TEST(NavigatorTest, ABallInOurDefenseAreaIsTheGoaliesAndOthersKeepClearOfIt) {
  // Our defense area: x from -1.4 to -1.15, |y| <= 0.5. The ball lies inside, near its corner.
  world::Belief b = belief_with({-0.8, 0.6});
  b.ball.pos_m = {-1.25, 0.45};
  RobotCommand c = command(CommandMode::kNavigate, b.ball.pos_m);  // a skill that wants the ball
  c.avoid_ball = false;
  c.avoid_their_defense_area = false;
  const NavigatorConfig config;
  const ObstacleSet field_robot = obstacles_for(b, 1, c, config);
  ASSERT_EQ(field_robot.circles.size(), 1u);
  EXPECT_DOUBLE_EQ(field_robot.circles[0].centre_m.x, -1.25);
  EXPECT_DOUBLE_EQ(field_robot.circles[0].radius_m, 0.0215 + 0.09 + config.goalie_ball_margin_m);

  // The goalie may take it.
  RobotCommand goalie = c;
  goalie.avoid_our_defense_area = false;
  EXPECT_TRUE(obstacles_for(b, 1, goalie, config).circles.empty());

  // Just outside the line (within the margin) it is still the goalie's; well outside it is not.
  b.ball.pos_m = {-1.13, 0.0};
  EXPECT_EQ(obstacles_for(b, 1, c, config).circles.size(), 1u);
  b.ball.pos_m = {-0.9, 0.0};
  EXPECT_TRUE(obstacles_for(b, 1, c, config).circles.empty());

  // Driven at the ball, the field robot's plan ends short of touching it.
  b.ball.pos_m = {-1.25, 0.45};
  Navigator nav(1, config, stream());
  const NavigationResult r = nav.drive(c, b);
  ASSERT_TRUE(r.plan.has_value());
  ASSERT_FALSE(r.plan->path.empty());
  EXPECT_GT((r.plan->path.back() - b.ball.pos_m).norm(), 0.0215 + 0.09 + 0.02);
  // So is a skill's direct last approach (kMove), which is planned in this case.
  RobotCommand approach = c;
  approach.mode = CommandMode::kMove;
  const NavigationResult m = nav.drive(approach, b);
  ASSERT_TRUE(m.plan.has_value());
  EXPECT_GT((m.plan->path.back() - b.ball.pos_m).norm(), 0.0215 + 0.09 + 0.02);
  approach.avoid_our_defense_area = false;  // the goalie's own approach goes straight
  EXPECT_FALSE(nav.drive(approach, b).plan.has_value());
}

TEST(NavigatorTest, ARobotAtTheEdgeOfOurDefenseAreaMaySlideAlongOrLeaveButNotGoDeeper) {
  // Our area ends at x = -1.15; grown by the radius and margin (0.14) the box ends at -1.01.
  // A robot at x = -1.1 (pushed there) is inside the grown box, not in the area itself.
  world::Belief b = belief_with({-1.1, 0.0});
  b.ball.valid = false;
  RobotCommand c = command(CommandMode::kNavigate);
  c.avoid_their_defense_area = false;
  const ObstacleSet set = obstacles_for(b, 1, c, NavigatorConfig{});
  ASSERT_EQ(set.boxes.size(), 1u);
  EXPECT_NEAR(set.boxes[0].max_m.x, -1.101, 1e-9);           // moved to just beyond the robot
  EXPECT_FALSE(set.segment_free({-1.1, 0.0}, {-1.3, 0.0}));  // deeper: no
  EXPECT_TRUE(set.segment_free({-1.1, 0.0}, {-1.1, 0.3}));   // along: yes
  EXPECT_TRUE(set.segment_free({-1.1, 0.0}, {-0.5, 0.0}));   // out: yes

  // With the ball on its dribbler the robot reaches further, and so does the box.
  b.own[0].pos_m = {-1.0, 0.0};
  EXPECT_NEAR(obstacles_for(b, 1, c, NavigatorConfig{}).boxes[0].max_m.x, -1.01, 1e-9);
  c.dribble = true;
  EXPECT_NEAR(obstacles_for(b, 1, c, NavigatorConfig{}).boxes[0].max_m.x, -1.001, 1e-9);
}

TEST(NavigatorTest, NavigatesAroundARobotInTheWay) {
  world::Belief b = belief_with({-1.0, 0.0});
  b.ball.valid = false;
  b.opponents.push_back(opponent(1, {-0.5, 0.0}));
  Navigator nav(1, NavigatorConfig{}, stream());
  const RobotCommand c = command(CommandMode::kNavigate, {0.0, 0.0});
  const NavigationResult r = nav.drive(c, b);
  ASSERT_TRUE(r.plan.has_value());
  EXPECT_TRUE(r.plan->reached());
  EXPECT_EQ(r.plan->status, PlanStatus::kPlanned);
  const ObstacleSet set = obstacles_for(b, 1, c, NavigatorConfig{});
  for (std::size_t i = 0; i + 1 < r.plan->path.size(); ++i)
    EXPECT_TRUE(set.segment_free(r.plan->path[i], r.plan->path[i + 1]));
  // The first way-point leads off the straight line, and the robot starts toward it.
  const Vec2 wp = r.plan->next_waypoint_m;
  EXPECT_GT(std::abs(wp.y), 0.05);
  EXPECT_GT(r.packet.vx_mps, 0.0);
  EXPECT_GT(r.packet.vy_mps * wp.y, 0.0);  // heading 0: robot frame = team frame
}

// A robot holding its place for a restart keeps its target against a twitch of 1 cm (belief
// noise), but follows a real move; without the hold it follows every twitch.
TEST(NavigatorTest, AHeldTargetIgnoresSmallMovesOnly) {
  world::Belief b = belief_with({-0.5, 0.0});
  b.ball.valid = false;
  Navigator nav(1, NavigatorConfig{}, stream());
  RobotCommand c = command(CommandMode::kMove, {-0.5, 0.0});
  c.hold_target_m = 0.02;
  EXPECT_NEAR(nav.drive(c, b).packet.vy_mps, 0.0, 1e-9);  // at its place: still
  c.target_m = {-0.5, 0.01};
  EXPECT_NEAR(nav.drive(c, b).packet.vy_mps, 0.0, 1e-9);  // a twitch: still
  c.target_m = {-0.5, 0.05};
  EXPECT_GT(nav.drive(c, b).packet.vy_mps,
            0.05);  // a move: goes (from rest, one period of acceleration)
  c.target_m = {-0.5, 0.01};
  c.hold_target_m = 0.0;
  Navigator free(1, NavigatorConfig{}, stream());
  EXPECT_GT(free.drive(c, b).packet.vy_mps, 0.05);  // without the hold the twitch moves it
}

TEST(NavigatorTest, SameSeedSamePacket) {
  world::Belief b = belief_with({-1.0, 0.0});
  b.opponents.push_back(opponent(1, {-0.5, 0.02}));
  b.opponents.push_back(opponent(2, {-0.3, -0.25}));
  const RobotCommand c = command(CommandMode::kNavigate, {0.3, -0.1});
  Navigator n1(1, NavigatorConfig{}, stream());
  Navigator n2(1, NavigatorConfig{}, stream());
  for (int i = 0; i < 5; ++i) {
    const NavigationResult a = n1.drive(c, b);
    const NavigationResult d = n2.drive(c, b);
    EXPECT_EQ(a.packet, d.packet);
    EXPECT_EQ(a.plan->path, d.plan->path);
  }
}

TEST(NavigatorTest, VelocityKickAndDribblePassThrough) {
  const world::Belief b = belief_with({0.0, 0.0});
  Navigator nav(1, NavigatorConfig{}, stream());
  RobotCommand c = command(CommandMode::kVelocity);
  c.vx_mps = 0.4;
  c.vy_mps = -0.2;
  c.omega_radps = 1.0;
  c.kick_speed_mps = 3.0;
  c.dribble = true;
  const NavigationResult r = nav.drive(c, b);
  EXPECT_EQ(r.packet, (sim::wire::RadioPacket{1, 0.4, -0.2, 1.0, 3.0, true}));
  EXPECT_FALSE(r.plan.has_value());
}

TEST(NavigatorTest, MoveRespectsTheSpeedCapAndStopIsZero) {
  world::Belief b = belief_with({-1.0, 0.0});
  b.own[0].vel_mps = {0.5, 0.0};
  Navigator nav(1, NavigatorConfig{}, stream());
  RobotCommand c = command(CommandMode::kMove, {1.0, 0.0});
  c.max_speed_mps = 0.5;
  const NavigationResult r = nav.drive(c, b);
  EXPECT_LE(std::hypot(r.packet.vx_mps, r.packet.vy_mps), 0.5 + 1e-9);
  EXPECT_GT(r.packet.vx_mps, 0.4);
  c.mode = CommandMode::kStop;
  sim::wire::RadioPacket stopped;
  stopped.robot_id = 1;
  EXPECT_EQ(nav.drive(c, b).packet, stopped);
}

// Pressed into a corner by an opponent (from a press match: blue's robot 4 beside the ball in
// the corner, 17 cm from an opponent, outside the wall bounds): no free point is near, so the
// plan is start_blocked. The robot still drives at its goal, never toward the opponent nor
// into the walls, instead of standing there until the referee frees the ball.
TEST(NavigatorTest, ABuriedRobotSlidesTowardItsGoalAlongWhatHoldsIt) {
  world::Belief b = belief_with({1.214, 1.059}, 0.78);
  b.ball.pos_m = {1.374, 1.127};
  const Vec2 opp{1.11, 0.926};
  b.opponents.push_back(opponent(5, opp));
  b.dt_s = 1.0 / 30;
  RobotCommand c = command(CommandMode::kNavigate, {1.235, 0.988});
  c.avoid_ball = true;
  c.ball_margin_m = 0.03;
  Navigator nav(1, NavigatorConfig{}, stream());
  const NavigationResult r = nav.drive(c, b);
  ASSERT_TRUE(r.plan.has_value());
  ASSERT_EQ(r.plan->status, PlanStatus::kStartBlocked);
  const Vec2 v = r.motion.world_vel_mps;
  EXPECT_GT(v.norm(), 0.05);
  EXPECT_GE(v.dot(b.own[0].pos_m - opp), -1e-9);  // not toward the opponent
  EXPECT_LE(v.y, 1e-9);                           // not into the side wall it is past
  const Vec2 robot_frame = Vec2{r.packet.vx_mps, r.packet.vy_mps};
  EXPECT_NEAR(robot_frame.norm(), v.norm(), 1e-9);
}

// Three parts assume the navigator's margins without reading them (the skills sit below nav's
// config, the goalie tactic beside it): their defaults must agree, or a ball is nobody's again.
TEST(NavigatorTest, TheSkillsAndTheGoalieAssumeTheNavigatorsMargins) {
  const NavigatorConfig nav;
  const skills::SkillConfig skill;
  const tactics::GoalieConfig goalie;
  EXPECT_EQ(skill.approach_area_margin_m, nav.defense_margin_m);
  EXPECT_EQ(skill.goalie_clear_enter_margin_m, nav.goalie_ball_margin_m);
  EXPECT_EQ(goalie.clear_enter_margin_m, nav.goalie_ball_margin_m);
  EXPECT_EQ(goalie.clear_area_margin_m, skill.goalie_area_margin_m);
  EXPECT_GT(skill.goalie_area_margin_m, skill.goalie_clear_enter_margin_m);  // hysteresis
}

TEST(NavigatorTest, ARobotTrackingLostIsStopped) {
  const world::Belief b = belief_with({0.0, 0.0});
  Navigator nav(3, NavigatorConfig{}, stream());
  RobotCommand c = command(CommandMode::kMove, {1.0, 0.0});
  c.kick_speed_mps = 4.0;
  sim::wire::RadioPacket stopped;
  stopped.robot_id = 3;
  EXPECT_EQ(nav.drive(c, b).packet, stopped);
}

}  // namespace
}  // namespace stp::nav

namespace stp::nav {
namespace {

// guard_box: the approach to the box is braked so the robot can stop at its boundary; motion
// along it or away is kept; a robot inside is driven out through the nearest face.
TEST(DefenseGuardTest, BrakesTheApproachKeepsTangentialMotionAndPushesOut) {
  const Box box{{-1.6, -0.6}, {-1.0, 0.6}};
  const double a = 1.5, dt = 1.0 / 30;
  // Far away: untouched.
  EXPECT_NEAR(guard_box({0.0, 0.0}, {-1.0, 0.0}, box, a, dt, 10.0, 0.5).x, -1.0, 1e-12);
  // 2 cm out, driving in at 1 m/s: the inward speed falls to what stops in 2 cm.
  const Vec2 near = guard_box({-0.98, 0.0}, {-1.0, 0.5}, box, a, dt, 10.0, 0.5);
  EXPECT_GT(near.x, -0.3);
  EXPECT_LT(near.x, 0.0);
  EXPECT_NEAR(near.y, 0.5, 1e-12);  // along the face: kept
  // Driving away: kept.
  EXPECT_NEAR(guard_box({-0.98, 0.0}, {1.0, 0.0}, box, a, dt, 10.0, 0.5).x, 1.0, 1e-12);
  // 3 cm inside the front face: out at 0.3 m/s whatever was asked.
  const Vec2 out = guard_box({-1.03, 0.0}, {-1.0, 0.2}, box, a, dt, 10.0, 0.5);
  EXPECT_NEAR(out.x, 0.3, 1e-9);
  EXPECT_NEAR(out.y, 0.2, 1e-12);
  // Deep inside, nearest the side face: out through it, at most 0.5 m/s.
  EXPECT_NEAR(guard_box({-1.3, 0.45}, {}, box, a, dt, 10.0, 0.5).y, 0.5, 1e-9);
  // Nearest the face behind the goal line: out through the front instead, never into the goal.
  const Vec2 back = guard_box({-1.55, 0.0}, {}, box, a, dt, 10.0, 0.5);
  EXPECT_NEAR(back.x, 0.5, 1e-9);
  EXPECT_NEAR(back.y, 0.0, 1e-12);
}

// A field robot in our own goal leaves through the mouth, whatever its command: the way out of
// the defense area through a side face would run it into the goal's side wall, and the face
// behind the goal line into the goal's back. The goalie is not held.
TEST(DefenseGuardTest, AFieldRobotInOurGoalDrivesOutThroughTheMouth) {
  world::Belief b;
  b.ball.valid = false;
  world::OwnRobot self = own_robot(1, {-1.49, -0.2}, 0.0);
  b.own.push_back(self);
  NavigatorConfig config;
  RobotCommand c = command(CommandMode::kVelocity);
  c.vx_mps = -0.3;  // deeper in: what a skill chasing the ball into the goal asks
  c.vy_mps = -0.2;
  c.avoid_our_defense_area = true;
  Navigator nav(1, config, stream());
  const NavigationResult r = nav.drive(c, b);
  EXPECT_NEAR(r.packet.vx_mps, config.defense_guard_escape_max_mps, 1e-9);  // heading 0
  c.avoid_our_defense_area = false;                                         // the goalie
  EXPECT_NEAR(nav.drive(c, b).packet.vx_mps, -0.3, 1e-9);
}

// guard_circle: the approach to the disc is braked so the robot stops at its edge; motion along
// it or away is kept; inside, the robot backs straight away from the centre.
TEST(DefenseGuardTest, CircleGuardBrakesTheApproachAndBacksOut) {
  const Vec2 ball{-1.15, 0.0};
  const double keep = 0.09 + 0.0215 + 0.10, a = 1.5, dt = 1.0 / 30;
  // Far away: untouched.
  EXPECT_NEAR(guard_circle({0.0, 0.0}, {-1.0, 0.0}, ball, keep, a, dt, 10.0, 0.5).x, -1.0, 1e-12);
  // 2 cm outside the disc, closing at 1 m/s: braked to what stops in 2 cm; tangential kept.
  const Vec2 near =
      guard_circle({ball.x + keep + 0.02, 0.0}, {-1.0, 0.4}, ball, keep, a, dt, 10.0, 0.5);
  EXPECT_GT(near.x, -0.3);
  EXPECT_LT(near.x, 0.0);
  EXPECT_NEAR(near.y, 0.4, 1e-12);
  // 3 cm inside, asked to drive at the ball: backs away at 0.3 m/s.
  const Vec2 out =
      guard_circle({ball.x + keep - 0.03, 0.0}, {-0.5, 0.0}, ball, keep, a, dt, 10.0, 0.5);
  EXPECT_NEAR(out.x, 0.3, 1e-9);
  // Deep inside: at most the cap.
  EXPECT_NEAR(guard_circle({ball.x + 0.12, 0.0}, {}, ball, keep, a, dt, 10.0, 0.5).x, 0.5, 1e-9);
}

// A field robot 1 cm from a ball just inside our defense area (the goalie's ball), whatever its
// command, does not close on it: it backs away, its dribbler off. Its planned paths have no
// obstacle for a ball it is already that near (add_circle_unless_inside), so this guard is what
// keeps it off. The goalie is not held, nor a field robot near a ball out in the field.
TEST(DefenseGuardTest, AFieldRobotNearTheGoaliesBallBacksAway) {
  world::Belief b;
  b.ball.valid = true;
  b.ball.pos_m = {-1.16, -0.05};
  // The robot's surface 1 cm from the ball's, straight out in front of it (+x).
  world::OwnRobot self = own_robot(2, {-1.16 + 0.09 + 0.0215 + 0.01, -0.05}, 0.0);
  b.own.push_back(self);
  NavigatorConfig config;
  RobotCommand c = command(CommandMode::kVelocity);
  c.vx_mps = -0.4;  // at the ball: what GotoBall or a spin asks
  c.dribble = true;
  c.avoid_our_defense_area = true;
  Navigator nav(2, config, stream());
  const NavigationResult r = nav.drive(c, b);
  EXPECT_GT(r.packet.vx_mps, 0.5 * config.defense_guard_escape_max_mps);  // heading 0: away
  EXPECT_FALSE(r.packet.dribble);                                         // and lets go of it
  c.dribble = false;
  c.avoid_our_defense_area = false;  // the goalie
  EXPECT_NEAR(nav.drive(c, b).packet.vx_mps, -0.4, 1e-9);
  c.avoid_our_defense_area = true;
  b.ball.pos_m = {0.0, -0.05};  // a ball out in the field: its to play
  b.own[0].pos_m = {0.0 + 0.09 + 0.0215 + 0.01, -0.05};
  EXPECT_NEAR(nav.drive(c, b).packet.vx_mps, -0.4, 1e-9);
}

}  // namespace
}  // namespace stp::nav
