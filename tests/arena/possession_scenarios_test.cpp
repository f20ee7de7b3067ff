// Possession in closed loop: an opponent that takes the ball ends our play through
// its active tactic's failure (stp/tactics/possession_loss.h, section 5.3), and a pass of the
// pass tactic reaches its receiver past a defender. Each across ten seeds on the detections
// path, with the success rate asserted.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "arena/run/scenario.h"
#include "temp_dir.h"

namespace arena {
namespace {

std::vector<Json> frames_of(const Scenario& s, std::uint64_t seed) {
  StringLogSink sink;
  run_scenario(s, seed, sink);
  std::vector<Json> frames;
  std::istringstream lines(sink.text());
  for (std::string line; std::getline(lines, line);) {
    Json j = Json::parse(line);
    if (j.at("type") == "frame") frames.push_back(std::move(j));
  }
  return frames;
}

Scenario load(const std::filesystem::path& path) {
  Result<Scenario> s = load_scenario(path);
  EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().what());
  return s.ok() ? s.value() : Scenario{};
}

// The time yellow's play first ended with `cause`, if it did.
std::optional<double> play_end(const std::vector<Json>& frames, const std::string& cause) {
  for (const Json& f : frames) {
    if (!f.contains("teams") || !f.at("teams").contains("yellow")) continue;
    const Json& team = f.at("teams").at("yellow");
    if (!team.contains("plays") || !team.at("plays").contains("ended")) continue;
    for (const Json& e : team.at("plays").at("ended"))
      if (e.at("cause") == cause) return f.at("t").get<double>();
  }
  return std::nullopt;
}

std::string status_of(const Json& frame, int id) {
  if (!frame.contains("teams") || !frame.at("teams").contains("yellow")) return "";
  const Json& team = frame.at("teams").at("yellow");
  if (!team.contains("robots")) return "";
  for (const Json& r : team.at("robots"))
    if (r.at("id") == id) return r.at("status").get<std::string>();
  return "";
}

TEST(PossessionScenariosTest, AnOpponentTakingTheBallFailsThePlaysActiveTactic) {
  // Yellow's only play carries the ball to a region and has no DONE condition that possession
  // would end it by: only its active tactic's failure can. Blue/1 stands 0.2 m from the loose
  // ball, facing it, and dribbles it away toward the world's (-0.8, 0.8) (its own frame is
  // turned: {800 -800}) while yellow/1 comes from 1.3 m away.
  const testing::TempDir dir;
  std::ofstream(dir.path() / "keep.play")
      << "PLAY keep\nAPPLICABLE !their_kickoff\nTIMEOUT 30\n"
         "ROLE 1\n  dribble_to_region { C { 1000 0 } 200 }\n  none\n";
  std::ofstream(dir.path() / "keep.playbook") << "1 keep.play\n";
  std::ofstream(dir.path() / "s.json") << R"({"name": "taken", "duration_s": 3.0,
      "config": {"perception": "detections"},
      "ball": {"x": 0.0, "y": 0.0},
      "robots": [{"team": "yellow", "id": 1, "x": -1.0, "y": -0.8, "theta": 0},
                 {"team": "blue", "id": 1, "x": 0.2, "y": 0.0, "theta": 3.14159}],
      "teams": {"yellow": {"goalie": null, "playbook": "keep.playbook",
                           "adaptation": {"rule": "none"}},
                "blue": {"goalie": null, "tactics": {"1": "dribble_to_position {800 -800} 0"}}},
      "events": [{"t": 0.0, "referee": "s"}]})";
  const Scenario s = load(dir.path() / "s.json");
  int failed = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const std::optional<double> t = play_end(frames_of(s, seed), "active_failed");
    // Blue has the ball on its front by about 0.8 s; the hold counts after half a second more.
    if (t && *t <= 2.0) ++failed;
  }
  EXPECT_GE(failed, 8);
}

TEST(PossessionScenariosTest, APassReachesItsReceiverPastADefender) {
  // The pass of tactic_pass.json, with a blue robot standing 0.35 m off the lane's middle.
  const testing::TempDir dir;
  std::ofstream(dir.path() / "s.json") << R"({"name": "pass_by", "duration_s": 4.0,
      "config": {"perception": "detections"},
      "ball": {"x": -0.4, "y": -0.1},
      "robots": [{"team": "yellow", "id": 1, "x": -0.8, "y": -0.3, "theta": 0},
                 {"team": "yellow", "id": 2, "x": 0.5, "y": 0.5, "theta": 3.14159},
                 {"team": "blue", "id": 1, "x": 0.05, "y": 0.55, "theta": 0}],
      "teams": {"yellow": {"goalie": null, "tactics": {"1": "pass 2", "2": "receive_pass"}},
                "blue": "idle"},
      "events": [{"t": 0.0, "referee": "s"}]})";
  const Scenario s = load(dir.path() / "s.json");
  int completed = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    bool passed = false, received = false;
    for (const Json& f : frames_of(s, seed)) {
      passed = passed || status_of(f, 1) == "succeeded";
      received = received || (passed && status_of(f, 2) == "succeeded");
    }
    if (received) ++completed;
  }
  EXPECT_GE(completed, 9);
}

}  // namespace
}  // namespace arena
