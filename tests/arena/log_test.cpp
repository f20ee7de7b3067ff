// The match log: its header, rounding, an acting team's robot records, and the determinism
// contract (DESIGN.md section 4): the same scenario and seed give the same bytes; with radio loss
// a different seed gives different frames; without loss the seed changes nothing but the header.
#include "arena/io/number_format.h"
#include "arena/log/match_log.h"
#include "arena/run/match_summary.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "arena/io/config_json.h"
#include "arena/io/sha256.h"
#include "arena/run/scenario.h"

namespace arena {
namespace {

// Scripted radio commands that change often, so a lost packet changes the robots' motion.
constexpr std::string_view kLossyScenario = R"({
  "name": "lossy", "duration_s": 2,
  "config": {"radio": {"loss_rate": 0.3}},
  "ball": {"x": 0.2, "y": 0.1},
  "robots": [{"team": "yellow", "id": 0, "x": -0.5, "y": 0, "theta": 0},
             {"team": "blue", "id": 1, "x": 0.6, "y": 0.3, "theta": 3.14159}],
  "events": [
    {"t": 0.0, "robot": "yellow/0", "command": {"vx": 1.0, "kick": 3.5}},
    {"t": 0.0, "robot": "blue/1", "command": {"vx": 0.5, "omega": 1}},
    {"t": 0.3, "robot": "yellow/0", "command": {"vx": -0.5, "vy": 0.5}},
    {"t": 0.6, "robot": "yellow/0", "command": {"vx": 1.5, "omega": -2}},
    {"t": 0.9, "robot": "blue/1", "command": {"vx": -1, "vy": 0.3}},
    {"t": 1.2, "robot": "yellow/0", "command": {"vx": 0}}
  ]})";

Scenario scenario(std::string_view text) {
  Result<Scenario> r = parse_scenario(text, "test.json");
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().what());
  return r.ok() ? r.value() : Scenario{};
}

struct LoggedRun {
  std::string text;
  MatchSummary summary;
  // Everything after the header line.
  std::string frames() const { return text.substr(text.find('\n') + 1); }
};

LoggedRun run_logged(const Scenario& s, std::uint64_t seed) {
  StringLogSink sink;
  LoggedRun r;
  r.summary = run_scenario(s, seed, sink);
  r.text = sink.text();
  return r;
}

TEST(MatchLogTest, RoundsToMicrometresWithoutNegativeZero) {
  EXPECT_EQ(round_for_log(0.12345649), 0.123456);
  EXPECT_EQ(round_for_log(-1.0000004), -1.0);
  EXPECT_EQ(Json(round_for_log(-1e-9)).dump(), "0.0");
}

TEST(MatchLogTest, HeaderCarriesFormatSeedAndResolvedConfig) {
  const Scenario s = scenario(kLossyScenario);
  const LoggedRun r = run_logged(s, 77);
  const Json header = Json::parse(r.text.substr(0, r.text.find('\n')));
  EXPECT_EQ(header.at("type"), "header");
  EXPECT_EQ(header.at("format"), "stp-arena-log");
  EXPECT_EQ(header.at("version"), kLogVersion);
  EXPECT_EQ(header.at("seed"), 77);
  EXPECT_EQ(header.at("scenario"), "lossy");
  EXPECT_EQ(header.at("teams"), Json({{"yellow", "none"}, {"blue", "none"}}));
  EXPECT_EQ(header.at("config"), to_json(s.config, s.perception));
  EXPECT_EQ(header.at("config").at("radio").at("loss_rate"), 0.3);
  EXPECT_EQ(header.at("config").at("perception").at("mode"), "pixels");
}

TEST(MatchLogTest, FrameLinesCarryTruthRefereeAndScore) {
  const LoggedRun r = run_logged(scenario(kLossyScenario), 1);
  std::istringstream lines(r.frames());
  std::string line;
  std::getline(lines, line);
  const Json frame = Json::parse(line);
  EXPECT_EQ(frame.at("type"), "frame");
  EXPECT_EQ(frame.at("tick"), 0);
  EXPECT_EQ(frame.at("t"), 0.0);
  EXPECT_EQ(frame.at("ball").at("x"), 0.2);
  ASSERT_EQ(frame.at("robots").size(), 2u);
  EXPECT_EQ(frame.at("robots")[0].at("team"), "yellow");
  EXPECT_EQ(frame.at("robots")[1].at("id"), 1);
  for (const char* key : {"x", "y", "theta", "vx", "vy", "omega"}) {
    EXPECT_TRUE(frame.at("robots")[0].contains(key)) << key;
  }
  EXPECT_TRUE(frame.at("referee").is_null());
  EXPECT_EQ(frame.at("score"), Json({{"yellow", 0}, {"blue", 0}}));
  EXPECT_FALSE(frame.contains("teams")) << "no team perceives, so no beliefs";
}

TEST(MatchLogTest, DigestIsTheSha256OfTheBytesWritten) {
  const LoggedRun r = run_logged(scenario(kLossyScenario), 5);
  EXPECT_EQ(r.summary.log_digest, sha256_hex(r.text));
  EXPECT_EQ(r.summary.log_digest.size(), 64u);
}

TEST(MatchLogTest, SameScenarioAndSeedGiveTheSameDigest) {
  const Scenario s = scenario(kLossyScenario);
  const LoggedRun a = run_logged(s, 5);
  const LoggedRun b = run_logged(s, 5);
  EXPECT_EQ(a.summary.log_digest, b.summary.log_digest);
  EXPECT_EQ(a.text, b.text);
}

TEST(MatchLogTest, WithRadioLossADifferentSeedGivesADifferentLog) {
  const Scenario s = scenario(kLossyScenario);
  const LoggedRun a = run_logged(s, 5);
  const LoggedRun b = run_logged(s, 6);
  EXPECT_NE(a.summary.log_digest, b.summary.log_digest);
  // Not only the header's seed: the robots moved differently.
  EXPECT_NE(a.frames(), b.frames());
  EXPECT_NE(a.summary.radio[0].lost, 0);
}

TEST(MatchLogTest, WithoutRadioLossTheSeedChangesOnlyTheHeader) {
  Scenario s = scenario(kLossyScenario);
  s.config.radio.loss_rate = 0.0;
  EXPECT_EQ(run_logged(s, 5).frames(), run_logged(s, 6).frames());
}

stp::RobotReport shooter() {
  stp::RobotReport r;
  r.id = 2;
  r.tactic = "shoot A";
  r.machine = "move_ball";
  r.skill = "drive_to_goal";
  r.status = stp::tactics::TacticStatus::kSucceeded;
  r.aim_m = sim::wire::Vec2{1.4, 0.1234567};
  r.note = "aim goal";
  r.path_m = {{-0.5, 0.2}, {0.1, -0.3333333}};
  r.plan_status = "planned";
  r.packet = {2, 1.25, -0.5, 0.3333333, 4.0, true};
  return r;
}

TEST(MatchLogTest, RobotRecordHasTacticSkillTargetsPathAndPacketRounded) {
  EXPECT_EQ(to_json(shooter()).dump(),
            R"({"id":2,"tactic":"shoot A","machine":"move_ball","skill":"drive_to_goal",)"
            R"("status":"succeeded","aim":[1.4,0.123457],"note":"aim goal",)"
            R"("path":[[-0.5,0.2],[0.1,-0.333333]],"plan":"planned",)"
            R"("packet":{"vx":1.25,"vy":-0.5,"omega":0.333333,"kick":4.0,"dribble":true}})");
}

TEST(MatchLogTest, RobotRecordLeavesOutWhatIsAbsent) {
  stp::RobotReport r;
  r.id = 0;
  r.tactic = "goalie";
  r.machine = "goalie";
  r.skill = "block_shot";
  r.target_m = sim::wire::Vec2{-1.3, -0.0000004};  // rounds to -0: written as 0
  EXPECT_EQ(to_json(r).dump(),
            R"({"id":0,"tactic":"goalie","machine":"goalie","skill":"block_shot",)"
            R"("status":"in_progress","target":[-1.3,0.0],"note":"",)"
            R"("packet":{"vx":0.0,"vy":0.0,"omega":0.0,"kick":0.0,"dribble":false}})");
}

TEST(MatchLogTest, OnlyAnActingTeamsEntryHasRobots) {
  TeamBelief idle;
  EXPECT_FALSE(to_json(idle).contains("robots")) << "idle logs stay as they were";
  TeamBelief acting;
  acting.robots = {shooter()};
  const Json j = to_json(acting);
  ASSERT_TRUE(j.contains("robots"));
  ASSERT_EQ(j.at("robots").size(), 1u);
  EXPECT_EQ(j.at("robots")[0], to_json(shooter()));
  EXPECT_EQ(j.begin().key(), "belief") << "belief and vision first, as in version 2";
}

TEST(MatchLogTest, HeaderWritesAnActingTeamsConfigCanonically) {
  const Result<Scenario> acting = parse_scenario(
      R"({"name": "a", "duration_s": 0.1, "config": {"perception": "detections"},
          "teams": {"blue": {"tactics": {"1": "shoot a"}}}})",
      "a.json");
  ASSERT_TRUE(acting.ok()) << acting.error().what();
  const LoggedRun r = run_logged(acting.value(), 1);
  const Json header = Json::parse(r.text.substr(0, r.text.find('\n')));
  EXPECT_EQ(header.at("teams").dump(),
            R"({"yellow":"none","blue":{"goalie":0,"tactics":{"1":"shoot A"}}})");
}

}  // namespace
}  // namespace arena
