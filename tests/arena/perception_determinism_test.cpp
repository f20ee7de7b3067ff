// Determinism with perception on (DESIGN.md section 4): with both teams idle
// (rendered frames, vision, tracking, beliefs in the log), the same scenario and seed give the
// same log bytes; another seed gives another log, because each team's camera noise and drops come
// from its "<colour>/camera" stream of the match seed, even where the physics is the same.
#include <gtest/gtest.h>

#include "perception_fixture.h"

namespace arena {
namespace {

// No radio loss and no scripted events that a seed could change: only the cameras differ.
constexpr std::string_view kMoving = R"({
  "name": "determinism", "duration_s": 1.0, "config": {"radio": {"loss_rate": 0}},
  "ball": {"x": -0.8, "y": 0.3, "vx": 1.2, "vy": -0.2},
  "robots": [{"team": "yellow", "id": 0, "x": -0.6, "y": -0.4, "theta": 0.5},
             {"team": "yellow", "id": 3, "x": 0.2, "y": 0.7, "theta": -2},
             {"team": "blue", "id": 1, "x": 0.7, "y": -0.3, "theta": 3}],
  "teams": {"yellow": "idle", "blue": "idle"},
  "events": [{"t": 0.0, "robot": "yellow/0", "command": {"vx": 0.8, "omega": 1}},
             {"t": 0.2, "robot": "blue/1", "command": {"vx": 0.5, "vy": 0.3}}]})";

// Everything in the frame lines but the teams' beliefs: the truth.
std::vector<Json> truth_of(const arena::testing::PerceptionRun& run) {
  std::vector<Json> truth;
  for (Json line : run.frames) {
    line.erase("teams");
    truth.push_back(std::move(line));
  }
  return truth;
}

TEST(PerceptionDeterminismTest, SameSeedSameDigestOtherSeedOtherBeliefs) {
  const Scenario s = arena::testing::scenario_from(kMoving);
  const auto a = arena::testing::run_perceiving(s, 11);
  const auto b = arena::testing::run_perceiving(s, 11);
  const auto c = arena::testing::run_perceiving(s, 12);
  EXPECT_EQ(a.summary.log_digest, b.summary.log_digest);
  EXPECT_EQ(a.log, b.log);
  EXPECT_NE(a.summary.log_digest, c.summary.log_digest);
  EXPECT_EQ(truth_of(a), truth_of(c)) << "without radio loss the seed does not change physics";
  EXPECT_NE(a.frames.back().at("teams"), c.frames.back().at("teams"))
      << "camera noise differs, so the beliefs differ";
}

TEST(PerceptionDeterminismTest, DetectionsModeIsDeterministicToo) {
  Scenario s = arena::testing::scenario_from(kMoving);
  s.perception.mode = PerceptionMode::kDetections;
  const auto a = arena::testing::run_perceiving(s, 11);
  const auto b = arena::testing::run_perceiving(s, 11);
  const auto c = arena::testing::run_perceiving(s, 12);
  EXPECT_EQ(a.log, b.log);
  EXPECT_NE(a.summary.log_digest, c.summary.log_digest);
}

}  // namespace
}  // namespace arena
