// The "perception" key of the match config; see perception_config.h.
#include "arena/io/perception_config.h"

#include <cmath>
#include <string>

namespace arena {

namespace {

constexpr double kMaxSigma = 1.0;  // metres or radians: beyond this nothing is perceived at all

std::optional<PerceptionMode> mode_from_string(std::string_view name) {
  if (name == "pixels") return PerceptionMode::kPixels;
  if (name == "detections") return PerceptionMode::kDetections;
  return std::nullopt;
}

PerceptionMode read_mode(JsonReader& reader, std::string_view key, const Json& value) {
  const auto mode = value.is_string() ? mode_from_string(value.get<std::string>()) : std::nullopt;
  if (!mode) reader.fail(key, "expected \"pixels\" or \"detections\", got " + describe_json(value));
  return *mode;
}

void read_noise(JsonReader reader, sim::DetectionNoise& noise) {
  reader.read("ball_sigma_m", noise.ball_sigma_m);
  reader.read("robot_sigma_m", noise.robot_sigma_m);
  reader.read("robot_theta_sigma_rad", noise.robot_theta_sigma_rad);
  reader.finish();
}

void read_object(JsonReader reader, PerceptionConfig& perception) {
  if (reader.has("mode")) perception.mode = read_mode(reader, "mode", reader.raw("mode"));
  read_noise(reader.object("detection_noise"), perception.detection_noise);
  reader.finish();
}

}  // namespace

sim::CameraOutput camera_output(PerceptionMode mode) {
  return mode == PerceptionMode::kPixels ? sim::CameraOutput::kPixels
                                         : sim::CameraOutput::kDetections;
}

std::string_view to_string(PerceptionMode mode) {
  return mode == PerceptionMode::kPixels ? "pixels" : "detections";
}

Json to_json(const PerceptionConfig& p) {
  Json noise = Json::object();
  noise["ball_sigma_m"] = p.detection_noise.ball_sigma_m;
  noise["robot_sigma_m"] = p.detection_noise.robot_sigma_m;
  noise["robot_theta_sigma_rad"] = p.detection_noise.robot_theta_sigma_rad;
  Json j = Json::object();
  j["mode"] = std::string(to_string(p.mode));
  j["detection_noise"] = std::move(noise);
  return j;
}

void read_perception(JsonReader& config, PerceptionConfig& perception) {
  if (!config.has("perception")) return;
  const Json& value = config.raw("perception");
  if (value.is_object()) {
    read_object(JsonReader(value, config.file(), config.key_path("perception")), perception);
  } else if (value.is_string()) {
    perception.mode = read_mode(config, "perception", value);
  } else {
    config.fail("perception",
                "expected \"pixels\", \"detections\" or an object {mode, detection_noise}, got " +
                    describe_json(value));
  }
  if (const auto problem = validate(perception)) {
    config.fail("perception." + problem->key, problem->message);
  }
}

std::optional<ConfigProblem> validate(const PerceptionConfig& p) {
  const sim::DetectionNoise& n = p.detection_noise;
  const std::pair<const char*, double> sigmas[] = {
      {"detection_noise.ball_sigma_m", n.ball_sigma_m},
      {"detection_noise.robot_sigma_m", n.robot_sigma_m},
      {"detection_noise.robot_theta_sigma_rad", n.robot_theta_sigma_rad}};
  for (const auto& [key, sigma] : sigmas) {
    if (!(std::isfinite(sigma) && sigma >= 0 && sigma <= kMaxSigma)) {
      return ConfigProblem{
          key, "must be in [0, " + format_number(kMaxSigma) + "], got " + format_number(sigma)};
    }
  }
  return std::nullopt;
}

Json to_json(const sim::WorldConfig& config, const PerceptionConfig& perception) {
  Json j = to_json(config);
  j["perception"] = to_json(perception);
  return j;
}

}  // namespace arena
