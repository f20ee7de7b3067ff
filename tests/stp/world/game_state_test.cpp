// The game state from RefBox characters (stp/world/game_state.cpp), fed the sequences the
// simulated referee sends (sim/referee.h): kickoff, free kick, penalty, goals, halves, force
// start, cancel, timeouts, and the kick that ends a restart.
#include "stp/world/game_state.h"

#include <gtest/gtest.h>

namespace stp::world {
namespace {

using sim::wire::RefereeCommand;
using sim::wire::TeamColour;
using sim::wire::Time;
using sim::wire::Vec2;

class GameStateTrackerTest : public ::testing::Test {
 protected:
  // Sends the characters of `sequence` one tick apart, starting at `tick_`.
  void send(GameStateTracker& t, std::initializer_list<char> sequence) {
    for (char c : sequence) {
      t.on_referee(*sim::wire::referee_command_from_char(c), Time{tick_});
      tick_ += 1;
    }
  }
  void ball(GameStateTracker& t, std::optional<Vec2> p) {
    t.on_ball(p, Time{tick_});
    tick_ += 8;
  }
  std::int64_t tick_ = 100;
};

TEST_F(GameStateTrackerTest, StartsHalted) {
  const GameStateTracker t(TeamColour::kYellow);
  EXPECT_EQ(t.state().run, RunState::kHalted);
  EXPECT_EQ(t.state().restart, Restart::kNone);
  EXPECT_FALSE(t.state().restart_pending());
  EXPECT_EQ(t.state().half, 1);
}

TEST_F(GameStateTrackerTest, OurKickoffRunsThroughSetupReadyAndTheKick) {
  GameStateTracker t(TeamColour::kYellow);
  send(t, {'1', 'S'});
  EXPECT_EQ(t.state().run, RunState::kStopped);
  send(t, {'k'});
  EXPECT_EQ(t.state().run, RunState::kRestartSetup);
  EXPECT_TRUE(t.state().is(Restart::kKickoff, true));
  EXPECT_EQ(t.state().since, Time{102});
  ball(t, Vec2{0.3, 0.0});  // robots placing; the ball is not watched before ' '
  EXPECT_EQ(t.state().run, RunState::kRestartSetup);

  send(t, {' '});
  EXPECT_EQ(t.state().run, RunState::kRestartReady);
  EXPECT_TRUE(t.state().is(Restart::kKickoff, true));
  EXPECT_FALSE(t.state().ready_ball_m.has_value());  // taken from the next ball
  ball(t, Vec2{0.0, 0.0});
  ASSERT_TRUE(t.state().ready_ball_m.has_value());
  EXPECT_EQ(*t.state().ready_ball_m, (Vec2{0.0, 0.0}));
  ball(t, std::nullopt);      // an unseen frame changes nothing
  ball(t, Vec2{0.03, 0.03});  // 42 mm: not yet kicked
  EXPECT_EQ(t.state().run, RunState::kRestartReady);
  const std::int64_t kick_tick = tick_;
  ball(t, Vec2{0.045, 0.03});  // 54 mm: kicked
  EXPECT_EQ(t.state().run, RunState::kRunning);
  EXPECT_EQ(t.state().restart, Restart::kNone);
  EXPECT_FALSE(t.state().restart_ours);
  EXPECT_FALSE(t.state().restart_pending());
  EXPECT_EQ(t.state().since, Time{kick_tick});
}

TEST_F(GameStateTrackerTest, TheirKickoffIsNotOursWhicheverColourWeAre) {
  GameStateTracker yellow(TeamColour::kYellow);
  GameStateTracker blue(TeamColour::kBlue);
  send(yellow, {'S', 'K'});
  send(blue, {'S', 'k'});
  EXPECT_TRUE(yellow.state().is(Restart::kKickoff, false));
  EXPECT_TRUE(blue.state().is(Restart::kKickoff, false));
  send(blue, {'S', 'K'});
  EXPECT_TRUE(blue.state().is(Restart::kKickoff, true));
  // Their kick ends it for us too.
  send(yellow, {' '});
  ball(yellow, Vec2{0.0, 0.0});
  ball(yellow, Vec2{-0.2, 0.0});
  EXPECT_EQ(yellow.state().run, RunState::kRunning);
}

TEST_F(GameStateTrackerTest, FreeKickIsReadyAtOnceAndEndsWithTheKick) {
  // The referee sends no ' ' after a free kick: S, f, then the kick.
  GameStateTracker blue(TeamColour::kBlue);
  send(blue, {'S', 'F'});
  EXPECT_EQ(blue.state().run, RunState::kRestartReady);
  EXPECT_TRUE(blue.state().is(Restart::kDirectFreeKick, true));
  ball(blue, Vec2{1.0, -0.5});
  ball(blue, Vec2{1.0, -0.46});
  EXPECT_TRUE(blue.state().is(Restart::kDirectFreeKick, true));
  ball(blue, Vec2{1.0, -0.4});
  EXPECT_EQ(blue.state().run, RunState::kRunning);

  send(blue, {'S', 'i'});
  EXPECT_TRUE(blue.state().is(Restart::kIndirectFreeKick, false));
  EXPECT_FALSE(blue.state().is(Restart::kDirectFreeKick, false));
}

TEST_F(GameStateTrackerTest, FreeKickNotTakenEndsWithTheForceStart) {
  GameStateTracker t(TeamColour::kYellow);
  send(t, {'S', 'f'});
  ball(t, Vec2{0.5, 0.5});
  ball(t, Vec2{0.5, 0.5});
  EXPECT_TRUE(t.state().is(Restart::kDirectFreeKick, true));
  send(t, {'s'});
  EXPECT_EQ(t.state().run, RunState::kRunning);
  EXPECT_EQ(t.state().restart, Restart::kNone);
}

TEST_F(GameStateTrackerTest, PenaltyWaitsForReadyThenTheKick) {
  GameStateTracker t(TeamColour::kYellow);
  send(t, {'S', 'P'});
  EXPECT_EQ(t.state().run, RunState::kRestartSetup);
  EXPECT_TRUE(t.state().is(Restart::kPenalty, false));
  ball(t, Vec2{-0.95, 0.0});
  ball(t, Vec2{-0.8, 0.0});  // moved during the setup (placed by hand): still setup
  EXPECT_EQ(t.state().run, RunState::kRestartSetup);
  send(t, {' '});
  ball(t, Vec2{-0.95, 0.0});
  EXPECT_EQ(t.state().run, RunState::kRestartReady);
  ball(t, Vec2{-1.2, 0.1});
  EXPECT_EQ(t.state().run, RunState::kRunning);
}

TEST_F(GameStateTrackerTest, GoalsCountForTheTeamNamed) {
  GameStateTracker yellow(TeamColour::kYellow);
  GameStateTracker blue(TeamColour::kBlue);
  for (GameStateTracker* t : {&yellow, &blue}) send(*t, {'s', 'g', 'S', 'K', 's', 'g', 's', 'G'});
  EXPECT_EQ(yellow.state().our_goals, 2);
  EXPECT_EQ(yellow.state().their_goals, 1);
  EXPECT_EQ(blue.state().our_goals, 1);
  EXPECT_EQ(blue.state().their_goals, 2);
  EXPECT_EQ(yellow.state().last_command, RefereeCommand::kGoalBlue);
  // Play stops at a goal.
  EXPECT_EQ(yellow.state().run, RunState::kStopped);
}

TEST_F(GameStateTrackerTest, HalvesAndHalfTime) {
  GameStateTracker t(TeamColour::kYellow);
  send(t, {'1', 'S', 'k', ' ', 's'});
  EXPECT_EQ(t.state().half, 1);
  send(t, {'h'});
  EXPECT_EQ(t.state().run, RunState::kHalted);
  EXPECT_TRUE(t.state().half_time);
  EXPECT_EQ(t.state().half, 1);
  send(t, {'2', 'S', 'K'});
  EXPECT_EQ(t.state().half, 2);
  EXPECT_FALSE(t.state().half_time);
  EXPECT_TRUE(t.state().is(Restart::kKickoff, false));
  send(t, {'H'});
  EXPECT_EQ(t.state().run, RunState::kHalted);
  EXPECT_FALSE(t.state().restart_pending());
}

TEST_F(GameStateTrackerTest, ForceStartRunsAtOnceEvenDuringASetup) {
  GameStateTracker t(TeamColour::kYellow);
  send(t, {'S', 'p'});
  EXPECT_TRUE(t.state().is(Restart::kPenalty, true));
  send(t, {'s'});
  EXPECT_EQ(t.state().run, RunState::kRunning);
  EXPECT_FALSE(t.state().restart_pending());
}

TEST_F(GameStateTrackerTest, CancelGoesBackToStopped) {
  GameStateTracker t(TeamColour::kYellow);
  send(t, {'S', 'k', ' '});
  EXPECT_EQ(t.state().run, RunState::kRestartReady);
  send(t, {'c'});
  EXPECT_EQ(t.state().run, RunState::kStopped);
  EXPECT_EQ(t.state().restart, Restart::kNone);
  EXPECT_FALSE(t.state().ready_ball_m.has_value());
  // A ball moving now ends nothing.
  ball(t, Vec2{0.0, 0.0});
  ball(t, Vec2{0.5, 0.0});
  EXPECT_EQ(t.state().run, RunState::kStopped);
}

TEST_F(GameStateTrackerTest, StopDropsARestartAndReadyWithoutOneRunsTheGame) {
  GameStateTracker t(TeamColour::kYellow);
  send(t, {'S', 'k', 'S'});
  EXPECT_EQ(t.state().run, RunState::kStopped);
  EXPECT_FALSE(t.state().restart_pending());
  send(t, {' '});
  EXPECT_EQ(t.state().run, RunState::kRunning);
}

TEST_F(GameStateTrackerTest, TimeoutHaltsUntilItEnds) {
  GameStateTracker t(TeamColour::kYellow);
  send(t, {'s', 'T'});
  EXPECT_TRUE(t.state().timeout);
  EXPECT_EQ(t.state().run, RunState::kHalted);
  send(t, {'z'});
  EXPECT_FALSE(t.state().timeout);
  EXPECT_EQ(t.state().run, RunState::kStopped);
  send(t, {'s', 'z'});  // 'z' outside a timeout changes nothing
  EXPECT_EQ(t.state().run, RunState::kRunning);
}

TEST_F(GameStateTrackerTest, CardsChangeNothingButTheLastCommand) {
  GameStateTracker t(TeamColour::kYellow);
  send(t, {'s'});
  const GameState before = t.state();
  send(t, {'Y'});
  GameState after = t.state();
  EXPECT_EQ(after.last_command, RefereeCommand::kYellowCardBlue);
  after.last_command = before.last_command;
  EXPECT_EQ(after, before);
}

TEST(GameStateNamesTest, EveryStateHasAName) {
  EXPECT_STREQ(to_string(RunState::kRestartReady), "restart_ready");
  EXPECT_STREQ(to_string(Restart::kIndirectFreeKick), "indirect_free_kick");
}

}  // namespace
}  // namespace stp::world

namespace stp::world {
namespace {

// What follows a stop (game_state.h): after a goal the kickoff of the team that conceded, at the
// first half's start a kickoff taken as theirs, at the second half's the other team's than the
// first's; a ball on a penalty mark announces that side's penalty. The expectation lasts only
// while stopped and gives way to the call itself.
class ExpectedRestartTest : public ::testing::Test {
 protected:
  void send(GameStateTracker& t, std::initializer_list<char> sequence) {
    for (char c : sequence) t.on_referee(*sim::wire::referee_command_from_char(c), Time{tick_++});
  }
  std::int64_t tick_ = 100;
};

TEST_F(ExpectedRestartTest, AfterTheirGoalOurKickoffIsPreparedDuringTheStop) {
  GameStateTracker t(TeamColour::kYellow);
  send(t, {'1', 'S', 'k', ' ', 's', 'G', 'S'});
  EXPECT_EQ(t.state().run, RunState::kStopped);
  EXPECT_TRUE(t.state().prepares(Restart::kKickoff, true));
  EXPECT_FALSE(t.state().prepares(Restart::kKickoff, false));
  EXPECT_TRUE(t.state().restart_coming());
  EXPECT_FALSE(t.state().restart_pending());
  send(t, {'k'});
  EXPECT_TRUE(t.state().prepares(Restart::kKickoff, true));
  EXPECT_EQ(t.state().expected, Restart::kNone);
  send(t, {' ', 's'});
  EXPECT_FALSE(t.state().restart_coming());
}

TEST_F(ExpectedRestartTest, HalvesExpectTheirKickoffFirstThenTheOtherTeams) {
  GameStateTracker t(TeamColour::kBlue);
  send(t, {'1', 'S'});
  EXPECT_TRUE(t.state().prepares(Restart::kKickoff, false));  // the coin toss is unknown
  send(t, {'K', ' ', 's', 'h', '2', 'S'});                    // blue kicked off the first half
  EXPECT_TRUE(t.state().prepares(Restart::kKickoff, false));
  GameStateTracker y(TeamColour::kYellow);
  send(y, {'1', 'S', 'K', ' ', 's', 'h', '2', 'S'});
  EXPECT_TRUE(y.state().prepares(Restart::kKickoff, true));
}

TEST_F(ExpectedRestartTest, ABallOnAPenaltyMarkAnnouncesThatSidesPenalty) {
  GameStateTracker t(TeamColour::kYellow, {}, 0.95);
  send(t, {'1', 'S', 'k', ' ', 's', 'S'});
  t.on_ball(Vec2{0.4, 0.3}, Time{tick_++});
  EXPECT_EQ(t.state().expected, Restart::kNone);
  t.on_ball(Vec2{0.955, -0.01}, Time{tick_++});
  EXPECT_TRUE(t.state().prepares(Restart::kPenalty, true));
  t.on_ball(Vec2{-0.95, 0.0}, Time{tick_++});
  EXPECT_TRUE(t.state().prepares(Restart::kPenalty, false));
  t.on_ball(Vec2{-0.6, 0.0}, Time{tick_++});  // taken off the mark: no longer known
  EXPECT_FALSE(t.state().restart_coming());
  // A free kick's ball, placed clear of the defense area, is no penalty's.
  t.on_ball(Vec2{0.9185, 0.0}, Time{tick_++});
  EXPECT_FALSE(t.state().restart_coming());
  t.on_ball(Vec2{0.95, 0.0}, Time{tick_++});
  send(t, {'c'});
  EXPECT_EQ(t.state().expected, Restart::kNone);
}

}  // namespace
}  // namespace stp::world
