// The automatic referee driven directly with hand-built ground truth, one update per tick, the
// way sim::World drives it (placements applied at once, commands recorded with their tick).
// The World-level tests (physics, latency) are in referee_world_test.cpp.
#include "sim/referee.h"

#include "sim/ball.h"

#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace sim {
namespace {

using wire::RefereeCommand;
using wire::TeamColour;
using wire::Time;
using wire::Vec2;

constexpr int kHz = 240;

// A referee and a fake world: a ball that only the referee moves, robots and touches that the
// test sets, and the log of every command issued with its tick.
struct Harness {
  explicit Harness(RefereeConfig c = {})
      : config(c), referee(c, field, wire::TickRate{kHz}, BallConfig{}.radius_m) {}

  RefereeConfig config;
  wire::FieldGeometry field;
  Referee referee;
  Time now{0};
  Vec2 ball;
  std::vector<RobotTruth> robots;
  std::vector<BallTouch> touches;  // cleared after each tick
  std::vector<std::pair<Time, RefereeCommand>> issued;
  int placements = 0;

  void take(const RefereeOutput& out) {
    for (RefereeCommand c : out.commands) issued.emplace_back(now, c);
    if (out.place_ball_m) {
      ball = *out.place_ball_m;
      ++placements;
    }
  }
  void start_match() { take(referee.start_match(now)); }
  void start_running() { referee.start_running(now); }
  void inject(RefereeCommand c) { take(referee.inject(c, now)); }

  void step() {
    now = now + 1;
    WorldTruth t;
    t.now = now;
    t.ball.pos_m = ball;
    t.robots = robots;
    t.touches = touches;
    touches.clear();
    take(referee.update(t));
  }
  void run_ticks(std::int64_t n) {
    for (std::int64_t i = 0; i < n; ++i) step();
  }
  void run_for(double seconds) { run_ticks(static_cast<std::int64_t>(seconds * kHz + 0.5)); }
  // Steps until `done` holds (checked after each tick) or `max_s` passes; true if it held.
  bool run_until(const std::function<bool()>& done, double max_s) {
    for (std::int64_t i = 0; i < static_cast<std::int64_t>(max_s * kHz); ++i) {
      step();
      if (done()) return true;
    }
    return false;
  }
  bool run_until_command(RefereeCommand c, double max_s) {
    const std::size_t seen = issued.size();
    return run_until(
        [&] {
          for (std::size_t i = seen; i < issued.size(); ++i) {
            if (issued[i].second == c) return true;
          }
          return false;
        },
        max_s);
  }

  std::string chars() const {
    std::string s;
    for (const auto& [t, c] : issued) s += wire::to_char(c);
    return s;
  }
  Time tick_of(RefereeCommand c, std::size_t nth = 0) const {
    for (const auto& [t, cmd] : issued) {
      if (cmd == c && nth-- == 0) return t;
    }
    return Time{-1};
  }
  const RefereeEvent* event(const std::string& kind) const {
    for (const RefereeEvent& e : referee.events()) {
      if (e.kind == kind) return &e;
    }
    return nullptr;
  }

  RobotTruth& add_robot(TeamColour team, int id, Vec2 pos) {
    RobotTruth r;
    r.team = team;
    r.id = id;
    r.pos_m = pos;
    robots.push_back(r);
    return robots.back();
  }
  RobotTruth& robot(TeamColour team, int id) {
    for (RobotTruth& r : robots) {
      if (r.team == team && r.id == id) return r;
    }
    return robots.front();
  }
};

// ---------------------------------------------------------------------------------------
// Kickoff procedure and goals.

TEST(RefereeTest, StartMatchRunsFirstHalfKickoffProcedure) {
  Harness h;
  h.ball = {0.7, -0.4};
  h.start_match();
  EXPECT_EQ(h.chars(), "1S");
  EXPECT_EQ(h.ball, (Vec2{0.0, 0.0}));  // the referee put the ball on the centre spot
  EXPECT_EQ(h.referee.phase(), GamePhase::kStopped);
  EXPECT_EQ(h.referee.half(), 1);

  h.run_for(1.5);
  EXPECT_EQ(h.chars(), "1Sk ");  // yellow wins the default coin toss; no robots: placed at once
  EXPECT_EQ(h.tick_of(RefereeCommand::kKickoffYellow), Time{240});  // restart_delay_s = 1
  EXPECT_EQ(h.tick_of(RefereeCommand::kReady), Time{241});
  EXPECT_EQ(h.referee.phase(), GamePhase::kRestartReady);

  h.ball = {0.06, 0.0};  // kicked off
  h.step();
  EXPECT_EQ(h.referee.phase(), GamePhase::kRunning);
  EXPECT_EQ(h.chars(), "1Sk ");
}

TEST(RefereeTest, GoalScoresAndStartsKickoffForTeamThatConceded) {
  Harness h;
  h.start_running();
  h.touches = {{TeamColour::kYellow, 3}};
  h.step();
  h.ball = {1.45, 0.1};  // wholly past the +x goal line (blue defends +x in the first half)
  h.step();
  const Time goal_tick = h.now;
  EXPECT_EQ(h.chars(), "gS");
  EXPECT_EQ(h.referee.score(), (Score{1, 0}));
  EXPECT_EQ(h.ball, (Vec2{0.0, 0.0}));
  ASSERT_NE(h.event("goal"), nullptr);
  EXPECT_EQ(h.event("goal")->team, TeamColour::kYellow);
  EXPECT_EQ(h.event("goal")->time, goal_tick);
  EXPECT_NE(h.event("goal")->detail.find("yellow/3"), std::string::npos);

  ASSERT_TRUE(h.run_until_command(RefereeCommand::kReady, 3.0));
  EXPECT_EQ(h.chars(), "gSK ");
  EXPECT_EQ(h.tick_of(RefereeCommand::kKickoffBlue), goal_tick + 240);
  EXPECT_EQ(h.referee.phase(), GamePhase::kRestartReady);
  EXPECT_EQ(h.referee.last_command(), RefereeCommand::kReady);
}

TEST(RefereeTest, BallOnTheLineOrOutsideThePostsIsNoGoal) {
  Harness h;
  h.start_running();
  h.ball = {1.42, 0.0};  // the edge is past the line, not the whole ball (1.4 + 0.0215)
  h.run_ticks(10);
  h.ball = {-1.45, 0.36};  // past the line but outside the posts
  h.run_ticks(10);
  EXPECT_EQ(h.chars(), "");
  EXPECT_EQ(h.referee.score(), (Score{0, 0}));
  h.ball = {-1.422, 0.0};
  h.step();
  EXPECT_EQ(h.chars(), "GS");  // -x is yellow's goal: blue scores
}

TEST(RefereeTest, OwnGoalCountsForTheOtherTeam) {
  Harness h;
  h.start_running();
  h.touches = {{TeamColour::kYellow, 1}};
  h.ball = {-1.0, 0.0};  // outside yellow's defense area: no foul
  h.step();
  h.ball = {-1.5, 0.0};
  h.step();
  EXPECT_EQ(h.referee.score(), (Score{0, 1}));
  EXPECT_EQ(h.chars(), "GS");
  ASSERT_NE(h.event("goal"), nullptr);
  EXPECT_NE(h.event("goal")->detail.find("own goal"), std::string::npos);
  ASSERT_TRUE(h.run_until_command(RefereeCommand::kKickoffYellow, 2.0));
}

TEST(RefereeTest, NoGoalWhileStoppedOrHalted) {
  Harness h;
  h.start_running();
  h.inject(RefereeCommand::kStop);
  h.ball = {1.5, 0.0};
  h.run_ticks(20);
  h.inject(RefereeCommand::kHalt);
  h.run_ticks(20);
  EXPECT_EQ(h.chars(), "SH");
  EXPECT_EQ(h.referee.score(), (Score{0, 0}));
}

TEST(RefereeTest, KickoffReadyWaitsUntilRobotsArePlaced) {
  Harness h;
  h.add_robot(TeamColour::kYellow, 0, {-1.3, 0.0});
  h.add_robot(TeamColour::kYellow, 1, {-0.12, 0.0});  // the kicker may stand in the circle
  h.add_robot(TeamColour::kBlue, 0, {1.3, 0.0});
  h.add_robot(TeamColour::kBlue, 1, {0.2, 0.1});  // a defender inside the centre circle
  h.start_match();
  ASSERT_TRUE(h.run_until_command(RefereeCommand::kKickoffYellow, 1.5));
  h.run_for(1.0);
  EXPECT_EQ(h.referee.phase(), GamePhase::kKickoff);
  h.robot(TeamColour::kBlue, 1).pos_m = {0.3, 0.1};  // out of the circle, but still moving
  h.robot(TeamColour::kBlue, 1).vel_mps = {0.3, 0.0};
  h.run_for(0.5);
  EXPECT_EQ(h.referee.phase(), GamePhase::kKickoff);
  h.robot(TeamColour::kYellow, 0).pos_m = {0.1, 0.5};  // a yellow robot in blue's half
  h.robot(TeamColour::kBlue, 1).vel_mps = {0.0, 0.0};
  h.run_for(0.5);
  EXPECT_EQ(h.referee.phase(), GamePhase::kKickoff);
  h.robot(TeamColour::kYellow, 0).pos_m = {-0.1, 0.5};
  h.step();
  EXPECT_EQ(h.referee.phase(), GamePhase::kRestartReady);
  EXPECT_EQ(h.tick_of(RefereeCommand::kReady), h.now);
  ASSERT_NE(h.event("ready"), nullptr);
  EXPECT_EQ(h.event("ready")->detail, "robots placed");
}

TEST(RefereeTest, KickoffReadyAfterTimeoutWhenRobotsNeverPlace) {
  Harness h;
  h.add_robot(TeamColour::kBlue, 2, {-0.5, 0.0});  // stays in yellow's half
  h.start_match();
  ASSERT_TRUE(h.run_until_command(RefereeCommand::kReady, 5.0));
  EXPECT_EQ(h.tick_of(RefereeCommand::kReady) - h.tick_of(RefereeCommand::kKickoffYellow),
            720);  // ready_timeout_s = 3
}

TEST(RefereeTest, RestartTimeoutForcesStart) {
  Harness h;
  h.start_match();
  ASSERT_TRUE(h.run_until_command(RefereeCommand::kReady, 2.0));
  const Time ready = h.now;
  h.ball = {0.04, 0.0};  // nudged, but less than ball_in_play_distance_m
  ASSERT_TRUE(h.run_until_command(RefereeCommand::kForceStart, 11.0));
  EXPECT_EQ(h.now - ready, 2400);  // restart_timeout_s = 10
  EXPECT_EQ(h.referee.phase(), GamePhase::kRunning);
  EXPECT_EQ(h.chars(), "1Sk s");
  ASSERT_NE(h.event("force_start"), nullptr);
}

TEST(RefereeTest, ReadyBallPutBackOnItsSpotIfPushedDuringPreparation) {
  Harness h;
  h.start_match();
  ASSERT_TRUE(h.run_until_command(RefereeCommand::kKickoffYellow, 1.5));
  h.ball = {0.2, 0.1};  // a robot pushed it while the teams were placing
  const int before = h.placements;
  h.step();
  EXPECT_EQ(h.chars(), "1Sk ");
  EXPECT_EQ(h.placements, before + 1);
  EXPECT_EQ(h.ball, (Vec2{0.0, 0.0}));
  h.run_ticks(5);
  EXPECT_EQ(h.referee.phase(), GamePhase::kRestartReady);  // the replacement is not a kick
}

// ---------------------------------------------------------------------------------------
// Stuck ball.

TEST(RefereeTest, StuckBallAtWallGivesFreeKickToTeamThatDidNotTouchItLast) {
  Harness h;
  h.start_running();
  h.ball = {0.3, 1.12};  // against the +y side wall
  h.touches = {{TeamColour::kBlue, 2}};
  h.step();
  const Time first = h.now;
  ASSERT_TRUE(h.run_until_command(RefereeCommand::kStop, 4.0));
  EXPECT_EQ(h.now - first, 720);  // stuck_time_s = 3
  // Edge placement_wall_margin_m from the wall: y = 1.15 - 0.1 - 0.0215.
  EXPECT_DOUBLE_EQ(h.ball.x, 0.3);
  EXPECT_NEAR(h.ball.y, 1.0285, 1e-12);
  EXPECT_EQ(h.referee.last_touch(), TeamColour::kBlue);
  const RefereeEvent* e = h.event("free_kick");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->team, TeamColour::kYellow);
  EXPECT_NE(e->detail.find("blue/2"), std::string::npos);

  ASSERT_TRUE(h.run_until_command(RefereeCommand::kDirectFreeYellow, 1.5));
  EXPECT_EQ(h.tick_of(RefereeCommand::kDirectFreeYellow) - h.tick_of(RefereeCommand::kStop), 240);
  EXPECT_EQ(h.chars(), "Sf");
  EXPECT_EQ(h.referee.phase(), GamePhase::kRestartReady);
  h.ball = {0.3, 0.95};  // taken
  h.step();
  EXPECT_EQ(h.referee.phase(), GamePhase::kRunning);
}

TEST(RefereeTest, UntouchedStuckBallGoesToTeamDefendingThatHalf) {
  Harness h;
  h.start_running();
  h.ball = {-0.5, -1.13};  // yellow's half in the first half
  ASSERT_TRUE(h.run_until_command(RefereeCommand::kDirectFreeYellow, 5.0));
  EXPECT_EQ(h.chars(), "Sf");
  EXPECT_FALSE(h.referee.last_touch().has_value());
}

TEST(RefereeTest, BallRestingInOpenFieldIsNotStuck) {
  Harness h;
  h.start_running();
  h.ball = {0.2, 0.3};
  h.add_robot(TeamColour::kYellow, 1, {0.05, 0.3});  // one robot near is not a crowd
  h.run_for(10.0);
  EXPECT_EQ(h.chars(), "");
  EXPECT_EQ(h.referee.phase(), GamePhase::kRunning);
}

TEST(RefereeTest, MovingBallNearWallIsNotStuck) {
  Harness h;
  h.start_running();
  for (int i = 0; i < 10 * kHz; ++i) {
    h.ball = {-1.0 + 0.0002 * i, 1.1};  // 5 cm/s along the wall
    h.step();
  }
  EXPECT_EQ(h.chars(), "");
}

TEST(RefereeTest, BallPinnedBetweenRobotsIsStuck) {
  Harness h;
  h.start_running();
  h.ball = {0.0, 0.5};
  h.add_robot(TeamColour::kYellow, 1, {-0.115, 0.5});
  h.add_robot(TeamColour::kBlue, 3, {0.115, 0.5});
  h.touches = {{TeamColour::kYellow, 1}};
  h.step();
  for (int i = 0; i < 4 * kHz && h.chars().empty(); ++i) {
    h.touches = {{TeamColour::kYellow, 1}, {TeamColour::kBlue, 3}};  // a contest
    h.step();
  }
  EXPECT_EQ(h.chars(), "S");
  EXPECT_EQ(h.referee.last_touch(), TeamColour::kYellow);  // the contest did not change it
  EXPECT_EQ(h.ball, (Vec2{0.0, 0.5}));                     // clear of walls already
  ASSERT_TRUE(h.run_until_command(RefereeCommand::kDirectFreeBlue, 1.5));
}

TEST(RefereeTest, StuckBallInCornerIsPlacedClearOfWallsAndDefenseArea) {
  Harness h;
  h.start_running();
  h.ball = {1.38, 0.4};  // at the +x end wall beside the goal, inside blue's defense area
  ASSERT_TRUE(h.run_until_command(RefereeCommand::kStop, 4.0));
  // x clamped to 1.4 - 0.1215; then out by the side, the shorter way, its edge a robot's
  // diameter and a margin clear of the line: y = 0.5 + 0.01 + 0.0215 + 0.2.
  EXPECT_NEAR(h.ball.x, 1.2785, 1e-12);
  EXPECT_NEAR(h.ball.y, 0.7315, 1e-12);
  // Its distance to the area's side line, less the ball's radius and the line: the margin.
  EXPECT_NEAR(h.ball.y - 0.5 - 0.0215 - h.field.line_width_m,
              RefereeConfig{}.placement_defense_margin_m, 1e-12);
  EXPECT_FALSE(h.field.in_defense_area(h.ball, 1));
  EXPECT_FALSE(h.field.in_defense_area(h.ball, -1));
  ASSERT_TRUE(h.run_until_command(RefereeCommand::kDirectFreeBlue, 1.5));  // untouched, +x half
}

TEST(RefereeTest, StuckBallInGoalMouthIsPlacedInFrontOfTheDefenseArea) {
  Harness h;
  h.start_running();
  h.ball = {-1.41, 0.0};  // straddling the goal line, not a goal
  ASSERT_TRUE(h.run_until_command(RefereeCommand::kStop, 4.0));
  EXPECT_NEAR(h.ball.x, -(1.4 - 0.25 - 0.0215 - 0.01 - 0.2), 1e-12);
  EXPECT_DOUBLE_EQ(h.ball.y, 0.0);
}

// ---------------------------------------------------------------------------------------
// Defense-area foul.

TEST(RefereeTest, DefenderTouchInOwnDefenseAreaGivesPenalty) {
  Harness h;
  h.start_running();
  h.ball = {1.25, 0.1};  // blue's defense area in the first half
  h.touches = {{TeamColour::kBlue, 2}};
  h.step();
  EXPECT_EQ(h.chars(), "S");
  EXPECT_EQ(h.ball, (Vec2{0.95, 0.0}));  // the penalty mark, 0.45 m from the +x goal line
  const RefereeEvent* e = h.event("penalty");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->team, TeamColour::kYellow);
  EXPECT_NE(e->detail.find("blue/2"), std::string::npos);

  ASSERT_TRUE(h.run_until_command(RefereeCommand::kPenaltyYellow, 1.5));
  EXPECT_EQ(h.tick_of(RefereeCommand::kPenaltyYellow) - h.tick_of(RefereeCommand::kStop), 240);
  EXPECT_EQ(h.referee.phase(), GamePhase::kPenalty);
  h.step();
  EXPECT_EQ(h.chars(), "Sp ");
  EXPECT_EQ(h.referee.phase(), GamePhase::kRestartReady);
  h.ball = {1.2, 0.0};  // shot
  h.step();
  EXPECT_EQ(h.referee.phase(), GamePhase::kRunning);
}

TEST(RefereeTest, GoalieOrAttackerTouchInDefenseAreaIsNoFoul) {
  RefereeConfig c;
  c.goalie_id_blue = 4;
  Harness h(c);
  h.start_running();
  h.ball = {1.25, 0.1};
  h.touches = {{TeamColour::kBlue, 4}};  // blue's declared goalie
  h.step();
  h.touches = {{TeamColour::kYellow, 2}};  // an attacker in blue's area
  h.step();
  h.ball = {-1.25, 0.1};
  h.touches = {{TeamColour::kBlue, 2}};  // a blue robot in yellow's area
  h.step();
  EXPECT_EQ(h.chars(), "");
  EXPECT_EQ(h.referee.phase(), GamePhase::kRunning);
  h.ball = {1.25, 0.1};
  h.touches = {{TeamColour::kBlue, 0}};  // id 0 is not blue's goalie in this match
  h.step();
  EXPECT_EQ(h.chars(), "S");
}

TEST(RefereeTest, PenaltyReadyWaitsForOtherRobotsBehindTheMark) {
  Harness h;
  h.add_robot(TeamColour::kYellow, 1, {0.85, 0.0});  // the kicker, nearest the mark
  h.add_robot(TeamColour::kYellow, 2, {0.6, 0.5});   // less than 0.4 m behind the mark
  h.add_robot(TeamColour::kBlue, 0, {1.33, 0.0});    // the goalie on its line
  h.add_robot(TeamColour::kBlue, 2, {0.4, -0.5});
  h.start_running();
  h.inject(RefereeCommand::kPenaltyYellow);
  EXPECT_EQ(h.ball, (Vec2{0.95, 0.0}));
  EXPECT_EQ(h.referee.phase(), GamePhase::kPenalty);
  h.run_for(1.0);
  EXPECT_EQ(h.referee.phase(), GamePhase::kPenalty);
  h.robot(TeamColour::kYellow, 2).pos_m = {0.5, 0.5};
  h.step();
  EXPECT_EQ(h.referee.phase(), GamePhase::kRestartReady);
  EXPECT_EQ(h.chars(), "p ");
}

// ---------------------------------------------------------------------------------------
// Time.

RefereeConfig short_halves() {
  RefereeConfig c;
  c.half_duration_s = 2.0;
  c.half_time_break_s = 1.0;
  return c;
}

TEST(RefereeTest, HalfTimeSwitchesSidesAndOtherTeamKicksOffSecondHalf) {
  Harness h(short_halves());
  EXPECT_EQ(h.referee.defended_goal_sign(TeamColour::kYellow), -1);
  h.start_match();
  ASSERT_TRUE(h.run_until_command(RefereeCommand::kHalfTime, 3.0));
  EXPECT_EQ(h.now, Time{480});  // the clock ran from '1'
  EXPECT_EQ(h.referee.phase(), GamePhase::kHalfTime);
  EXPECT_DOUBLE_EQ(h.referee.half_elapsed_s(), 2.0);
  h.run_for(0.5);
  EXPECT_DOUBLE_EQ(h.referee.half_elapsed_s(), 2.0);  // stopped during the break

  ASSERT_TRUE(h.run_until_command(RefereeCommand::kSecondHalf, 1.0));
  EXPECT_EQ(h.now, Time{720});
  EXPECT_EQ(h.referee.half(), 2);
  EXPECT_FALSE(h.referee.yellow_defends_negative_x());
  EXPECT_EQ(h.referee.defended_goal_sign(TeamColour::kYellow), 1);
  EXPECT_EQ(h.referee.defended_goal_sign(TeamColour::kBlue), -1);
  ASSERT_TRUE(h.run_until_command(RefereeCommand::kReady, 1.5));
  EXPECT_EQ(h.chars(), "1Sk h2SK ");  // blue kicks off the second half

  h.ball = {1.45, 0.0};  // now yellow's goal
  h.step();
  EXPECT_EQ(h.referee.score(), (Score{0, 1}));
}

TEST(RefereeTest, MatchEndsAfterSecondHalfAndNothingMoreHappens) {
  Harness h(short_halves());
  h.start_match();
  ASSERT_TRUE(h.run_until_command(RefereeCommand::kHalt, 6.0));
  EXPECT_EQ(h.now, Time{480 + 240 + 480});
  EXPECT_EQ(h.referee.phase(), GamePhase::kEnded);
  ASSERT_NE(h.event("end"), nullptr);
  const std::string before = h.chars();
  EXPECT_EQ(before.back(), 'H');
  h.ball = {1.5, 0.0};
  h.run_for(5.0);
  h.inject(RefereeCommand::kForceStart);
  h.run_for(1.0);
  EXPECT_EQ(h.chars(), before + "s");  // delivered, but changes nothing
  EXPECT_EQ(h.referee.phase(), GamePhase::kEnded);
  EXPECT_EQ(h.referee.score(), (Score{0, 0}));
}

TEST(RefereeTest, ScenarioClockRunsFromStartRunning) {
  Harness h(short_halves());
  h.start_running();
  ASSERT_TRUE(h.run_until_command(RefereeCommand::kHalfTime, 3.0));
  EXPECT_EQ(h.now, Time{480});
  ASSERT_TRUE(h.run_until_command(RefereeCommand::kKickoffBlue, 3.0));  // yellow had the toss
}

TEST(RefereeTest, ClockStopsWhileHaltedAndInTimeout) {
  Harness h;
  h.start_running();
  h.run_for(1.0);
  h.inject(RefereeCommand::kHalt);
  h.run_for(5.0);
  EXPECT_DOUBLE_EQ(h.referee.half_elapsed_s(), 1.0);
  h.inject(RefereeCommand::kForceStart);
  h.run_for(0.5);
  h.inject(RefereeCommand::kTimeoutBlue);
  h.run_for(2.0);
  EXPECT_EQ(h.referee.phase(), GamePhase::kTimeout);
  h.inject(RefereeCommand::kTimeoutEnd);
  EXPECT_EQ(h.referee.phase(), GamePhase::kStopped);
  h.run_for(0.5);
  EXPECT_DOUBLE_EQ(h.referee.half_elapsed_s(), 2.0);
  EXPECT_EQ(h.chars(), "HsTz");
}

// ---------------------------------------------------------------------------------------
// Operator commands and the last touch.

TEST(RefereeTest, OperatorCommandsDriveThePhaseAndAreDelivered) {
  Harness h;
  h.ball = {0.5, 0.5};
  h.start_running();
  h.inject(RefereeCommand::kKickoffBlue);
  EXPECT_EQ(h.referee.phase(), GamePhase::kKickoff);
  EXPECT_EQ(h.ball, (Vec2{0.0, 0.0}));
  h.inject(RefereeCommand::kReady);
  EXPECT_EQ(h.referee.phase(), GamePhase::kRestartReady);
  h.inject(RefereeCommand::kStop);
  EXPECT_EQ(h.referee.phase(), GamePhase::kStopped);
  h.run_for(3.0);
  EXPECT_EQ(h.referee.phase(), GamePhase::kStopped);  // nothing pending: waits for the operator
  h.inject(RefereeCommand::kIndirectFreeYellow);
  EXPECT_EQ(h.referee.phase(), GamePhase::kRestartReady);
  h.step();
  h.ball = {0.0, 0.1};
  h.step();
  EXPECT_EQ(h.referee.phase(), GamePhase::kRunning);
  h.inject(RefereeCommand::kGoalBlue);
  h.inject(RefereeCommand::kYellowCardYellow);
  EXPECT_EQ(h.referee.score(), (Score{0, 1}));
  EXPECT_EQ(h.referee.phase(), GamePhase::kRunning);
  EXPECT_EQ(h.referee.last_command(), RefereeCommand::kYellowCardYellow);
  EXPECT_EQ(h.chars(), "K SiGy");
}

TEST(RefereeTest, HaltDuringStopPostponesTheAutomaticRestart) {
  Harness h;
  h.start_running();
  h.ball = {1.45, 0.0};
  h.step();  // goal: kickoff for blue due 240 ticks later
  h.run_for(0.5);
  h.inject(RefereeCommand::kHalt);
  h.run_for(5.0);
  EXPECT_EQ(h.chars(), "gSH");
  h.inject(RefereeCommand::kStop);
  const Time resumed = h.now;
  ASSERT_TRUE(h.run_until_command(RefereeCommand::kKickoffBlue, 1.5));
  EXPECT_EQ(h.now - resumed, 240);
}

TEST(RefereeTest, LastTouchIsTheOnlyTeamTouchingInATick) {
  Harness h;
  h.start_running();
  h.step();
  EXPECT_FALSE(h.referee.last_touch().has_value());
  h.touches = {{TeamColour::kBlue, 1}};
  h.step();
  EXPECT_EQ(h.referee.last_touch(), TeamColour::kBlue);
  h.touches = {{TeamColour::kYellow, 0}, {TeamColour::kBlue, 1}};
  h.step();
  EXPECT_EQ(h.referee.last_touch(), TeamColour::kBlue);
  h.step();
  EXPECT_EQ(h.referee.last_touch(), TeamColour::kBlue);  // no touch keeps it
  h.touches = {{TeamColour::kYellow, 0}, {TeamColour::kYellow, 4}};
  h.step();
  EXPECT_EQ(h.referee.last_touch(), TeamColour::kYellow);
}

}  // namespace
}  // namespace sim
