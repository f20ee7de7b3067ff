// The golden determinism test (STYLE.md item 10, after Box2D v3's state-hash test): a fixed
// short scenario, with a robot, a kick, radio loss and the referee, is run and its log digest
// is compared with a committed constant.
//
// The digest covers every byte of the log: the header's resolved config (so a new config field
// or a changed default changes it), the log format, and the simulated motion to 1e-6. When a
// change alters any of these on purpose, run this test, put the new digest in kGoldenDigest and
// say in the commit message why the behaviour changed. A change that was not meant to alter
// behaviour must leave the digest alone.
#include <gtest/gtest.h>

#include <string>

#include "arena/run/scenario.h"

namespace arena {
namespace {

constexpr std::string_view kGoldenScenario = R"({
  "name": "golden", "seed": 2004, "duration_s": 1.5,
  "config": {"radio": {"loss_rate": 0.2}},
  "ball": {"x": -0.4, "y": 0.1},
  "robots": [{"team": "yellow", "id": 1, "x": -0.8, "y": 0.1, "theta": 0},
             {"team": "blue", "id": 0, "x": 1.2, "y": 0.0, "theta": 3.14159265}],
  "events": [
    {"t": 0.0, "robot": "yellow/1", "command": {"vx": 0.8, "kick": 3.5}},
    {"t": 0.0, "robot": "blue/0", "command": {"vy": 0.4, "omega": 1}},
    {"t": 0.7, "robot": "yellow/1", "command": {"vx": 0, "omega": 2}},
    {"t": 1.0, "referee": "S"},
    {"t": 1.2, "place_ball": {"x": 0, "y": 0, "vx": 0.5, "vy": -0.5}}
  ]})";

// Updated for log format version 2: the header gains "teams" and
// config.perception, and its version is 2. The scenario keeps both teams "none", so the frame
// lines hold no beliefs and this stays a physics golden; its frame lines are byte for byte those
// of the previous build but for the referee's operator-event detail ("stop" for "operator:
// stop"), a sim/referee.cpp change that had already moved the old digest, as had the camera
// config fields added to the header by the perception commits.
//
// Updated for log format version 3 (acting teams): the only changed byte is the header's
// "version" (2 -> 3); with that one digit put back, the log hashes to the version 2 digest
// d2a1e0c4f1548e8af782e30ae8c416c0f8eb488b5c78b00f82455144b22d9d97, so the frame lines (teams
// "none": no robot records) are byte for byte those of version 2.
//
// Updated for log format version 4 (plays): again only the header's "version" changed
// (3 -> 4); with it put back the log hashes to the version 3 digest a8ca801f...5d40.
//
// Updated when the referee gained placement_defense_margin_m (free kicks placed clear of the
// defense areas by a robot's diameter): the header's resolved config has the new key; the frame
// lines are byte for byte those of the previous digest 299787ad...3029.
constexpr std::string_view kGoldenDigest =
    "d54ec6f00a63c99535198f8c53b551253e16c753fc16e7b7926de5a3a8d0691d";

TEST(GoldenDigestTest, FixedScenarioGivesTheCommittedDigest) {
  const Result<Scenario> s = parse_scenario(kGoldenScenario, "golden.json");
  ASSERT_TRUE(s.ok()) << s.error().what();
  StringLogSink sink;
  const MatchSummary summary = run_scenario(s.value(), s.value().seed, sink);
  EXPECT_EQ(summary.log_digest, kGoldenDigest)
      << "The golden log changed. If the change in behaviour is intended, update kGoldenDigest "
         "and explain why in the commit.";
}

}  // namespace
}  // namespace arena
