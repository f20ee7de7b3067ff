// Tests for the game-quality figures (arena/run/game_quality.cpp): each detector
// on a constructed sequence of truths with a known answer (a shot on target the goalie saves, shots
// wide and off, a completed and an intercepted pass, a deflection goal, a restart goal, an own
// goal, a possession split, restart readiness and the referee's causes), the receiver of a
// `pass N` tactic from a team report, and one short real match whose summary carries figures
// that agree with its score and are the same for the same seed.
#include "arena/run/game_quality.h"

#include <gtest/gtest.h>

#include "arena/batch/game_quality_totals.h"
#include "arena/report/game_quality_html.h"
#include "arena/run/match.h"
#include "arena/run/scenario_run.h"
#include "stp/team.h"

namespace arena {
namespace {

using sim::BallTouch;
using sim::GamePhase;
using sim::RefereeCause;
using sim::RefereeEvent;
using sim::wire::RefereeCommand;
using sim::wire::TeamColour;
using sim::wire::Vec2;

constexpr TeamColour kY = TeamColour::kYellow;
constexpr TeamColour kB = TeamColour::kBlue;

// One tick after another at 240 Hz; yellow defends -x (attacks the +x goal), both goalies id 0.
// Robots are far from the ball unless a test puts them near it.
class QualityTest : public ::testing::Test {
 protected:
  QualityTest() : tracker_(GameQualityConfig{}, sim::WorldConfig{}) {}

  void tick(Vec2 ball, Vec2 vel, std::vector<BallTouch> touches = {},
            GamePhase phase = GamePhase::kRunning, std::vector<RefereeEvent> events = {},
            std::optional<RefereeCommand> last = std::nullopt, std::array<bool, 2> placed = {},
            std::vector<sim::RobotTruth> robots = {}) {
    sim::WorldTruth t;
    t.now = sim::wire::Time{now_++};
    t.ball = {ball, vel};
    t.touches = std::move(touches);
    t.robots = robots.empty() ? far_robots() : std::move(robots);
    for (RefereeEvent& e : events) e.time = t.now;
    QualityContext c;
    c.phase = phase;
    c.last_command = last;
    c.events = events;
    c.placed = placed;
    tracker_.observe(t, c);
  }
  // The ball rolls on its own for `n` ticks.
  void roll(int n, Vec2 ball, Vec2 vel) {
    for (int i = 0; i < n; ++i) tick(ball, vel);
  }
  static std::vector<sim::RobotTruth> far_robots() {
    std::vector<sim::RobotTruth> r;
    for (int id = 0; id < 5; ++id) {
      r.push_back({kY, id, {-1.2, -1.0 + 0.5 * id}, 0, {}, 0});
      r.push_back({kB, id, {1.2, -1.0 + 0.5 * id}, 0, {}, 0});
    }
    return r;
  }
  static RefereeEvent event(const char* kind, std::optional<TeamColour> team,
                            RefereeCause cause = RefereeCause::kNone) {
    return {sim::wire::Time{0}, kind, team, "", cause};
  }
  // Yellow robot `id` kicks a ball at rest at `from` to `vel`.
  void kick(int id, Vec2 from, Vec2 vel) {
    tick(from, {}, {{kY, id}});
    tick(from, vel, {{kY, id}});
  }
  const TeamQuality& y() { return result_ = tracker_.result(), result_.of(kY); }
  const TeamQuality& b() { return result_ = tracker_.result(), result_.of(kB); }

  GameQualityTracker tracker_;
  GameQuality result_;
  std::int64_t now_ = 0;
};

TEST_F(QualityTest, ShotOnTargetThatTheGoalieTouchesFirstIsASave) {
  kick(1, {0.5, 0.0}, {3.0, 0.0});  // straight at the middle of the +x goal
  roll(20, {0.8, 0.0}, {3.0, 0.0});
  tick({1.3, 0.0}, {2.5, 0.0}, {{kB, 0}});  // blue's goalie
  roll(10, {1.2, 0.0}, {-1.0, 0.0});
  tick({0.9, 0.0}, {-1.0, 0.0}, {{kY, 2}});  // someone else has the ball: the save stands
  EXPECT_EQ(y().kicks, 1);
  EXPECT_EQ(y().shots, 1);
  EXPECT_EQ(y().shots_on_target, 1);
  EXPECT_EQ(b().saves, 1);
  EXPECT_EQ(y().shots_blocked, 0);
}

TEST_F(QualityTest, AGoalAfterTheGoalieTouchedItIsNoSave) {
  kick(1, {0.5, 0.0}, {3.0, 0.0});
  roll(20, {0.8, 0.0}, {3.0, 0.0});
  tick({1.3, 0.0}, {2.5, 0.0}, {{kB, 0}});
  roll(3, {1.4, 0.0}, {2.0, 0.0});
  tick({1.43, 0.0}, {2.0, 0.0}, {}, GamePhase::kStopped, {event("goal", kY)});
  EXPECT_EQ(b().saves, 0);
  EXPECT_EQ(y().goals.open_play, 1);
}

TEST_F(QualityTest, ShotsWideAndOffTarget) {
  // Crosses the line at y = 0.39: past the post (0.35) but within the 0.1 m margin.
  kick(1, {0.5, 0.0}, {3.0, 1.3});
  roll(5, {0.6, 0.05}, {3.0, 1.3});
  tick({0.0, 0.0}, {}, {{kY, 3}});
  // Crosses at y = 0.9: no shot.
  kick(3, {0.5, 0.0}, {3.0, 3.0});
  roll(5, {0.6, 0.1}, {3.0, 3.0});
  // Away from the goal: no shot.
  tick({0.0, 0.0}, {}, {{kY, 2}});
  tick({0.0, 0.0}, {-3.0, 0.0}, {{kY, 2}});
  EXPECT_EQ(y().kicks, 3);
  EXPECT_EQ(y().shots, 1);
  EXPECT_EQ(y().shots_on_target, 0);
}

TEST_F(QualityTest, ATooSlowShotDoesNotReachTheGoal) {
  // 1.1 m/s from 2.4 m away: the two-phase model stops it after about 1.4 m.
  kick(1, {-1.0, 0.0}, {1.1, 0.0});
  EXPECT_EQ(y().kicks, 1);
  EXPECT_EQ(y().shots, 0);
}

TEST_F(QualityTest, OnTargetShotTouchedFirstByADefenderIsBlocked) {
  kick(1, {0.5, 0.0}, {3.0, 0.0});
  roll(5, {0.7, 0.0}, {3.0, 0.0});
  tick({0.9, 0.0}, {-1.0, 0.0}, {{kB, 3}});
  EXPECT_EQ(y().shots_blocked, 1);
  EXPECT_EQ(b().saves, 0);
}

TEST_F(QualityTest, PassesOfThePassTacticCompletedAndIntercepted) {
  tracker_.set_tactics(kY, {{1, true, 2}, {2, false, std::nullopt}});
  kick(1, {0.0, 0.0}, {0.0, 2.0});  // along y: no shot
  roll(30, {0.0, 0.3}, {0.0, 1.8});
  tick({0.0, 0.6}, {0.0, 1.5}, {{kY, 2}});  // the receiver
  roll(5, {0.0, 0.6}, {});
  kick(1, {0.0, 0.6}, {0.0, -2.0});  // the same robot passes again
  roll(10, {0.0, 0.3}, {0.0, -1.8});
  tick({0.0, 0.0}, {0.0, -1.5}, {{kB, 3}});  // an opponent cuts it out
  // A kick by a robot that is not passing is no pass.
  roll(5, {0.0, 0.0}, {});
  kick(2, {0.0, 0.0}, {0.0, 2.0});
  const PassCounts& p = y().passes;
  EXPECT_EQ(p.tried, 2);
  EXPECT_EQ(p.completed, 1);
  EXPECT_EQ(p.to_receiver, 1);
  EXPECT_EQ(p.intercepted, 1);
}

TEST_F(QualityTest, APassThatNobodyReceivesBeforePlayStopsIsNotCompleted) {
  tracker_.set_tactics(kY, {{1, true, 2}});
  kick(1, {0.0, 0.0}, {0.0, 2.0});
  roll(30, {0.0, 0.5}, {0.0, 1.0});
  tick({0.0, 1.1}, {}, {}, GamePhase::kStopped,
       {event("free_kick", kB, RefereeCause::kStuckAtWall)});
  tick({0.0, 1.0}, {}, {{kY, 2}}, GamePhase::kStopped);
  EXPECT_EQ(y().passes.tried, 1);
  EXPECT_EQ(y().passes.completed, 0);
  EXPECT_EQ(y().passes.intercepted, 0);
  EXPECT_EQ(tracker_.result().stuck_at_wall, 1);
}

TEST_F(QualityTest, AGoalFromABallRedirectedInOneTouchIsADeflection) {
  // A pass arrives along +y at 1.25 m/s; yellow 2 turns it 90 degrees in two ticks.
  roll(10, {1.0, -0.4}, {0.0, 1.25});
  tick({1.0, -0.1}, {0.0, 1.25}, {{kY, 2}});
  tick({1.0, -0.1}, {3.5, 0.3}, {{kY, 2}});
  roll(20, {1.2, 0.0}, {3.5, 0.3});
  tick({1.43, 0.0}, {3.0, 0.3}, {}, GamePhase::kStopped, {event("goal", kY)});
  EXPECT_EQ(y().goals.deflection, 1);
  EXPECT_EQ(y().goals.total(), 1);
}

TEST_F(QualityTest, AGoalFromABallThatSettledOnTheDribblerIsOpenPlay) {
  roll(10, {1.0, -0.4}, {0.0, 1.25});
  for (int i = 0; i < 120; ++i) tick({1.0, -0.1}, {0.0, 0.1}, {{kY, 2}});  // half a second held
  tick({1.0, -0.1}, {3.5, 0.3}, {{kY, 2}});
  roll(20, {1.2, 0.0}, {3.5, 0.3});
  tick({1.43, 0.0}, {3.0, 0.3}, {}, GamePhase::kStopped, {event("goal", kY)});
  EXPECT_EQ(y().goals.open_play, 1);
  EXPECT_EQ(y().goals.deflection, 0);
}

TEST_F(QualityTest, ARestartKickScoredBeforeTheOtherTeamTouchesIsARestartGoal) {
  tick({0.8, 0.5}, {}, {}, GamePhase::kStopped);
  tick({0.8, 0.5}, {}, {}, GamePhase::kRestartReady, {}, RefereeCommand::kDirectFreeYellow);
  tick({0.8, 0.5}, {}, {{kY, 1}}, GamePhase::kRestartReady, {}, RefereeCommand::kDirectFreeYellow);
  tick({0.8, 0.5}, {3.0, -0.8}, {{kY, 1}}, GamePhase::kRestartReady, {},
       RefereeCommand::kDirectFreeYellow);
  tick({0.85, 0.49}, {3.0, -0.8}, {}, GamePhase::kRunning, {}, RefereeCommand::kDirectFreeYellow);
  roll(40, {1.2, 0.1}, {3.0, -0.8});
  tick({1.43, 0.0}, {3.0, -0.8}, {}, GamePhase::kStopped, {event("goal", kY)});
  EXPECT_EQ(y().goals.restart, 1);
  EXPECT_EQ(y().restarts.free_kicks, 1);
  EXPECT_EQ(y().restarts.free_kicks_taken, 1);
  EXPECT_EQ(y().shots_on_target, 1);
}

TEST_F(QualityTest, ARestartGoalNeedsTheOtherTeamUntouchedAndTheRestartTaken) {
  // The other team touched it after the kick: open play.
  tick({0.8, 0.5}, {}, {}, GamePhase::kStopped);
  tick({0.8, 0.5}, {}, {}, GamePhase::kRestartReady, {}, RefereeCommand::kDirectFreeYellow);
  tick({0.85, 0.5}, {1.0, 0.0}, {{kY, 1}}, GamePhase::kRunning, {},
       RefereeCommand::kDirectFreeYellow);
  tick({1.0, 0.4}, {1.0, 0.0}, {{kB, 2}});
  roll(10, {1.1, 0.3}, {1.0, 0.0});
  tick({1.0, 0.3}, {}, {{kY, 3}});
  tick({1.43, 0.0}, {3.0, 0.0}, {}, GamePhase::kStopped, {event("goal", kY)});
  // A free kick the referee had to force on is not taken, and starts no restart goal.
  tick({0.8, 0.5}, {}, {}, GamePhase::kRestartReady, {}, RefereeCommand::kDirectFreeBlue);
  tick({0.8, 0.5}, {}, {}, GamePhase::kRunning,
       {event("force_start", std::nullopt, RefereeCause::kRestartNotTaken)},
       RefereeCommand::kDirectFreeBlue);
  EXPECT_EQ(y().goals.restart, 0);
  EXPECT_EQ(y().goals.open_play, 1);
  EXPECT_EQ(b().restarts.free_kicks, 1);
  EXPECT_EQ(b().restarts.free_kicks_taken, 0);
}

TEST_F(QualityTest, ABallLastTouchedByTheConcedingTeamIsAnOwnGoal) {
  // Yellow defends -x; its robot 2 kicks the ball into that goal: blue scores, an own goal.
  kick(2, {-1.2, 0.0}, {-3.0, 0.0});
  roll(10, {-1.3, 0.0}, {-3.0, 0.0});
  tick({-1.43, 0.0}, {-3.0, 0.0}, {}, GamePhase::kStopped, {event("goal", kB)});
  EXPECT_EQ(b().goals.own_goal, 1);
  EXPECT_EQ(b().goals.total(), 1);
  EXPECT_EQ(y().shots, 0);  // a kick at the own goal is no shot
}

TEST_F(QualityTest, PossessionSplitsTheTimeInPlay) {
  std::vector<sim::RobotTruth> robots = far_robots();
  robots[2].pos_m = {0.15, 0.0};  // yellow 1, 0.15 m from the ball; blue's nearest is 1 m off
  for (int i = 0; i < 60; ++i)
    tick({0.0, 0.0}, {}, {}, GamePhase::kRunning, {}, std::nullopt, {}, robots);
  robots[3].pos_m = {-0.15, 0.05};  // blue 1 as near: contested
  for (int i = 0; i < 20; ++i)
    tick({0.0, 0.0}, {}, {}, GamePhase::kRunning, {}, std::nullopt, {}, robots);
  for (int i = 0; i < 40; ++i) tick({0.0, 0.0}, {});             // nobody near: loose
  for (int i = 0; i < 24; ++i) tick({0.0, 0.0}, {}, {{kB, 1}});  // blue touches it alone
  for (int i = 0; i < 50; ++i) tick({0.0, 0.0}, {}, {}, GamePhase::kStopped);  // not in play
  const GameQuality q = tracker_.result();
  EXPECT_DOUBLE_EQ(q.in_play_s, 144.0 / 240);
  EXPECT_DOUBLE_EQ(q.of(kY).possession_s, 60.0 / 240);
  EXPECT_DOUBLE_EQ(q.of(kB).possession_s, 24.0 / 240);
  EXPECT_DOUBLE_EQ(q.contested_s, 20.0 / 240);
  EXPECT_DOUBLE_EQ(q.loose_s, 40.0 / 240);
  EXPECT_DOUBLE_EQ(q.game_time_s, 194.0 / 240);
}

TEST_F(QualityTest, RestartReadinessPerTeamAndTheRefereesCauses) {
  // A kickoff preparation in which yellow was placed at one moment and blue never: the timeout.
  tick({0, 0}, {}, {}, GamePhase::kKickoff);
  tick({0, 0}, {}, {}, GamePhase::kKickoff, {}, std::nullopt, {true, false});
  tick({0, 0}, {}, {}, GamePhase::kKickoff);
  tick({0, 0}, {}, {}, GamePhase::kRestartReady, {event("ready", kY, RefereeCause::kReadyTimeout)});
  // A penalty preparation that both finished: the referee's "robots placed".
  tick({0, 0}, {}, {}, GamePhase::kStopped,
       {event("penalty", kY, RefereeCause::kDefenseAreaTouch)});
  tick({0, 0}, {}, {}, GamePhase::kPenalty);
  tick({0, 0}, {}, {}, GamePhase::kRestartReady, {event("ready", kY, RefereeCause::kRobotsPlaced)});
  tick({0, 0}, {}, {}, GamePhase::kStopped,
       {event("free_kick", kB, RefereeCause::kStuckBetweenRobots)});
  const GameQuality q = tracker_.result();
  EXPECT_EQ(q.of(kY).restarts.prepared, 2);
  EXPECT_EQ(q.of(kY).restarts.placed, 2);
  EXPECT_EQ(q.of(kB).restarts.prepared, 2);
  EXPECT_EQ(q.of(kB).restarts.placed, 1);
  EXPECT_EQ(q.ready_restarts, 2);
  EXPECT_EQ(q.ready_placed, 1);
  EXPECT_EQ(q.of(kB).defense_area_fouls, 1);  // the penalty is for yellow: blue fouled
  EXPECT_EQ(q.of(kY).defense_area_fouls, 0);
  EXPECT_EQ(q.stuck_between_robots, 1);
}

TEST(RobotTacticsTest, APassNamesTheRobotHoldingItsRole) {
  stp::TeamReport report;
  report.play = stp::PlayReport{"p", 0, {3, 1, std::nullopt, 4}, std::nullopt, std::nullopt};
  report.robots.resize(3);
  report.robots[0].id = 0;
  report.robots[0].tactic = "goalie";
  report.robots[1].id = 3;
  report.robots[1].tactic = "pass 2";
  report.robots[2].id = 1;
  report.robots[2].tactic = "pass 3";  // role 3 is not bound
  const std::vector<RobotTactic> t = robot_tactics(report);
  ASSERT_EQ(t.size(), 3u);
  EXPECT_FALSE(t[0].pass);
  EXPECT_TRUE(t[1].pass);
  EXPECT_EQ(t[1].receiver, 1);
  EXPECT_TRUE(t[2].pass);
  EXPECT_FALSE(t[2].receiver.has_value());
}

// A short real match (detections, 2 x 45 s): the figures are in the summary, agree with the score
// and with each other, and the same seed gives the same bytes.
TEST(GameQualityMatchTest, ASummaryCarriesConsistentFiguresAndIsDeterministic) {
  const std::filesystem::path teams =
      std::filesystem::path(STP_ARENA_SOURCE_DIR) / "playbooks/teams";
  MatchConfig config;
  config.world.referee.half_duration_s = 45.0;
  config.world.referee.half_time_break_s = 1.0;
  config.perception.mode = PerceptionMode::kDetections;
  MatchSetup s;
  s.config = config;
  s.yellow = load_match_team(teams / "cmdragons.json", config, kY).value();
  s.blue = load_match_team(teams / "wall.json", config, kB).value();
  const auto play = [&] {
    NullLogSink sink;
    return run_scenario(match_scenario(s, 3), 3, sink);
  };
  const MatchSummary a = play();
  const GameQuality& q = a.quality;
  EXPECT_EQ(q.of(kY).goals.total(), a.score.yellow);
  EXPECT_EQ(q.of(kB).goals.total(), a.score.blue);
  EXPECT_GT(q.in_play_s, 10.0);
  EXPECT_LE(q.in_play_s, q.game_time_s);
  EXPECT_NEAR(q.game_time_s, 90.0, 1.0);
  double shares = q.contested_s + q.loose_s;
  for (TeamColour c : sim::wire::kBothTeams) {
    const TeamQuality& t = q.of(c);
    shares += t.possession_s;
    EXPECT_LE(t.shots_on_target, t.shots);
    EXPECT_LE(t.shots, t.kicks);
    EXPECT_LE(t.passes.completed + t.passes.intercepted, t.passes.tried);
    EXPECT_LE(t.passes.to_receiver, t.passes.completed);
    EXPECT_LE(t.restarts.placed, t.restarts.prepared);
    EXPECT_LE(t.restarts.free_kicks_taken, t.restarts.free_kicks);
    EXPECT_LE(t.saves, q.of(c == kY ? kB : kY).shots_on_target);
    // Goals do not bound shots: a goal from open play or a restart may be a ball driven or
    // pushed over the line, no kick, and this match (seed 3) has such a goal.
  }
  EXPECT_NEAR(shares, q.in_play_s, 1e-9);
  EXPECT_GT(q.of(kY).kicks + q.of(kB).kicks, 0);
  EXPECT_GE(q.ready_restarts, 2);  // both halves' kickoffs
  // The summary carries them, and the same seed gives the same figures, byte for byte.
  const Json j = to_json(a);
  ASSERT_TRUE(j.contains("quality"));
  EXPECT_EQ(j.at("quality").at("teams").at("yellow").at("goals").at("open_play"),
            q.of(kY).goals.open_play);
  const MatchSummary b = play();
  EXPECT_EQ(to_json(a.quality).dump(), to_json(b.quality).dump());
  EXPECT_EQ(a.log_digest, b.log_digest);
}

TEST(QualityTotalsTest, MeansPer20MinutesAndPooledProportionsWithIntervals) {
  const auto line = [](int fouls, int completed, int tried, double game_s) {
    GameQuality q;
    q.game_time_s = game_s;
    q.in_play_s = game_s / 2;
    q.of(kY).defense_area_fouls = fouls;
    q.of(kY).passes = {tried, completed, completed, 0};
    return Json{{"yellow", "a"}, {"blue", "b"}, {"quality", to_json(q)}};
  };
  // 2 fouls in 1200 s and 1 in 600 s: 2 per 20 min each; passes 3/4 and 1/4.
  const std::vector<Json> entries = {line(2, 3, 4, 1200), line(1, 1, 4, 600),
                                     Json{{"yellow", "a"}, {"blue", "b"}, {"error", "x"}}};
  const std::vector<QualityTotals> t = quality_totals(entries, {"a"}, true);
  ASSERT_EQ(t.size(), 2u);  // against b, and over all
  EXPECT_EQ(t[0].opponent, "b");
  EXPECT_EQ(t[1].matches, 2);
  const auto find = [&](const std::string& name) {
    for (const QualityFigure& f : t[1].figures)
      if (f.figure == name) return f;
    ADD_FAILURE() << name;
    return QualityFigure{};
  };
  const QualityFigure fouls = find("defense-area fouls per 20 min");
  EXPECT_TRUE(fouls.target);
  EXPECT_EQ(fouls.n, 2);
  EXPECT_DOUBLE_EQ(*fouls.value, 2.0);
  EXPECT_DOUBLE_EQ(fouls.ci->low, 2.0);
  const QualityFigure passes = find("pass completion");
  EXPECT_EQ(passes.n, 8);
  EXPECT_EQ(passes.successes, 4);
  EXPECT_DOUBLE_EQ(*passes.value, 0.5);
  EXPECT_LT(passes.ci->low, 0.5);
  EXPECT_GT(passes.ci->high, 0.5);
  EXPECT_NE(quality_totals_text(t).find("pass completion"), std::string::npos);
  // The pages' table: a column per opponent and one over all, the targets marked.
  const std::string html = quality_totals_html(t);
  EXPECT_NE(html.find("<caption>Game quality of a</caption>"), std::string::npos) << html;
  EXPECT_NE(html.find("vs b (2)"), std::string::npos);
  EXPECT_NE(html.find("* pass completion"), std::string::npos);
  EXPECT_NE(html.find("50.0% ["), std::string::npos);
  EXPECT_EQ(html.find("nan"), std::string::npos);
  EXPECT_NE(quality_totals_html({}).find("No matches"), std::string::npos);
}

}  // namespace
}  // namespace arena
