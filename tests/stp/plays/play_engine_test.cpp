// Tests for the play engine (stp/plays/play_engine.cpp): selection among applicable plays,
// referee awards ending the running play with the right result, and the credit rules (minimum
// run time, the blame windows) applied to the adaptation weights.
#include "stp/plays/play_engine.h"

#include <gtest/gtest.h>

#include <cmath>

namespace stp::plays {
namespace {

Play parse(const char* text) {
  const PlayParse p = parse_play(text, "test.play");
  EXPECT_TRUE(p.play.has_value()) << (p.errors.empty() ? "" : p.errors[0].what());
  return p.play.value_or(Play{});
}

// Two plays: Right applies with the ball at x > 0, Left with x < 0; each ends aborted when the
// ball crosses to the other side.
Playbook book() {
  Playbook b;
  b.entries.push_back({1.0,
                       parse("PLAY Right\nAPPLICABLE ball_x_gt 0\nDONE aborted ball_x_lt -200\n"
                             "ROLE 1\n position {0 0} 0\n none\n"),
                       "r.play"});
  b.entries.push_back({1.0,
                       parse("PLAY Left\nAPPLICABLE ball_x_lt 0\nDONE aborted ball_x_gt 200\n"
                             "ROLE 1\n position {0 0} 0\n none\n"),
                       "l.play"});
  return b;
}

class PlayEngineTest : public ::testing::Test {
 protected:
  PlayEngineTest() : engine_(book(), config()) {
    world::OwnRobot r;
    r.id = 1;
    r.pos_m = {-0.5, 0.0};
    r.seen = true;
    belief_.own.push_back(r);
    belief_.ball.valid = true;
    belief_.ball.seen = true;
    belief_.game.run = world::RunState::kRunning;
  }
  static PlayEngineConfig config() {
    PlayEngineConfig c;
    c.adaptation.rule = RuleKind::kCmdragons;
    return c;
  }
  // Runs frames at 30 Hz for `seconds` with the ball at x.
  EngineFrame run(double seconds, double ball_x) {
    belief_.ball.pos_m = {ball_x, 0.3};
    EngineFrame last;
    const int frames = static_cast<int>(std::lround(seconds * 30));
    for (int i = 0; i < frames; ++i) {
      belief_.time = belief_.time + 8;  // 240 Hz ticks: 30 Hz frames
      predicates_.update(belief_);
      last = engine_.step(belief_, predicates_, robots_, rng_);
    }
    return last;
  }
  void goal_for_us() { ++belief_.game.our_goals; }

  world::Belief belief_;
  world::Predicates predicates_;
  PlayEngine engine_;
  std::vector<int> robots_ = {1};
  DecisionStreams rng_{sim::wire::RandomStream{5, "test/engine"}, 6};
};

TEST_F(PlayEngineTest, SelectsOnlyAnApplicablePlayAndRunsItsRoles) {
  const EngineFrame f = run(0.5, 0.6);
  ASSERT_EQ(engine_.history().size(), 1u);
  EXPECT_EQ(engine_.history()[0].name, "Right");
  EXPECT_DOUBLE_EQ(engine_.history()[0].probability, 1.0);  // the only applicable play
  ASSERT_EQ(f.tasks.size(), 1u);
  EXPECT_EQ(f.tasks[0].robot_id, 1);
  EXPECT_EQ(f.tasks[0].tactic_line, "position {0 0} 0");
}

TEST_F(PlayEngineTest, DoneEndsThePlayAbortedAndTheOtherStarts) {
  run(2.0, 0.6);
  run(0.5, -0.6);
  ASSERT_EQ(engine_.history().size(), 2u);
  EXPECT_EQ(engine_.history()[0].result, PlayResult::kAborted);
  EXPECT_EQ(engine_.history()[0].cause, PlayEndCause::kDone);
  EXPECT_TRUE(engine_.history()[0].credited);
  EXPECT_EQ(engine_.history()[1].name, "Left");
  EXPECT_NEAR(engine_.weights()[0], 0.75, 1e-12);  // cmdragons: x 3/4 on aborted
}

TEST_F(PlayEngineTest, AGoalForUsSucceedsTheRunningPlay) {
  run(1.5, 0.6);
  goal_for_us();
  run(0.1, 0.6);
  ASSERT_GE(engine_.history().size(), 1u);
  EXPECT_EQ(engine_.history()[0].result, PlayResult::kSucceeded);
  EXPECT_EQ(engine_.history()[0].cause, PlayEndCause::kGoalFor);
  EXPECT_NEAR(engine_.weights()[0], 4.0, 1e-12);
}

TEST_F(PlayEngineTest, APlayCutShortIsNotCreditedButThePreviousOneIs) {
  run(2.0, 0.6);   // Right runs 2 s
  run(0.5, -0.6);  // ...is aborted; Left starts and runs 0.5 s
  goal_for_us();   // 0.5 s after Right ended: Right gets the goal, Left is not credited
  run(0.1, -0.6);
  const auto& h = engine_.history();
  ASSERT_GE(h.size(), 2u);
  EXPECT_EQ(h[1].result, PlayResult::kSucceeded);
  EXPECT_FALSE(h[1].credited);
  EXPECT_EQ(h[0].late_result, PlayResult::kSucceeded);
  EXPECT_NEAR(engine_.weights()[0], 0.75 * 4.0, 1e-12);
  EXPECT_NEAR(engine_.weights()[1], 1.0, 1e-12);
}

TEST_F(PlayEngineTest, AFreeKickAgainstOutsideTheBlameWindowBlamesNobodyEarlier) {
  run(2.0, 0.6);
  run(0.5, -0.6);        // Left starts
  run(2.6 - 0.5, -0.6);  // Left has run 2.1 s: it is the one credited
  belief_.game.run = world::RunState::kRestartReady;
  belief_.game.restart = world::Restart::kDirectFreeKick;
  belief_.game.restart_ours = false;
  run(0.1, -0.6);
  const auto& h = engine_.history();
  EXPECT_EQ(h[1].result, PlayResult::kAborted);
  EXPECT_EQ(h[1].cause, PlayEndCause::kFreeKickAgainst);
  EXPECT_TRUE(h[1].credited);
  EXPECT_FALSE(h[0].late_result.has_value());
}

TEST_F(PlayEngineTest, HalfTimeEndsThePlayUncreditedAndNoPlayRunsUntilTheGameResumes) {
  run(3.0, 0.6);
  belief_.game.run = world::RunState::kHalted;
  belief_.game.half_time = true;
  const EngineFrame during = run(1.0, 0.6);
  const auto& h = engine_.history();
  ASSERT_EQ(h.size(), 1u);
  EXPECT_EQ(h[0].cause, PlayEndCause::kBreak);
  EXPECT_FALSE(h[0].credited);
  EXPECT_TRUE(during.tasks.empty());
  EXPECT_NEAR(engine_.weights()[0], 1.0, 1e-12);  // no result reached the rule
  belief_.game.run = world::RunState::kRunning;
  belief_.game.half_time = false;
  belief_.game.half = 2;
  run(0.5, 0.6);
  ASSERT_EQ(engine_.history().size(), 2u);
  EXPECT_FALSE(engine_.history()[1].end_s.has_value());
}

TEST_F(PlayEngineTest, UsageCountsSelections) {
  run(2.0, 0.6);
  run(2.0, -0.6);
  run(2.0, 0.6);
  const std::vector<PlayUsage> u = engine_.usage();
  ASSERT_EQ(u.size(), 2u);
  EXPECT_EQ(u[0].selections, 2);
  EXPECT_EQ(u[1].selections, 1);
  EXPECT_NEAR(u[0].selection_fraction, 2.0 / 3, 1e-12);
}

}  // namespace
}  // namespace stp::plays
