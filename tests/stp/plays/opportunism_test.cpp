// Tests for play opportunism (stp/plays/opportunism.cpp, paper section 5.3 and Fig. 6): a shot
// chance needs the ball at the kicker, an open goal with a good score and the robot already
// facing inside the open interval; a clear chance needs the ball deep in our half, the robot
// facing up-field and no shot; the monitor keeps a chance through a short dip and drops it
// hold_s after it was last seen.
//
// The scenes are drawn by hand on the default field (their goal mouth at x = 1.4 from
// y = -0.35 to 0.35). The ball sits at the kicker of robot 1: 0.0965 m (front 0.075 + ball
// radius 0.0215) ahead of the robot's centre along its heading. Robots block shots as discs of
// 0.09 + 0.0215 = 0.1115 m. Scores are erf(width / (2 sqrt(2) 0.03)) (eval/aim.h).
#include "stp/plays/opportunism.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace stp::plays {
namespace {

using sim::wire::Vec2;

constexpr double kPi = std::numbers::pi;
constexpr double kOnFront = 0.0965;
// The ball used by the shooting scenes: 0.8035 m short of their goal line, on the x axis.
constexpr Vec2 kShotBall{0.5965, 0.0};
const std::vector<int> kRobots = {1};

struct Scene {
  world::Belief belief;

  Scene() {
    belief.game.run = world::RunState::kRunning;
    belief.ball.valid = true;
    belief.ball.seen = true;
  }
  // Robot `id` with heading `theta` and the ball at its kicker.
  Scene& holder(int id, Vec2 ball, double theta) {
    belief.ball.pos_m = ball;
    world::OwnRobot r;
    r.id = id;
    r.theta_rad = theta;
    r.pos_m = ball - Vec2{std::cos(theta), std::sin(theta)} * kOnFront;
    r.seen = true;
    belief.own.push_back(r);
    return *this;
  }
  Scene& opponent(int track, Vec2 p) {
    world::Opponent o;
    o.track_id = track;
    o.pos_m = p;
    o.seen = true;
    belief.opponents.push_back(o);
    return *this;
  }
  Scene& turn(int id, double theta) {
    for (world::OwnRobot& r : belief.own)
      if (r.id == id) r.theta_rad = theta;
    return *this;
  }
  // Camera frame n at 30 Hz (8 ticks of 240 Hz).
  const world::Belief& at(int frame) {
    belief.time = sim::wire::Time{static_cast<std::int64_t>(frame) * 8};
    return belief;
  }
};

TEST(OpportunityTest, ShootsWhenTheBallIsAtTheKickerFacingAnOpenGoal) {
  // The posts are at atan(0.35 / 0.8035) = +-0.4108 rad from the ball: a 0.8216 rad interval,
  // score erf(9.68) = 1 to double precision; heading 0 is its centre.
  Scene s;
  s.holder(1, kShotBall, 0.0);
  const auto c = find_opportunity(s.at(0), kRobots, {});
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->robot_id, 1);
  EXPECT_EQ(c->action, Opportunity::kShoot);
  EXPECT_NEAR(c->score, 1.0, 1e-9);
}

TEST(OpportunityTest, ScoreIsTheAimScoreOfTheGapTheRobotFaces) {
  // An opponent at (1.0, 0), 0.4035 m from the ball, shadows asin(0.1115 / 0.4035) = 0.2800 rad
  // either side of 0: two gaps of 0.4108 - 0.2800 = 0.1308 rad remain; the first one
  // counter-clockwise, [-0.4108, -0.2800] with centre -0.3454, is chosen. Facing its centre:
  // score erf(0.1308 / 0.08485) = 0.9708.
  Scene s;
  s.holder(1, kShotBall, -0.3454).opponent(5, {1.0, 0.0});
  const auto c = find_opportunity(s.at(0), kRobots, {});
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->action, Opportunity::kShoot);
  EXPECT_NEAR(c->score, 0.9708, 1e-3);
  // The heading must be 0.05 rad inside the gap's edges: the gap's half-width is 0.0654, so a
  // heading 0.03 off its centre (only 0.035 from an edge) is no chance.
  s.turn(1, -0.3454 + 0.03);
  EXPECT_FALSE(find_opportunity(s.at(0), kRobots, {}).has_value());
}

TEST(OpportunityTest, NoShotThroughABlockedGoal) {
  // An opponent 0.2535 m in front of the ball shadows asin(0.1115 / 0.2535) = 0.4554 rad either
  // side, wider than the goal's 0.4108: nothing is open (and x > -0.5: no clear either).
  Scene s;
  s.holder(1, kShotBall, 0.0).opponent(5, {0.85, 0.0});
  EXPECT_FALSE(find_opportunity(s.at(0), kRobots, {}).has_value());
}

TEST(OpportunityTest, NoShotBelowTheMinimumScore) {
  // Two opponents at (1.0, +-0.12): each 0.4210 m away at +-0.2887 rad, shadowing 0.2681 rad
  // either side; the gap between them is [-0.0206, 0.0206], 0.0420 rad wide, score
  // erf(0.0420 / 0.08485) = 0.516. With no heading margin the robot facing 0 is inside it; the
  // default 0.85 refuses the chance, a 0.5 threshold takes it.
  Scene s;
  s.holder(1, kShotBall, 0.0).opponent(5, {1.0, 0.12}).opponent(6, {1.0, -0.12});
  OpportunismConfig config;
  config.heading_margin_rad = 0.0;
  EXPECT_FALSE(find_opportunity(s.at(0), kRobots, config).has_value());
  config.min_shot_score = 0.5;
  const auto c = find_opportunity(s.at(0), kRobots, config);
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->score, 0.516, 1e-3);
}

TEST(OpportunityTest, NoShotWhenTheRobotFacesAway) {
  // The goal is open from the ball but the robot faces +y (pi/2, far outside +-0.41).
  Scene s;
  s.holder(1, kShotBall, kPi / 2);
  EXPECT_FALSE(find_opportunity(s.at(0), kRobots, {}).has_value());
}

TEST(OpportunityTest, TheBallMustBeAtTheKicker) {
  // 0.03 m beyond the kicker point is within ball_gap_m (0.04); 0.05 m is not.
  Scene s;
  s.holder(1, kShotBall, 0.0);
  s.belief.ball.pos_m = kShotBall + Vec2{0.03, 0.0};
  EXPECT_TRUE(find_opportunity(s.at(0), kRobots, {}).has_value());
  s.belief.ball.pos_m = kShotBall + Vec2{0.05, 0.0};
  EXPECT_FALSE(find_opportunity(s.at(0), kRobots, {}).has_value());
  // Unseen and believed on the robot's dribbler (tracking's occlusion model): held, whatever
  // the stale position says. The shot is still judged from that position (0.6465, 0), where
  // the goal is open and heading 0 is inside it.
  s.belief.ball.seen = false;
  s.belief.ball.on_dribbler_of = tracking::RobotRef{tracking::Side::kOwn, 1};
  EXPECT_TRUE(find_opportunity(s.at(0), kRobots, {}).has_value());
  // On someone else's dribbler it is not ours.
  s.belief.ball.on_dribbler_of = tracking::RobotRef{tracking::Side::kOpponent, 1};
  EXPECT_FALSE(find_opportunity(s.at(0), kRobots, {}).has_value());
}

TEST(OpportunityTest, OnlyTheRobotsOfferedAreConsidered) {
  // The goalie (or a pinned robot) is left out of the span by the team: never an opportunist.
  Scene s;
  s.holder(1, kShotBall, 0.0);
  EXPECT_FALSE(find_opportunity(s.at(0), std::vector<int>{2, 3}, {}).has_value());
}

TEST(OpportunityTest, ClearsDeepInOurHalfWithNoShot) {
  // Robot at (-1.0, 0.5) facing 0.5 rad: the ball at its kicker is at (-0.9153, 0.5463). The
  // goal is seen between atan2(-0.896, 2.315) = -0.369 and atan2(-0.196, 2.315) = -0.085 rad:
  // heading 0.5 is outside, no shot. The ball is behind x = -0.5 and the robot faces within
  // 1 rad of +x: clear.
  Scene s;
  s.holder(1, {-1.0 + kOnFront * std::cos(0.5), 0.5 + kOnFront * std::sin(0.5)}, 0.5);
  const auto c = find_opportunity(s.at(0), kRobots, {});
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->action, Opportunity::kClear);
  EXPECT_DOUBLE_EQ(c->score, 1.0);
}

TEST(OpportunityTest, NoClearFacingOurGoalOrOutsideTheZone) {
  // Facing 2.5 rad (toward our own goal line): more than 1 rad from +x.
  Scene back;
  back.holder(1, {-1.0 + kOnFront * std::cos(2.5), 0.5 + kOnFront * std::sin(2.5)}, 2.5);
  EXPECT_FALSE(find_opportunity(back.at(0), kRobots, {}).has_value());
  // Facing 0.5 rad with the ball at (-0.215, 0.546), in front of the -0.5 line; the goal is
  // seen between atan2(-0.896, 1.615) = -0.506 and atan2(-0.196, 1.615) = -0.121 rad from
  // there, so no shot either.
  Scene ahead;
  ahead.holder(1, {-0.3 + kOnFront * std::cos(0.5), 0.5 + kOnFront * std::sin(0.5)}, 0.5);
  EXPECT_FALSE(find_opportunity(ahead.at(0), kRobots, {}).has_value());
}

TEST(OpportunityTest, NoneWhenDisabledOrTheGameIsNotRunning) {
  Scene s;
  s.holder(1, kShotBall, 0.0);
  OpportunismConfig off;
  off.enabled = false;
  EXPECT_FALSE(find_opportunity(s.at(0), kRobots, off).has_value());
  s.belief.game.run = world::RunState::kStopped;
  EXPECT_FALSE(find_opportunity(s.at(0), kRobots, {}).has_value());
}

TEST(OpportunityMonitorTest, KeepsAChanceThroughAOneFrameDip) {
  Scene s;
  s.holder(1, kShotBall, 0.0);
  OpportunityMonitor monitor;
  const auto first = monitor.update(s.at(0), kRobots);
  ASSERT_TRUE(first.has_value());
  // One frame turned 0.5 rad off (outside the +-0.41 interval): no chance this frame...
  s.turn(1, 0.5);
  ASSERT_FALSE(find_opportunity(s.at(1), kRobots, {}).has_value());
  // ...but the monitor still holds it, and it is the same chance when it comes back.
  EXPECT_EQ(monitor.update(s.at(1), kRobots), first);
  s.turn(1, 0.0);
  EXPECT_EQ(monitor.update(s.at(2), kRobots), first);
}

TEST(OpportunityMonitorTest, DropsTheChanceHoldSecondsAfterItWasLastSeen) {
  // Last seen at frame 0 (t = 0). hold_s = 0.3: frame 9 (t = 72 / 240 = 0.3 s) is not yet
  // past it; frame 10 (0.333 s) is.
  Scene s;
  s.holder(1, kShotBall, 0.0);
  OpportunityMonitor monitor;
  ASSERT_TRUE(monitor.update(s.at(0), kRobots).has_value());
  s.turn(1, kPi / 2);
  for (int frame = 1; frame <= 9; ++frame)
    EXPECT_TRUE(monitor.update(s.at(frame), kRobots).has_value()) << "frame " << frame;
  EXPECT_FALSE(monitor.update(s.at(10), kRobots).has_value());
}

TEST(OpportunityMonitorTest, AStoppageEndsTheChanceAtOnce) {
  Scene s;
  s.holder(1, kShotBall, 0.0);
  OpportunityMonitor monitor;
  ASSERT_TRUE(monitor.update(s.at(0), kRobots).has_value());
  s.belief.game.run = world::RunState::kStopped;
  EXPECT_FALSE(monitor.update(s.at(1), kRobots).has_value());
  // And it does not come back from memory when play resumes without a chance.
  s.belief.game.run = world::RunState::kRunning;
  s.turn(1, kPi / 2);
  EXPECT_FALSE(monitor.update(s.at(2), kRobots).has_value());
}

}  // namespace
}  // namespace stp::plays
