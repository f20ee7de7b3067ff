// The "perception" key of the match config and the scenario's team setups: the
// string shorthand and the object form, defaults, the resolved object in the log
// header, and bad values reported with the file and key.
#include <gtest/gtest.h>

#include "arena/io/perception_config.h"
#include "arena/run/scenario.h"
#include "temp_dir.h"

namespace arena {
namespace {

using arena::testing::contains;

Scenario parse_ok(const std::string& config) {
  const std::string text = R"({"name": "p", "duration_s": 1, "config": )" + config + "}";
  const Result<Scenario> r = parse_scenario(text, "test.json");
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().what());
  return r.ok() ? r.value() : Scenario{};
}

std::string error_of(const std::string& config) {
  const std::string text = R"({"name": "p", "duration_s": 1, "config": )" + config + "}";
  const Result<Scenario> r = parse_scenario(text, "test.json");
  return r.ok() ? "" : r.error().what();
}

TEST(PerceptionConfigTest, PixelsByDefault) {
  const Scenario s = parse_ok("{}");
  EXPECT_EQ(s.perception.mode, PerceptionMode::kPixels);
  EXPECT_EQ(s.perception.detection_noise, sim::DetectionNoise{});
}

TEST(PerceptionConfigTest, StringShorthandAndObjectForm) {
  EXPECT_EQ(parse_ok(R"({"perception": "detections"})").perception.mode,
            PerceptionMode::kDetections);
  EXPECT_EQ(parse_ok(R"({"perception": "pixels"})").perception.mode, PerceptionMode::kPixels);
  const Scenario s = parse_ok(R"({"perception": {"mode": "detections",
      "detection_noise": {"ball_sigma_m": 0.003, "robot_theta_sigma_rad": 0.02}},
      "radio": {"loss_rate": 0}})");
  EXPECT_EQ(s.perception.mode, PerceptionMode::kDetections);
  EXPECT_EQ(s.perception.detection_noise.ball_sigma_m, 0.003);
  EXPECT_EQ(s.perception.detection_noise.robot_sigma_m, sim::DetectionNoise{}.robot_sigma_m);
  EXPECT_EQ(s.perception.detection_noise.robot_theta_sigma_rad, 0.02);
  EXPECT_EQ(s.config.radio.loss_rate, 0.0) << "the rest of the config is read as before";
  EXPECT_EQ(parse_ok(R"({"perception": {}})").perception, PerceptionConfig{});
}

TEST(PerceptionConfigTest, ToJsonWritesTheResolvedObject) {
  PerceptionConfig p;
  p.mode = PerceptionMode::kDetections;
  p.detection_noise.robot_sigma_m = 0.002;
  EXPECT_EQ(to_json(p), Json::parse(R"({"mode": "detections", "detection_noise":
      {"ball_sigma_m": 0.0014, "robot_sigma_m": 0.002, "robot_theta_sigma_rad": 0.01}})"));
}

TEST(PerceptionConfigTest, BadValuesNameTheKey) {
  EXPECT_EQ(error_of(R"({"perception": "pixel"})"),
            "test.json: key 'config.perception': expected \"pixels\" or \"detections\", got "
            "string \"pixel\"");
  EXPECT_EQ(error_of(R"({"perception": 3})"),
            "test.json: key 'config.perception': expected \"pixels\", \"detections\" or an object "
            "{mode, detection_noise}, got integer 3");
  EXPECT_EQ(error_of(R"({"perception": {"mode": true}})"),
            "test.json: key 'config.perception.mode': expected \"pixels\" or \"detections\", got "
            "boolean");
  EXPECT_PRED2(contains, error_of(R"({"perception": {"mdoe": "pixels"}})"),
               "test.json: key 'config.perception.mdoe': unknown key");
  EXPECT_PRED2(contains, error_of(R"({"perception": {"detection_noise": {"ball_sigma": 0.1}}})"),
               "test.json: key 'config.perception.detection_noise.ball_sigma': unknown key");
  EXPECT_EQ(error_of(R"({"perception": {"detection_noise": {"robot_sigma_m": -0.001}}})"),
            "test.json: key 'config.perception.detection_noise.robot_sigma_m': must be in [0, 1], "
            "got -0.001");
  EXPECT_EQ(error_of(R"({"perception": {"detection_noise": {"ball_sigma_m": "big"}}})"),
            "test.json: key 'config.perception.detection_noise.ball_sigma_m': expected a number, "
            "got string \"big\"");
}

TEST(PerceptionConfigTest, UnknownConfigKeysStillListPerception) {
  EXPECT_PRED2(contains, error_of(R"({"perceptoin": "pixels"})"),
               "test.json: key 'config.perceptoin': unknown key (expected one of: perception, ");
}

TEST(PerceptionConfigTest, TeamSetups) {
  const Result<Scenario> r = parse_scenario(
      R"({"name": "t", "duration_s": 1, "teams": {"yellow": "idle", "blue": "none"}})", "t.json");
  ASSERT_TRUE(r.ok()) << r.error().what();
  EXPECT_EQ(r.value().teams.yellow.kind, TeamSetup::Kind::kIdle);
  EXPECT_TRUE(r.value().teams.yellow.has_team());
  EXPECT_FALSE(r.value().teams.of(sim::wire::TeamColour::kBlue).has_team());
  EXPECT_EQ(to_json(r.value().teams.yellow), "idle");
  const Result<Scenario> bad =
      parse_scenario(R"({"name": "t", "duration_s": 1, "teams": {"blue": 1}})", "t.json");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(std::string(bad.error().what()),
            "t.json: key 'teams.blue': expected \"none\", \"idle\", a team config file or a "
            "team config object, got integer 1");
}

}  // namespace
}  // namespace arena
