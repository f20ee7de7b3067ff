// `arena branch` (arena/batch/branch.h, arena/run/logged_moment.h, docs/branch.md): a run started
// from a frame of a log gives the log's own next lines byte for byte where the log holds the
// whole state (the referee's restarts with bodies at rest), stays within a stated tolerance of
// the log just after the moment where it does not (acting teams started warm), pairs the seeds of
// its A/B form, and names the file, the flag and the range of bad input with exit code 2.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "arena/batch/branch.h"
#include "arena/run/match.h"
#include "arena/run/scenario.h"
#include "run_arena.h"
#include "temp_dir.h"

namespace arena {
namespace {

using sim::wire::TeamColour;
using Value = nlohmann::json;

const std::filesystem::path kSource = STP_ARENA_SOURCE_DIR;
const std::filesystem::path kCmdragons = kSource / "playbooks/teams/cmdragons.json";
const std::filesystem::path kWall = kSource / "playbooks/teams/wall.json";

// A shot into the +x goal with robots at rest and no teams: the goal, its stop, the kickoff
// after the restart delay, ready once placed, and the force start 10 s later are the referee's
// alone, and the bodies at rest are exactly what the log says.
constexpr const char* kGoalScenario = R"({"name": "branch_goal", "seed": 3, "duration_s": 16,
 "config": {"perception": "detections"},
 "ball": {"x": 1.2, "y": 0.05, "vx": 2.5, "vy": 0},
 "robots": [{"team": "yellow", "id": 0, "x": -1.2, "y": 0, "theta": 0},
            {"team": "yellow", "id": 1, "x": -0.6, "y": 0.4, "theta": 0.5},
            {"team": "blue", "id": 0, "x": 1.2, "y": -0.6, "theta": 3.0},
            {"team": "blue", "id": 2, "x": 0.7, "y": 0.5, "theta": 2.0}]})";

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<std::string> lines_of(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return lines_of(text.str());
}

class BranchTest : public ::testing::Test {
 protected:
  // One scenario log and one short match log (cmdragons against wall, detections, two halves of
  // 20 s), for the whole suite.
  static void SetUpTestSuite() {
    dir_ = new testing::TempDir();
    const std::filesystem::path scenario = dir_->write("goal.json", kGoalScenario);
    Result<Scenario> s = load_scenario(scenario);
    ASSERT_TRUE(s.ok()) << s.error().what();
    ASSERT_TRUE(run_scenario_to_dir(s.value(), 3, dir_->path() / "goal").ok());
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static std::filesystem::path goal_log() { return dir_->path() / "goal/log.jsonl"; }
  // Played on first use: ctest runs each test in a process of its own.
  static std::filesystem::path match_log() {
    const std::filesystem::path log = dir_->path() / "match/log.jsonl";
    if (!std::filesystem::exists(log)) play_match();
    return log;
  }

 private:
  static void play_match() {
    MatchConfig config;
    config.perception.mode = PerceptionMode::kDetections;
    config.world.referee.half_duration_s = 20.0;
    config.world.referee.half_time_break_s = 0.5;
    Result<MatchTeam> yellow = load_match_team(kCmdragons, config, TeamColour::kYellow);
    Result<MatchTeam> blue = load_match_team(kWall, config, TeamColour::kBlue);
    ASSERT_TRUE(yellow.ok() && blue.ok());
    const MatchSetup setup{yellow.value(), blue.value(), config};
    ASSERT_TRUE(run_scenario_to_dir(match_scenario(setup, 1), 1, dir_->path() / "match").ok());
  }

 protected:
  static testing::TempDir* dir_;
};

testing::TempDir* BranchTest::dir_ = nullptr;

TEST_F(BranchTest, ReproducesTheLogByteForByteWhereItHoldsTheWholeState) {
  const std::vector<std::string> original = lines_of(goal_log());
  // Frame 3: the goal just judged, 'g' and 'S' in flight to the teams, the kickoff waiting for
  // the restart delay. Frame 34: ready given, the restart waiting to be taken (forced at 11.1 s).
  for (const std::int64_t k : {3, 34}) {
    Result<BranchPlan> plan = plan_branch(goal_log(), k, {}, 14.0);
    ASSERT_TRUE(plan.ok()) << plan.error().what();
    StringLogSink sink;
    run_branch_seed(plan.value(), 3, sink);
    const std::vector<std::string> branched = lines_of(sink.text());
    ASSERT_GT(branched.size(), 400u);
    // Line 0 of the branch is the header and line 1 frame K: it lists what the log's frame K
    // lists as delivered and judged since frame K - 1, which happened before the branch.
    std::size_t compared = 0;
    for (std::size_t j = 2; j < branched.size(); ++j) {
      const std::size_t line = static_cast<std::size_t>(k) + j;  // the log's line of frame K+j-1
      if (line >= original.size()) break;
      ASSERT_EQ(branched[j], original[line]) << "frame " << k + static_cast<std::int64_t>(j) - 1;
      ++compared;
    }
    EXPECT_GT(compared, 250u) << "frame " << k;
  }
}

// Acting teams cannot be restored exactly (docs/branch.md): their tactics, skill machines and
// planners start afresh, the camera frame in flight at K is lost and the random streams start
// from their beginnings. The warm start itself is measured: each team's belief at K is its
// logged belief within 1 mm (its tracker took in the same 20 s of detections), the running
// plays are resumed, and the true robots and ball of the next 0.1 s (3 frames, before the
// teams' first frame of the branch acts through the radio) stay within 2 cm and 5 mm.
TEST_F(BranchTest, WarmTeamsStayWithinToleranceOfTheLogJustAfterTheMoment) {
  // 14.7 s into the first half, no robot at the ball for the frames compared: a touch turns the
  // warm belief's millimetre into more than the tolerance (at 15 s the goalie meets the ball).
  const std::int64_t k = 440;
  Result<BranchPlan> plan = plan_branch(match_log(), k, {kCmdragons, kWall}, 1.0);
  ASSERT_TRUE(plan.ok()) << plan.error().what();
  for (const BranchTeam& team : plan.value().teams) {
    ASSERT_TRUE(team.warm) << team.name;
    EXPECT_NE(team.start.find("warm"), std::string::npos) << team.start;
  }
  StringLogSink sink;
  const BranchRun run = run_branch_seed(plan.value(), 1, sink);
  const std::vector<std::string> original = lines_of(match_log());
  const std::vector<std::string> branched = lines_of(sink.text());
  const Value at_k = Value::parse(original[static_cast<std::size_t>(k) + 1]);
  const Value first = Value::parse(branched[1]);
  ASSERT_EQ(first["tick"], at_k["tick"]);
  for (const char* colour : {"yellow", "blue"}) {
    const Value& logged = at_k["teams"][colour]["belief"];
    const Value& warm = first["teams"][colour]["belief"];
    ASSERT_EQ(logged["own"].size(), warm["own"].size());
    for (std::size_t i = 0; i < logged["own"].size(); ++i) {
      EXPECT_NEAR(warm["own"][i]["x"].get<double>(), logged["own"][i]["x"].get<double>(), 1e-3);
      EXPECT_NEAR(warm["own"][i]["y"].get<double>(), logged["own"][i]["y"].get<double>(), 1e-3);
    }
    EXPECT_NEAR(warm["ball"]["x"].get<double>(), logged["ball"]["x"].get<double>(), 1e-3);
    EXPECT_NEAR(warm["ball"]["y"].get<double>(), logged["ball"]["y"].get<double>(), 1e-3);
    const Value& running = at_k["teams"][colour]["plays"]["running"];
    const std::size_t i = sim::wire::index(*team_colour_from_string(colour));
    if (running.is_object()) {
      ASSERT_FALSE(run.plays[i].empty());
      EXPECT_EQ(run.plays[i].front(), running["play"].get<std::string>()) << colour;
    }
  }
  for (std::size_t j = 1; j <= 4; ++j) {
    const Value o = Value::parse(original[static_cast<std::size_t>(k) + j]);
    const Value b = Value::parse(branched[j]);
    EXPECT_EQ(b["phase"], o["phase"]);
    EXPECT_EQ(b["score"], o["score"]);
    EXPECT_NEAR(b["ball"]["x"].get<double>(), o["ball"]["x"].get<double>(), 0.005);
    EXPECT_NEAR(b["ball"]["y"].get<double>(), o["ball"]["y"].get<double>(), 0.005);
    ASSERT_EQ(b["robots"].size(), o["robots"].size());
    for (std::size_t r = 0; r < o["robots"].size(); ++r) {
      const double dx = b["robots"][r]["x"].get<double>() - o["robots"][r]["x"].get<double>();
      const double dy = b["robots"][r]["y"].get<double>() - o["robots"][r]["y"].get<double>();
      EXPECT_LT(std::hypot(dx, dy), 0.02)
          << "frame " << k + static_cast<std::int64_t>(j) - 1 << ", robot " << r;
    }
  }
}

// The half, the sides and the half's clock come from the halves' events: in the second half of a
// match yellow defends +x and the clock counts from the second half's kickoff procedure.
TEST_F(BranchTest, TheSecondHalfIsRestoredWithItsSidesAndClock) {
  const std::vector<std::string> lines = lines_of(match_log());
  std::optional<std::int64_t> second_half;
  for (const std::string& line : lines) {
    const Value v = Value::parse(line);
    for (const Value& e : v.value("events", Value::array()))
      if (e["kind"] == "second_half") second_half = e["tick"].get<std::int64_t>();
  }
  ASSERT_TRUE(second_half);
  const std::int64_t k = static_cast<std::int64_t>(lines.size()) - 200;
  Result<LoggedMoment> m = read_logged_moment(match_log(), k);
  ASSERT_TRUE(m.ok()) << m.error().what();
  const sim::RefereeState& r = m.value().world.referee;
  ASSERT_GT(r.now.tick, *second_half);
  EXPECT_EQ(r.half, 2);
  EXPECT_FALSE(r.yellow_defends_negative_x);
  EXPECT_EQ(r.half_ticks, r.now.tick - *second_half);
  EXPECT_EQ(m.value().world.robots.size(), 10u);
}

TEST_F(BranchTest, PairedFormPairsTheSeedsAndWritesItsFiles) {
  testing::TempDir out;
  // A and B are one team: every pair is the same run, so nothing is discordant.
  const testing::Outcome o = testing::run_arena(
      "branch " + testing::quoted(match_log()) + " --frame 300 --blue " + testing::quoted(kWall) +
      " --a " + testing::quoted(kCmdragons) + " --b " + testing::quoted(kCmdragons) +
      " --side yellow --seeds 1-3 --for 1 --jobs 2 --out " + testing::quoted(out.path()));
  ASSERT_EQ(o.exit_code, 0) << o.output;
  EXPECT_NE(o.output.find("exact McNemar p = 1"), std::string::npos) << o.output;
  std::ifstream in(out.path() / "branch.json");
  const Value json = Value::parse(in);
  const Value& paired = json["paired"];
  EXPECT_EQ(paired["side"], "yellow");
  ASSERT_EQ(paired["runs"].size(), 3u);
  for (const Value& run : paired["runs"]) EXPECT_EQ(run["a"]["log_digest"], run["b"]["log_digest"]);
  EXPECT_EQ(paired["goal_for"]["a_only"], 0);
  EXPECT_EQ(paired["goal_for"]["b_only"], 0);
  EXPECT_TRUE(std::filesystem::exists(out.path() / "branch.html"));
}

TEST_F(BranchTest, OutcomesDoNotDependOnTheJobs) {
  BranchSpec spec;
  spec.log = goal_log();
  spec.frame = 3;
  spec.seeds = {1, 2, 3};
  spec.for_s = 2.0;
  spec.jobs = 1;
  Result<BranchResult> one = run_branch(spec);
  spec.jobs = 3;
  Result<BranchResult> three = run_branch(spec);
  ASSERT_TRUE(one.ok() && three.ok());
  EXPECT_EQ(to_json(one.value()).dump(), to_json(three.value()).dump());
  // No team, the ball on the centre spot waiting for the kickoff: nobody scores.
  const BranchOutcomes outcomes = outcomes_of(one.value().runs);
  EXPECT_EQ(outcomes.scored[0].count, 0);
  EXPECT_EQ(outcomes.scored[0].n, 3);
  ASSERT_TRUE(outcomes.scored[0].ci95);
  EXPECT_NEAR(outcomes.scored[0].ci95->high, 0.5615, 1e-3);  // Wilson, 0 of 3
}

TEST_F(BranchTest, BadInputNamesTheFileOrFlagAndTheRangeWithExitCode2) {
  const std::string log = testing::quoted(goal_log());
  struct Case {
    std::string args;
    std::string message;
  };
  const std::vector<Case> cases = {
      {"branch " + log + " --frame 481",
       "--frame 481 is out of range: the log has 481 frame lines, 0 to 480"},
      {"branch " + log + " --frame -1", "--frame must be at least 0, got -1"},
      {"branch " + testing::quoted(dir_->path() / "goal/summary.json") + " --frame 1",
       "summary.json:1"},
      {"branch " + log + " --frame 1 --yellow /nonexistent/team.json", "/nonexistent/team.json"},
      {"branch " + log + " --frame 1 --seeds 5-1", "--seeds: expected a seed (7), a range"},
      {"branch " + log + " --frame 1 --for 0", "--for: must be in (0, 86400], got 0"},
      {"branch " + log + " --frame 1 --jobs 0", "--jobs: must be in [1, 4096], got 0"},
      {"branch " + log + " --frame 1 --a " + testing::quoted(kWall),
       "--a, --b and --side go together"},
      {"branch " + testing::quoted(match_log()) + " --frame 1",
       "the team plays the playbook 'cmdragons', which the log names but does not hold: give its "
       "team config with --yellow TEAM.json"},
  };
  for (const Case& c : cases) {
    const testing::Outcome o =
        testing::run_arena(c.args + " --out " + testing::quoted(dir_->path() / "unused"));
    EXPECT_EQ(o.exit_code, 2) << c.args << "\n" << o.output;
    EXPECT_NE(o.output.find(c.message), std::string::npos) << c.args << "\n" << o.output;
  }
}

}  // namespace
}  // namespace arena
