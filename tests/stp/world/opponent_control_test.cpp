// Whether an opponent has taken the ball (stp/world/opponent_control.cpp): a held ball counts
// after half a second in a row, a brief touch or a contested ball never does, a bobble of a
// frame or two does not restart the hold, and nothing counts while the game is stopped.
#include "stp/world/opponent_control.h"

#include <gtest/gtest.h>

#include "belief_builder.h"

namespace stp::world {
namespace {

using sim::wire::Vec2;
using test::BeliefBuilder;

// Frames are 8 ticks at 240 Hz (1/30 s); gain_s 0.5 s is 15 frames, release_s 0.2 s 6 frames.

GameState running() {
  GameState g;
  g.run = RunState::kRunning;
  return g;
}

// Opponent 5 with the ball on its front, our robot 1 a metre away.
BeliefBuilder held() {
  BeliefBuilder s;
  s.ball({0.1, 0.0}).opponent(5, {0.0, 0.0}).own(1, {-1.0, 0.0}).game(running());
  return s;
}

TEST(OpponentControlTest, ABallHeldOnAnOpponentsFrontIsHeldAfterHalfASecond) {
  OpponentControlTracker t;
  const BeliefBuilder s = held();
  for (int f = 0; f < 15; ++f) EXPECT_FALSE(t.update(s.at(f)).held) << f;
  const OpponentControl& c = t.update(s.at(15));
  EXPECT_TRUE(c.held);
  EXPECT_EQ(c.track, 5);
  EXPECT_EQ(c.since, (sim::wire::Time{0}));
}

TEST(OpponentControlTest, ABriefTouchIsNoHold) {
  OpponentControlTracker t;
  BeliefBuilder s = held();
  for (int f = 0; f < 9; ++f) EXPECT_FALSE(t.update(s.at(f)).held);  // 0.3 s of touching
  s.ball_at({0.6, 0.0});                                             // then the ball is gone
  for (int f = 9; f < 40; ++f) EXPECT_FALSE(t.update(s.at(f)).held) << f;
}

TEST(OpponentControlTest, ABobbleOfAFrameDoesNotRestartTheHold) {
  OpponentControlTracker t;
  BeliefBuilder s = held();
  for (int f = 0; f < 10; ++f) t.update(s.at(f));
  s.ball_at({0.3, 0.0});  // two frames off the front
  t.update(s.at(10));
  t.update(s.at(11));
  s.ball_at({0.1, 0.0});
  for (int f = 12; f < 15; ++f) EXPECT_FALSE(t.update(s.at(f)).held);
  EXPECT_TRUE(t.update(s.at(15)).held);  // half a second after frame 0
}

TEST(OpponentControlTest, AContestedBallIsNobodys) {
  OpponentControlTracker t;
  BeliefBuilder s;
  // Our robot 1 is as near the ball as the opponent: a scrum, not a loss.
  s.ball({0.1, 0.0}).opponent(5, {0.0, 0.0}).own(1, {0.2, 0.0}).game(running());
  for (int f = 0; f < 40; ++f) EXPECT_FALSE(t.update(s.at(f)).held) << f;
}

TEST(OpponentControlTest, AnOpponentDrivingTheBallAheadOfItHoldsIt) {
  OpponentControlTracker t;
  BeliefBuilder s;
  // 0.17 m ahead of an opponent driving at 1 m/s with it: beyond contact, but driven.
  s.ball({0.17, 0.0}, {1.0, 0.0}).opponent(5, {0.0, 0.0}).own(1, {-1.0, 0.5}).game(running());
  s.b.opponents[0].vel_mps = {1.0, 0.0};
  for (int f = 0; f < 15; ++f) t.update(s.at(f));
  EXPECT_TRUE(t.update(s.at(15)).held);
  // The same ball behind the opponent's motion is not driven.
  OpponentControlTracker u;
  s.b.opponents[0].vel_mps = {-1.0, 0.0};
  s.b.ball.vel_mps = {-1.0, 0.0};
  for (int f = 0; f < 20; ++f) EXPECT_FALSE(u.update(s.at(f)).held);
}

TEST(OpponentControlTest, ABallOnOurDribblerIsOursHoweverNearAnOpponent) {
  OpponentControlTracker t;
  BeliefBuilder s = held();
  s.b.ball.seen = false;
  s.b.ball.on_dribbler_of = tracking::RobotRef{tracking::Side::kOwn, 1};
  for (int f = 0; f < 40; ++f) EXPECT_FALSE(t.update(s.at(f)).held);
  // On the opponent's dribbler it is theirs.
  OpponentControlTracker u;
  s.b.ball.on_dribbler_of = tracking::RobotRef{tracking::Side::kOpponent, 5};
  for (int f = 0; f < 15; ++f) u.update(s.at(f));
  EXPECT_EQ(u.update(s.at(15)).track, 5);
}

TEST(OpponentControlTest, NothingIsHeldWhileTheGameIsStopped) {
  OpponentControlTracker t;
  BeliefBuilder s = held();
  GameState stopped;
  stopped.run = RunState::kStopped;
  s.game(stopped);
  for (int f = 0; f < 40; ++f) EXPECT_FALSE(t.update(s.at(f)).held);
}

}  // namespace
}  // namespace stp::world
