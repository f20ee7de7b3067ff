// How the teams perceive, the "perception" key of the match config:
//
//   "perception": "pixels"                        the default: rendered camera frames, the
//                                                 team's own vision (CMVision) and tracking
//   "perception": "detections"                    the reduced mode: no rendering and no vision;
//                                                 each team's tracking gets sim::DetectionCamera
//                                                 detections (Gaussian noise, the same latency,
//                                                 drops and ball occlusion)
//   "perception": {"mode": "detections",
//                  "detection_noise": {"ball_sigma_m": 0.0014, "robot_sigma_m": 0.0013,
//                                      "robot_theta_sigma_rad": 0.01}}
//
// The string is shorthand for {"mode": ...}; in the object every key is optional (defaults as
// above) and detection_noise may be given in either mode (it is used only by "detections").
// Like the rest of the config it is an override, read strictly, and the log header writes the
// resolved object form. It lives beside sim::WorldConfig rather than in it: the world does not
// care how a team perceives, the arena does.
#pragma once

#include <optional>
#include <string_view>

#include "arena/io/config_json.h"
#include "arena/io/json_reader.h"
#include "sim/camera_link.h"
#include "sim/detection_camera.h"
#include "sim/world.h"

namespace arena {

enum class PerceptionMode { kPixels, kDetections };

struct PerceptionConfig {
  PerceptionMode mode = PerceptionMode::kPixels;
  sim::DetectionNoise detection_noise;  // sim defaults: 1.4 mm, 1.3 mm, 0.01 rad
  bool operator==(const PerceptionConfig&) const = default;
};

// What the team's camera delivers in this mode: pixels, or detections.
sim::CameraOutput camera_output(PerceptionMode mode);
// "pixels" / "detections".
std::string_view to_string(PerceptionMode mode);
Json to_json(const PerceptionConfig& perception);
// The config as the log header writes it: sim::WorldConfig's fields and "perception".
Json to_json(const sim::WorldConfig& config, const PerceptionConfig& perception);

// Overrides `perception` from the key "perception" of the reader's object (the scenario's
// "config"), if present, and validates it; throws InputError naming the key
// ("config.perception.detection_noise.ball_sigma_m").
void read_perception(JsonReader& config, PerceptionConfig& perception);

// The first value that is not allowed, its key below "perception".
std::optional<ConfigProblem> validate(const PerceptionConfig& perception);

}  // namespace arena
