// Every tactic in closed loop: the shipped tactic scenarios run a team
// through its full perception (camera pixels, vision, tracking), the world model, its pinned
// tactic, the skill state machine, ERRT and motion control, and the simulated robot; the truth
// in the log shows the tactic doing what Table 2 says.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "arena/run/scenario.h"

namespace arena {
namespace {

struct ScenarioRun {
  MatchSummary summary;
  std::vector<Json> frames;
};

Scenario load(const std::string& name) {
  const auto path = std::filesystem::path(STP_ARENA_SOURCE_DIR) / "scenarios" / (name + ".json");
  Result<Scenario> s = load_scenario(path);
  EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().what());
  return s.ok() ? s.value() : Scenario{};
}

ScenarioRun run(const Scenario& s, std::uint64_t seed) {
  StringLogSink sink;
  ScenarioRun r;
  r.summary = run_scenario(s, seed, sink);
  std::istringstream lines(sink.text());
  for (std::string line; std::getline(lines, line);) {
    Json j = Json::parse(line);
    if (j.at("type") == "frame") r.frames.push_back(std::move(j));
  }
  return r;
}

struct Pose {
  double x = 0, y = 0, theta = 0;
};

Pose robot(const Json& frame, const std::string& team, int id) {
  for (const Json& r : frame.at("robots"))
    if (r.at("team") == team && r.at("id") == id)
      return {r.at("x").get<double>(), r.at("y").get<double>(), r.at("theta").get<double>()};
  ADD_FAILURE() << team << "/" << id << " not in frame";
  return {};
}

std::string status_of(const Json& frame, int id) {
  if (!frame.contains("teams") || !frame.at("teams").contains("yellow")) return "";
  const Json& team = frame.at("teams").at("yellow");
  if (!team.contains("robots")) return "";
  for (const Json& r : team.at("robots"))
    if (r.at("id") == id) return r.at("status").get<std::string>();
  return "";
}

bool goal_for(const MatchSummary& s, sim::wire::TeamColour team) {
  for (const sim::RefereeEvent& e : s.referee_events)
    if (e.kind == "goal" && e.team == team) return true;
  return false;
}

double ball_x(const Json& f) {
  return f.at("ball").at("x").get<double>();
}
double ball_y(const Json& f) {
  return f.at("ball").at("y").get<double>();
}
double t_of(const Json& f) {
  return f.at("t").get<double>();
}

double segment_distance(double px, double py, double ax, double ay, double bx, double by) {
  const double dx = bx - ax, dy = by - ay;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((px - ax) * dx + (py - ay) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(px - (ax + t * dx), py - (ay + t * dy));
}

TEST(TacticScenariosTest, PositionReachesItsPoseAroundARobot) {
  const ScenarioRun r = run(load("tactic_position"), 1);
  ASSERT_FALSE(r.frames.empty());
  const Pose end = robot(r.frames.back(), "yellow", 1);
  EXPECT_LT(std::hypot(end.x - 0.5, end.y + 0.3), 0.02);
  EXPECT_LT(std::abs(std::remainder(end.theta - std::numbers::pi / 2, 2 * std::numbers::pi)),
            3.0 * std::numbers::pi / 180);
  // It went around blue/0 (standing on the straight line), never through it.
  for (const Json& f : r.frames) {
    const Pose y = robot(f, "yellow", 1);
    const Pose b = robot(f, "blue", 0);
    EXPECT_GT(std::hypot(y.x - b.x, y.y - b.y), 0.18) << "t=" << t_of(f);
  }
}

TEST(TacticScenariosTest, ShootScoresOnAnEmptyGoalInNineOfTenSeeds) {
  const Scenario s = load("tactic_shoot");
  int goals = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed)
    if (goal_for(run(s, seed).summary, sim::wire::TeamColour::kYellow)) ++goals;
  EXPECT_GE(goals, 9);
}

TEST(TacticScenariosTest, PassReachesTheReceiver) {
  const ScenarioRun r = run(load("tactic_pass"), 1);
  bool passed = false;
  bool received = false;
  for (const Json& f : r.frames) {
    passed = passed || status_of(f, 1) == "succeeded";
    received = received || (passed && status_of(f, 2) == "succeeded");
  }
  EXPECT_TRUE(passed);
  EXPECT_TRUE(received);
  // The ball ends at the receiver.
  const Pose rx = robot(r.frames.back(), "yellow", 2);
  EXPECT_LT(std::hypot(ball_x(r.frames.back()) - rx.x, ball_y(r.frames.back()) - rx.y), 0.2);
}

TEST(TacticScenariosTest, ReceiverHoldsThePassInEightOfTenSeeds) {
  // The passer's tactic stays `pass` after the pass: it follows the ball to the receiver and
  // presses on it there, the ball between their fronts. The receiver keeps it to the end in 10
  // of 10 seeds (28 of seeds 1-30, as without contact-aware tracking); 6 of 10 while a robot
  // pressing against another predicted its own heading by the observed turn rate instead of
  // its turn commands (own_robot_filter.h), overshooting each turn and rolling the ball off the
  // receiver's dribbler.
  const Scenario s = load("tactic_pass");
  int held = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const ScenarioRun r = run(s, seed);
    const Pose rx = robot(r.frames.back(), "yellow", 2);
    if (std::hypot(ball_x(r.frames.back()) - rx.x, ball_y(r.frames.back()) - rx.y) < 0.2) ++held;
  }
  EXPECT_GE(held, 8);
}

TEST(TacticScenariosTest, GoalieStopsASlowShot) {
  const ScenarioRun r = run(load("tactic_goalie"), 1);
  EXPECT_FALSE(goal_for(r.summary, sim::wire::TeamColour::kBlue));
  for (const Json& f : r.frames) EXPECT_GT(ball_x(f), -1.4) << "t=" << t_of(f);
}

TEST(TacticScenariosTest, MarkStaysBetweenItsOpponentAndTheBall) {
  // The opponent reverses at t = 3.3 s; the marker, itself limited to 3 m/s^2, lags for a few
  // frames while it turns round, so most frames (not all) are within 8 cm of the line.
  const ScenarioRun r = run(load("tactic_mark"), 1);
  int frames = 0;
  int on_line = 0;
  for (const Json& f : r.frames) {
    if (t_of(f) < 1.5) continue;
    const Pose y = robot(f, "yellow", 1);
    const Pose o = robot(f, "blue", 0);
    const double off = segment_distance(y.x, y.y, o.x, o.y, ball_x(f), ball_y(f));
    ++frames;
    if (off < 0.08) ++on_line;
    EXPECT_LT(off, 0.2) << "t=" << t_of(f);
    // Nearer the opponent than the ball; no robot can be nearer another than 0.21 m (two
    // radii and the navigator's margin), so when the opponent comes within about 0.45 m of the
    // ball the marker's place is midway, and a centimetre of lag is allowed there.
    EXPECT_LT(std::hypot(y.x - o.x, y.y - o.y), std::hypot(y.x - ball_x(f), y.y - ball_y(f)) + 0.01)
        << "t=" << t_of(f);
  }
  EXPECT_GE(on_line, frames * 8 / 10) << on_line << " of " << frames;
}

TEST(TacticScenariosTest, DefendLineStaysOnItsSegment) {
  const ScenarioRun r = run(load("tactic_defend_line"), 1);
  for (const Json& f : r.frames) {
    if (t_of(f) < 1.0) continue;
    const Pose d = robot(f, "yellow", 2);
    // 0.3-0.6 m in front of the goal line at x = -1.4.
    EXPECT_GE(d.x, -1.1 - 0.03) << "t=" << t_of(f);
    EXPECT_LE(d.x, -0.8 + 0.03) << "t=" << t_of(f);
    // Between the shot lines from the ball to the posts, at the defender's x.
    const double bx = ball_x(f), by = ball_y(f);
    const double s = (d.x - bx) / (-1.4 - bx);
    const double y1 = by + s * (0.35 - by), y2 = by + s * (-0.35 - by);
    EXPECT_LE(d.y, std::max(y1, y2) + 0.05) << "t=" << t_of(f);
    EXPECT_GE(d.y, std::min(y1, y2) - 0.05) << "t=" << t_of(f);
  }
}

TEST(TacticScenariosTest, AnActingTeamIsDeterministic) {
  const Scenario s = load("tactic_pass");
  EXPECT_EQ(run(s, 3).summary.log_digest, run(s, 3).summary.log_digest);
  EXPECT_NE(run(s, 3).summary.log_digest, run(s, 4).summary.log_digest);
}

TEST(TacticScenariosTest, SummaryCarriesTable11PerRobotAndTeam) {
  const ScenarioRun r = run(load("tactic_shoot"), 1);
  ASSERT_EQ(r.summary.skills.size(), 1u);
  const TeamSkillSummary& team = r.summary.skills[0];
  EXPECT_EQ(team.team, sim::wire::TeamColour::kYellow);
  const stp::RobotSkillStats* shooter = nullptr;
  for (const stp::RobotSkillStats& s : team.robots)
    if (s.id == 1) shooter = &s;
  ASSERT_NE(shooter, nullptr);
  // The shooter went to the ball and kicked: GotoBall -> Kick was counted with its cause.
  std::int64_t to_kick = 0;
  for (const stp::skills::TransitionRow& row : shooter->transitions.rows())
    if (row.skill == stp::skills::Skill::kGotoBall && row.to == stp::skills::Skill::kKick)
      to_kick += row.count;
  EXPECT_GE(to_kick, 1);
  const Json j = to_json(r.summary);
  const Json& rows = j.at("skills").at("yellow").at("team");
  std::int64_t total = 0;
  for (const Json& row : rows) total += row.at("count").get<std::int64_t>();
  EXPECT_EQ(
      total, shooter->transitions.total() + [&] {
        std::int64_t others = 0;
        for (const stp::RobotSkillStats& s : team.robots)
          if (s.id != 1) others += s.transitions.total();
        return others;
      }());
  EXPECT_NE(j.at("skills").at("yellow").at("table").get<std::string>().find("GotoBall"),
            std::string::npos);
}

}  // namespace
}  // namespace arena
