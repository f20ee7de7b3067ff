// The play predicates of Table 6 (stp/world/predicates.cpp): typical values, the dead band at
// each threshold (a ball oscillating 1 cm about the half-way line does not toggle
// ball_their_side), parameterised calls with their own state, the restart predicates through a
// restart, and offense/defense from present and past possession and the ball's position.
#include "stp/world/predicates.h"

#include <gtest/gtest.h>

#include "belief_builder.h"
#include "stp/world/game_state.h"

namespace stp::world {
namespace {

using sim::wire::RefereeCommand;
using sim::wire::TeamColour;
using sim::wire::Time;
using sim::wire::Vec2;
using test::BeliefBuilder;
using P = PredicateId;

GameState running() {
  GameState g;
  g.run = RunState::kRunning;
  return g;
}

// A fresh Predicates updated once with a ball at `ball` in open play.
Predicates with_ball_at(Vec2 ball) {
  Predicates p;
  BeliefBuilder s;
  s.ball(ball).game(running());
  p.update(s.at(0));
  return p;
}

TEST(PredicatesTest, BallSidesAndMidfieldAtTypicalValues) {
  Predicates p = with_ball_at({0.8, 0.2});
  EXPECT_TRUE(p.value(P::kBallTheirSide));
  EXPECT_FALSE(p.value(P::kBallOurSide));
  EXPECT_FALSE(p.value(P::kBallMidfield));  // midfield is |x| < 2.8 m / 6 = 0.467 m
  Predicates q = with_ball_at({-0.3, -1.0});
  EXPECT_FALSE(q.value(P::kBallTheirSide));
  EXPECT_TRUE(q.value(P::kBallOurSide));
  EXPECT_TRUE(q.value(P::kBallMidfield));
}

TEST(PredicatesTest, BallOscillatingAboutTheHalfWayLineByOneCentimetreDoesNotToggle) {
  Predicates p;
  BeliefBuilder s;
  s.ball({0.2, 0.0}).game(running());
  p.update(s.at(0));
  ASSERT_TRUE(p.value(P::kBallTheirSide));
  for (int f = 1; f <= 40; ++f) {
    s.ball_at({f % 2 == 0 ? 0.01 : -0.01, 0.0});
    p.update(s.at(f));
    EXPECT_TRUE(p.value(P::kBallTheirSide)) << "frame " << f;
    EXPECT_FALSE(p.value(P::kBallOurSide)) << "frame " << f;
  }
  // Really across (past the 5 cm band): both change, and the oscillation again changes nothing.
  s.ball_at({-0.06, 0.0});
  p.update(s.at(41));
  EXPECT_FALSE(p.value(P::kBallTheirSide));
  EXPECT_TRUE(p.value(P::kBallOurSide));
  for (int f = 42; f <= 60; ++f) {
    s.ball_at({f % 2 == 0 ? 0.01 : -0.01, 0.0});
    p.update(s.at(f));
    EXPECT_FALSE(p.value(P::kBallTheirSide)) << "frame " << f;
    EXPECT_TRUE(p.value(P::kBallOurSide)) << "frame " << f;
  }
}

TEST(PredicatesTest, AFirstValueInsideTheBandIsThePlainComparison) {
  EXPECT_TRUE(with_ball_at({0.02, 0.0}).value(P::kBallTheirSide));
  EXPECT_FALSE(with_ball_at({-0.02, 0.0}).value(P::kBallTheirSide));
  EXPECT_TRUE(with_ball_at({-0.02, 0.0}).value(P::kBallOurSide));
}

TEST(PredicatesTest, MidfieldHasADeadBandAtItsEdge) {
  Predicates p;
  BeliefBuilder s;
  s.ball({0.3, 0.0}).game(running());
  const auto at = [&](int f, double x) {
    s.ball_at({x, 0.0});
    p.update(s.at(f));
    return p.value(P::kBallMidfield);
  };
  EXPECT_TRUE(at(0, 0.3));
  EXPECT_TRUE(at(1, -0.50));  // 3.3 cm past the edge at 0.467 m: inside the band
  EXPECT_FALSE(at(2, -0.52));
  EXPECT_FALSE(at(3, 0.45));
  EXPECT_TRUE(at(4, 0.41));
}

TEST(PredicatesTest, CornersAreBesideTheDefenseAreas) {
  // Corners: |x| > 1.4 - 0.25 - 0.09 = 1.06 m and |y| > 0.5 m.
  EXPECT_TRUE(with_ball_at({1.2, 0.8}).value(P::kBallInTheirCorner));
  EXPECT_TRUE(with_ball_at({1.2, -0.8}).value(P::kBallInTheirCorner));
  EXPECT_FALSE(with_ball_at({1.2, -0.8}).value(P::kBallInOurCorner));
  EXPECT_TRUE(with_ball_at({-1.3, 1.0}).value(P::kBallInOurCorner));
  EXPECT_FALSE(with_ball_at({-1.3, 1.0}).value(P::kBallInTheirCorner));
  EXPECT_FALSE(with_ball_at({1.2, 0.2}).value(P::kBallInTheirCorner));  // in front of the goal
  EXPECT_FALSE(with_ball_at({0.9, 0.8}).value(P::kBallInTheirCorner));  // not deep enough
}

TEST(PredicatesTest, ACornerHasADeadBandOnBothEdges) {
  Predicates p;
  BeliefBuilder s;
  s.ball({1.2, 0.8}).game(running());
  p.update(s.at(0));
  ASSERT_TRUE(p.value(P::kBallInTheirCorner));
  s.ball_at({1.03, 0.47});  // 3 cm back across both edges
  p.update(s.at(1));
  EXPECT_TRUE(p.value(P::kBallInTheirCorner));
  s.ball_at({1.2, 0.44});  // 6 cm across the y edge
  p.update(s.at(2));
  EXPECT_FALSE(p.value(P::kBallInTheirCorner));
}

TEST(PredicatesTest, BallXGtHasItsOwnDeadBand) {
  Predicates p;
  BeliefBuilder s;
  s.ball({0.6, 0.0}).game(running());
  const PredicateCall gt{P::kBallXGt, 0.5};
  p.watch(gt);
  const auto at = [&](int f, double x) {
    s.ball_at({x, 0.0});
    p.update(s.at(f));
    return p.value(gt);
  };
  EXPECT_TRUE(at(0, 0.6));
  EXPECT_TRUE(at(1, 0.48));
  EXPECT_FALSE(at(2, 0.44));
  EXPECT_FALSE(at(3, 0.54));
  EXPECT_TRUE(at(4, 0.56));
}

TEST(PredicatesTest, BallXLtAndAbsYAtTypicalValues) {
  Predicates p = with_ball_at({-0.2, -0.7});
  EXPECT_TRUE(p.value({P::kBallXLt, 0.0}));
  EXPECT_FALSE(p.value({P::kBallXLt, -0.4}));
  EXPECT_TRUE(p.value({P::kBallAbsYGt, 0.5}));
  EXPECT_FALSE(p.value({P::kBallAbsYGt, 0.9}));
  EXPECT_FALSE(p.value({P::kBallAbsYLt, 0.5}));
  EXPECT_TRUE(p.value({P::kBallAbsYLt, 0.9}));
}

TEST(PredicatesTest, ParameterisedCallsWithDifferentArgsKeepTheirOwnState) {
  Predicates p;
  BeliefBuilder s;
  s.ball({0.6, 0.0}).game(running());
  p.watch({P::kBallXGt, 0.5});
  p.update(s.at(0));
  ASSERT_TRUE(p.value({P::kBallXGt, 0.5}));
  s.ball_at({0.47, 0.0});
  p.update(s.at(1));
  p.watch({P::kBallXGt, 0.48});  // registered now: they start from this frame
  p.watch({P::kBallXLt, 0.5});
  // Both thresholds are within 5 cm of the ball; each call remembers only its own past.
  EXPECT_TRUE(p.value({P::kBallXGt, 0.5}));    // was true at 0.6, now inside its band
  EXPECT_FALSE(p.value({P::kBallXGt, 0.48}));  // new: the plain comparison
  EXPECT_TRUE(p.value({P::kBallXLt, 0.5}));    // new, and a different predicate
  s.ball_at({0.51, 0.0});
  p.update(s.at(2));
  EXPECT_TRUE(p.value({P::kBallXGt, 0.5}));
  EXPECT_FALSE(p.value({P::kBallXGt, 0.48}));  // 3 cm past 0.48: still inside its band
  EXPECT_TRUE(p.value({P::kBallXLt, 0.5}));
}

TEST(PredicatesTest, ReadingAnUnregisteredCallIsThePlainComparisonAndChangesNothing) {
  const Predicates p = with_ball_at({0.52, 0.0});
  EXPECT_TRUE(p.value({P::kBallXGt, 0.5}));
  EXPECT_FALSE(p.value({P::kBallXLt, 0.5}));
  EXPECT_EQ(p.values().size(), 16u);  // no parameterised call is listed: none was registered
}

TEST(PredicatesTest, WatchedCallsStayCurrentWhenNotAsked) {
  Predicates p;
  BeliefBuilder s;
  s.ball({0.6, 0.0}).game(running());
  p.watch({P::kBallXGt, 0.5});
  p.update(s.at(0));
  s.ball_at({0.3, 0.0});
  p.update(s.at(1));  // nobody asks: the call still sees the ball go back
  s.ball_at({0.52, 0.0});
  p.update(s.at(2));
  EXPECT_FALSE(p.value({P::kBallXGt, 0.5}));
}

TEST(PredicatesTest, AnUnknownBallMakesEveryPositionPredicateFalse) {
  Predicates p;
  BeliefBuilder s;
  s.game(running());
  p.update(s.at(0));
  for (P id : {P::kBallTheirSide, P::kBallOurSide, P::kBallMidfield, P::kBallInOurCorner,
               P::kBallInTheirCorner}) {
    EXPECT_FALSE(p.value(id)) << predicate_spec(id).name;
  }
  EXPECT_FALSE(p.value({P::kBallXGt, -10.0}));
  EXPECT_FALSE(p.value({P::kBallXLt, 10.0}));
  EXPECT_FALSE(p.value({P::kBallAbsYLt, 10.0}));
  EXPECT_TRUE(p.value(P::kLooseBall));
}

TEST(PredicatesTest, OpponentsOnOurSideAreCountedWithADeadBand) {
  Predicates p;
  BeliefBuilder s;
  s.ball({0.0, 0.0}).game(running());
  s.opponent(1, {-0.5, 0.0}).opponent(2, {-0.2, 0.3}).opponent(3, {0.4, 0.0});
  p.update(s.at(0));
  EXPECT_TRUE(p.value({P::kNOpponentsOurSide, 0}));
  EXPECT_TRUE(p.value({P::kNOpponentsOurSide, 2}));
  EXPECT_FALSE(p.value({P::kNOpponentsOurSide, 3}));
  for (int f = 1; f <= 20; ++f) {  // opponent 3 wanders along the half-way line
    s.b.opponents[2].pos_m.x = f % 2 == 0 ? 0.01 : -0.01;
    p.update(s.at(f));
    EXPECT_FALSE(p.value({P::kNOpponentsOurSide, 3})) << "frame " << f;
  }
  s.b.opponents[2].pos_m.x = -0.1;
  p.update(s.at(21));
  EXPECT_TRUE(p.value({P::kNOpponentsOurSide, 3}));
}

TEST(PredicatesTest, PossessionPredicatesFollowTheOwner) {
  Predicates p;
  BeliefBuilder s;
  s.ball({0.1, 0.0}).own(1, {0.0, 0.0}).opponent(4, {1.0, 0.0}).game(running());
  for (int f = 0; f <= 3; ++f) p.update(s.at(f));
  EXPECT_TRUE(p.value(P::kOurBall));
  EXPECT_FALSE(p.value(P::kTheirBall));
  EXPECT_FALSE(p.value(P::kLooseBall));
  EXPECT_EQ(p.possession().our_robot, 1);
}

// Sends characters to `tracker`, then updates `p` with the tracker's state and `s`'s ball.
void step(Predicates& p, GameStateTracker& tracker, BeliefBuilder& s, int& frame,
          std::initializer_list<char> chars = {}) {
  const Time now{static_cast<std::int64_t>(frame) * test::kTicksPerFrame};
  for (char c : chars) tracker.on_referee(*sim::wire::referee_command_from_char(c), now);
  tracker.on_ball(s.b.ball.pos_m, now);
  s.game(tracker.state());
  p.update(s.at(frame));
  ++frame;
}

TEST(PredicatesTest, KickoffPredicatesRunFromTheCallThroughTheKick) {
  Predicates p;
  GameStateTracker tracker(TeamColour::kYellow);
  BeliefBuilder s;
  s.ball({0.0, 0.0});
  int frame = 0;
  step(p, tracker, s, frame, {'S'});
  EXPECT_FALSE(p.value(P::kOurKickoff));
  step(p, tracker, s, frame, {'k'});
  EXPECT_TRUE(p.value(P::kOurKickoff));
  EXPECT_FALSE(p.value(P::kTheirKickoff));
  EXPECT_FALSE(p.value(P::kOffense));  // restart plays only
  EXPECT_FALSE(p.value(P::kDefense));
  step(p, tracker, s, frame, {' '});
  step(p, tracker, s, frame);
  EXPECT_TRUE(p.value(P::kOurKickoff));
  s.ball_at({-0.1, 0.0});  // kicked (backwards, to a team-mate in our half)
  step(p, tracker, s, frame);
  EXPECT_FALSE(p.value(P::kOurKickoff));
  // The kicker's side attacks at once, though the loose ball lies in our half.
  EXPECT_TRUE(p.value(P::kOffense));
  EXPECT_FALSE(p.value(P::kDefense));
}

TEST(PredicatesTest, FreeKickAndPenaltyPredicatesNameTheTakingSide) {
  Predicates p;
  GameStateTracker tracker(TeamColour::kYellow);
  BeliefBuilder s;
  s.ball({0.5, 0.5});
  int frame = 0;
  step(p, tracker, s, frame, {'S', 'F'});
  EXPECT_TRUE(p.value(P::kTheirFreekick));
  EXPECT_FALSE(p.value(P::kOurFreekick));
  step(p, tracker, s, frame, {'S', 'i'});  // indirect counts as a free kick
  EXPECT_TRUE(p.value(P::kOurFreekick));
  EXPECT_FALSE(p.value(P::kTheirFreekick));
  step(p, tracker, s, frame, {'S', 'p'});
  EXPECT_TRUE(p.value(P::kOurPenalty));
  EXPECT_FALSE(p.value(P::kOurFreekick));
  step(p, tracker, s, frame, {'S', 'P', ' '});
  EXPECT_TRUE(p.value(P::kTheirPenalty));
  EXPECT_FALSE(p.value(P::kOurPenalty));
  s.ball_at({0.5, 0.3});
  step(p, tracker, s, frame);  // the ball at ready
  step(p, tracker, s, frame);  // 0.2 m away: taken
  EXPECT_FALSE(p.value(P::kTheirPenalty));
}

TEST(PredicatesTest, OurBallIsOffenseAfterTheHoldTime) {
  Predicates p;
  BeliefBuilder s;
  // Our robot reaches a ball in our half; the first answer (a loose ball in our half) is defense.
  s.ball({-0.5, 0.0}).own(1, {-0.6, 0.0}).opponent(4, {0.5, 0.0}).game(running());
  p.update(s.at(0));
  EXPECT_TRUE(p.value(P::kDefense));
  EXPECT_FALSE(p.value(P::kOffense));
  // Ours from frame 3 (possession's hold); offense 0.2 s (6 frames) later, at frame 9.
  for (int f = 1; f <= 8; ++f) {
    p.update(s.at(f));
    EXPECT_TRUE(p.value(P::kDefense)) << "frame " << f;
  }
  p.update(s.at(9));
  EXPECT_TRUE(p.value(P::kOffense));
  EXPECT_FALSE(p.value(P::kDefense));
}

TEST(PredicatesTest, ALooseBallBelongsToWhoHadItLastUntilTheMemoryFades) {
  Predicates p;
  BeliefBuilder s;
  s.ball({-0.5, 0.0}).own(1, {-0.6, 0.0}).opponent(4, {0.5, 0.8}).game(running());
  for (int f = 0; f <= 9; ++f) p.update(s.at(f));
  ASSERT_TRUE(p.value(P::kOffense));
  // Our robot leaves the ball in our half; nobody is near it.
  s.b.own[0].pos_m = {-1.2, 0.0};
  int f = 10;
  for (; f <= 30; ++f) {
    p.update(s.at(f));
    EXPECT_TRUE(p.value(P::kOffense)) << "frame " << f;
  }
  EXPECT_TRUE(p.value(P::kLooseBall));
  // Ours last at frame 12 (loose after the hold, at 13); the memory of 1 s lasts to frame 42,
  // then the position (our half) says defense, taken after 0.2 s: at frame 49.
  for (; f <= 48; ++f) {
    p.update(s.at(f));
    EXPECT_TRUE(p.value(P::kOffense)) << "frame " << f;
  }
  p.update(s.at(49));
  EXPECT_TRUE(p.value(P::kDefense));
  EXPECT_FALSE(p.value(P::kOffense));
  EXPECT_NEAR(p.possession().since_ours_s, (49 - 12) * 8 / 240.0, 1e-12);
}

TEST(PredicatesTest, ALooseBallNobodyHadGoesByItsPosition) {
  EXPECT_TRUE(with_ball_at({0.5, 0.0}).value(P::kOffense));
  EXPECT_FALSE(with_ball_at({0.5, 0.0}).value(P::kDefense));
  EXPECT_TRUE(with_ball_at({-0.5, 0.0}).value(P::kDefense));
}

TEST(PredicatesTest, TheirBallIsDefenseAndAStopKeepsTheAnswer) {
  Predicates p;
  BeliefBuilder s;
  s.ball({0.5, 0.0}).opponent(4, {0.6, 0.0}).game(running());
  p.update(s.at(0));
  ASSERT_TRUE(p.value(P::kOffense));  // loose, their half
  for (int f = 1; f <= 9; ++f) p.update(s.at(f));
  EXPECT_TRUE(p.value(P::kTheirBall));
  EXPECT_TRUE(p.value(P::kDefense));
  // Stopped: the referee moves the ball to our robot in their half; the answer waits for play.
  GameState stopped;
  stopped.run = RunState::kStopped;
  s.game(stopped).own(2, {0.9, 0.0}).ball_at({1.0, 0.0});
  s.b.opponents[0].pos_m = {-1.0, 0.0};
  for (int f = 10; f <= 40; ++f) p.update(s.at(f));
  EXPECT_TRUE(p.value(P::kOurBall));
  EXPECT_TRUE(p.value(P::kDefense));
}

TEST(PredicatesTest, ValuesListEveryParameterlessPredicateThenTheCallsSeen) {
  Predicates p = with_ball_at({0.8, 0.0});
  p.watch({P::kBallXGt, 0.5});
  p.watch({P::kNOpponentsOurSide, 2});
  const std::vector<PredicateValue> v = p.values();
  ASSERT_EQ(v.size(), 16u + 2u);
  EXPECT_EQ(v[0], (PredicateValue{"offense", true}));
  EXPECT_EQ(v[5], (PredicateValue{"ball_their_side", true}));
  EXPECT_EQ(v[15], (PredicateValue{"their_penalty", false}));
  EXPECT_EQ(v[16], (PredicateValue{"nopponents_our_side 2", false}));
  EXPECT_EQ(v[17], (PredicateValue{"ball_x_gt 0.5", true}));
}

}  // namespace
}  // namespace stp::world
