// The match config as JSON: every field of every struct is written (checked against the number
// of fields of the aggregate, so a field added in sim/ without a key here fails this test), the
// round trip is exact, an override changes only the keys it names, and validation names the key.
#include "arena/io/config_json.h"

#include <gtest/gtest.h>

#include <cstddef>
#include <string>

namespace arena {
namespace {

// The number of fields of an aggregate: the most initialisers T{...} accepts (the technique of
// Boost.PFR). AnyField converts to any field type, so brace elision never applies.
struct AnyField {
  template <typename T>
  operator T() const;
};

template <typename T, typename... Fields>
constexpr std::size_t field_count() {
  if constexpr (requires { T{Fields{}..., AnyField{}}; }) {
    return field_count<T, Fields..., AnyField>();
  } else {
    return sizeof...(Fields);
  }
}

TEST(ConfigJsonTest, EveryFieldOfEveryStructHasAKey) {
  EXPECT_EQ(to_json(sim::wire::FieldGeometry{}).size(), field_count<sim::wire::FieldGeometry>());
  EXPECT_EQ(to_json(sim::PhysicsConfig{}).size(), field_count<sim::PhysicsConfig>());
  EXPECT_EQ(to_json(sim::CameraConfig{}).size(), field_count<sim::CameraConfig>());
  EXPECT_EQ(to_json(sim::RobotConfig{}).size(), field_count<sim::RobotConfig>());
  EXPECT_EQ(to_json(sim::BallConfig{}).size(), field_count<sim::BallConfig>());
  EXPECT_EQ(to_json(sim::RadioConfig{}).size(), field_count<sim::RadioConfig>());
  EXPECT_EQ(to_json(sim::RefereeConfig{}).size(), field_count<sim::RefereeConfig>());
  // "faults" is written only when a fault is configured (fault_config.h), so that a match
  // without faults logs the header it always did.
  EXPECT_EQ(to_json(sim::WorldConfig{}).size(), field_count<sim::WorldConfig>() - 1);
  sim::WorldConfig faulty;
  faulty.faults.robots.push_back({});
  EXPECT_EQ(to_json(faulty).size(), field_count<sim::WorldConfig>());
  EXPECT_EQ(to_json(faulty.faults).size(), field_count<sim::FaultConfig>());
  EXPECT_EQ(to_json(faulty).at("faults").at("robots").at(0).size(), field_count<sim::RobotFault>());
  // The parts of the camera config, one level down.
  const Json camera = to_json(sim::CameraConfig{});
  EXPECT_EQ(camera.at("models").at("blue").size(), field_count<sim::wire::CameraModel>());
  EXPECT_EQ(camera.at("models").at("blue").at("position_m").size(), field_count<sim::wire::Vec3>());
  EXPECT_EQ(camera.at("paints").at("orange").size(), field_count<sim::Yuv>());
  EXPECT_EQ(camera.at("paints").size(), static_cast<std::size_t>(sim::wire::kPaintCount));
  EXPECT_EQ(camera.at("patterns").at("yellow").size(), field_count<sim::wire::PatternSet>());
  EXPECT_EQ(camera.at("patterns").at("yellow").at("slots")[0].size(),
            field_count<sim::wire::MarkerSlot>());
}

TEST(ConfigJsonTest, KeysAreTheFieldNamesWithUnits) {
  const Json j = to_json(sim::WorldConfig{});
  EXPECT_EQ(j.at("radio").at("latency_s").get<double>(), 0.015);
  EXPECT_EQ(j.at("physics").at("physics_hz").get<int>(), 240);
  EXPECT_EQ(j.at("referee").at("first_kickoff").get<std::string>(), "yellow");
  EXPECT_EQ(j.at("robots_per_team").get<int>(), 5);
}

sim::WorldConfig read(const Json& j, sim::WorldConfig config = {}) {
  JsonReader reader(j, "in.json", "config");
  from_json(reader, config);
  return config;
}

std::string error_of(const Json& j) {
  try {
    read(j);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ConfigJsonTest, RoundTripIsExact) {
  sim::WorldConfig changed;
  changed.field.length_m = 3.0;
  changed.physics.physics_hz = 480;
  changed.camera.frame_hz = 60;
  changed.robot.max_speed_mps = 2.5;
  changed.ball.roll_ratio = 0.7;
  changed.radio.loss_rate = 0.25;
  changed.referee.first_kickoff = sim::wire::TeamColour::kBlue;
  changed.camera.models[1].focal_px = 600;
  changed.camera.models[0].position_m.z = 3.0;
  changed.camera.paints[2].u = 60;
  changed.camera.patterns[1].slots.pop_back();
  for (auto& paints : changed.camera.patterns[1].robots) paints.pop_back();
  changed.camera.patterns[1].robots.resize(4);  // two slots tell four ids apart
  changed.robots_per_team = 4;
  // Through text, as a log header would be read back.
  const Json j = Json::parse(to_json(changed).dump());
  EXPECT_EQ(read(j), changed);
}

TEST(ConfigJsonTest, CameraPartsOverrideByTeamAndPaintName) {
  const sim::WorldConfig c = read(Json::parse(R"({"camera": {
      "models": {"blue": {"focal_px": 590, "position_m": {"z": 3.2}}},
      "paints": {"orange": {"u": 50}},
      "patterns": {"yellow": {"robots": [["pink", "pink", "cyan"], ["cyan", "pink", "pink"],
                                         ["pink", "cyan", "pink"], ["cyan", "cyan", "pink"],
                                         ["pink", "pink", "pink"]]}}}})"));
  sim::WorldConfig expected;
  expected.camera.models[1].focal_px = 590;
  expected.camera.models[1].position_m.z = 3.2;
  expected.camera.paints[static_cast<int>(sim::wire::Paint::kOrange)].u = 50;
  using P = sim::wire::Paint;
  expected.camera.patterns[0].robots = {{P::kPink, P::kPink, P::kCyan},
                                        {P::kCyan, P::kPink, P::kPink},
                                        {P::kPink, P::kCyan, P::kPink},
                                        {P::kCyan, P::kCyan, P::kPink},
                                        {P::kPink, P::kPink, P::kPink}};
  EXPECT_EQ(c, expected);
}

TEST(ConfigJsonTest, CameraErrorsNameTheirKey) {
  EXPECT_EQ(error_of(Json::parse(R"({"camera": {"models": {"red": {}}}})")),
            "in.json: key 'config.camera.models.red': unknown key (expected one of: yellow, blue)");
  EXPECT_PRED2(
      [](const std::string& a, const std::string& b) { return a.find(b) == 0; },
      error_of(
          Json::parse(R"({"camera": {"patterns": {"blue": {"robots": [["pink", "mauve"]]}}}})")),
      "in.json: key 'config.camera.patterns.blue.robots[0][1]': expected a paint name (carpet,");
  EXPECT_EQ(error_of(Json::parse(R"({"camera": {"patterns": {"blue": {"robots": [["pink"]]}}}})")),
            "in.json: key 'config.camera.patterns.blue.robots': needs a pattern for each of the "
            "robots_per_team = 5 robots, got 1");
  EXPECT_EQ(
      error_of(Json::parse(R"({"robots_per_team": 2, "camera": {"patterns": {"blue": {"robots":
                [["pink", "pink", "pink"], ["pink", "pink", "pink"]]}}}})")),
      "in.json: key 'config.camera.patterns.blue.robots[1]': has the same paints as robots[0]");
  EXPECT_EQ(error_of(Json::parse(
                R"({"camera": {"patterns": {"yellow": {"slots": [{"offset_m": {"x": 0.03}}]}}}})")),
            "in.json: key 'config.camera.patterns.yellow.robots[0]': needs one paint per slot (1), "
            "got 3");
  EXPECT_EQ(error_of(Json::parse(R"({"camera": {"paints": {"white": {"y": 300}}}})")),
            "in.json: key 'config.camera.paints.white.y': must be in [0, 255], got 300");
  EXPECT_EQ(error_of(Json::parse(R"({"camera": {"drop_rate": 2}})")),
            "in.json: key 'config.camera.drop_rate': must be in [0, 1], got 2");
  EXPECT_EQ(error_of(Json::parse(R"({"camera": {"patterns": {"yellow": {"slots": 3}}}})")),
            "in.json: key 'config.camera.patterns.yellow.slots': expected an array, got integer 3");
}

TEST(ConfigJsonTest, OverrideChangesOnlyTheNamedKeys) {
  const sim::WorldConfig c =
      read(Json::parse(R"({"radio": {"loss_rate": 0.1}, "robots_per_team": 3})"));
  sim::WorldConfig expected;
  expected.radio.loss_rate = 0.1;
  expected.robots_per_team = 3;
  EXPECT_EQ(c, expected);
}

TEST(ConfigJsonTest, UnknownKeysAndWrongTypesNameTheKey) {
  EXPECT_EQ(
      error_of(Json::parse(R"({"radio": {"loss": 0.1}})")),
      "in.json: key 'config.radio.loss': unknown key (expected one of: latency_s, loss_rate)");
  EXPECT_EQ(error_of(Json::parse(R"({"physics": {"physics_hz": "240"}})")),
            "in.json: key 'config.physics.physics_hz': expected an integer, got string \"240\"");
  EXPECT_EQ(error_of(Json::parse(R"({"referee": {"first_kickoff": "red"}})")),
            "in.json: key 'config.referee.first_kickoff': expected \"yellow\" or \"blue\", got "
            "string \"red\"");
  EXPECT_EQ(error_of(Json::parse(R"({"camera": 30})")),
            "in.json: key 'config.camera': expected an object, got integer 30");
}

TEST(ConfigJsonTest, InvalidValuesNameTheKey) {
  EXPECT_EQ(error_of(Json::parse(R"({"radio": {"loss_rate": 1.5}})")),
            "in.json: key 'config.radio.loss_rate': must be in [0, 1], got 1.5");
  EXPECT_EQ(error_of(Json::parse(R"({"physics": {"physics_hz": 100}})")),
            "in.json: key 'config.camera.frame_hz': must divide physics.physics_hz (100), got 30");
  EXPECT_EQ(error_of(Json::parse(R"({"ball": {"mass_kg": 0}})")),
            "in.json: key 'config.ball.mass_kg': must be in (0, 1000], got 0");
  EXPECT_EQ(
      error_of(Json::parse(R"({"field": {"goal_width_m": 3}})")),
      "in.json: key 'config.field.goal_width_m': must be less than field.width_m (2.3), got 3");
  EXPECT_EQ(error_of(Json::parse(R"({"robots_per_team": 2, "referee": {"goalie_id_blue": 4}})")),
            "in.json: key 'config.referee.goalie_id_blue': must be in [0, 1], got 4");
  EXPECT_EQ(error_of(Json::parse(R"({"radio": {"latency_s": -0.01}})")),
            "in.json: key 'config.radio.latency_s': must be in [0, 60], got -0.01");
}

TEST(ConfigJsonTest, DefaultsAreValid) {
  EXPECT_FALSE(validate(sim::WorldConfig{}).has_value());
}

}  // namespace
}  // namespace arena
