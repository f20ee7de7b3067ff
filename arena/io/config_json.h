// The match configuration (sim::WorldConfig and its parts) as JSON. JSON keys are the C++
// field names, units included (`latency_s`, `loss_rate`); each struct's field list is written
// once in config_json.cpp and serves both directions.
//
// from_json() is an override: it reads only the keys the object names and keeps every other
// field as it was (the defaults, or a base config), so a scenario's `config` object can say
// just {"radio": {"loss_rate": 0.1}}; nested objects override the same way, while an array
// (a vector such as camera.patterns.yellow.slots) replaces the whole vector. Fixed arrays by team
// or by paint are objects keyed by name (camera.models.blue, camera.paints.orange); enums are
// names ("yellow", "light_green"). Unknown keys and wrong types are InputErrors that name
// the file and key. After reading, the resolved config is validated as a whole (cross-field
// rules such as "camera.frame_hz divides physics.physics_hz"), and a bad value is an InputError
// naming the key, even when the key was left at its default and a neighbour made it invalid.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "arena/io/json_reader.h"
#include "sim/world.h"

namespace arena {

// A config value that is not allowed: the key below the config's root and why.
struct ConfigProblem {
  std::string key;  // e.g. "radio.loss_rate"
  std::string message;
};

Json to_json(const sim::wire::FieldGeometry& field);
Json to_json(const sim::PhysicsConfig& physics);
Json to_json(const sim::CameraConfig& camera);
Json to_json(const sim::RobotConfig& robot);
Json to_json(const sim::BallConfig& ball);
Json to_json(const sim::RadioConfig& radio);
Json to_json(const sim::RefereeConfig& referee);
// A camera model alone (a team's estimated calibration in the log header).
Json to_json(const sim::wire::CameraModel& model);
// Every field of the resolved config, for the match log header.
Json to_json(const sim::WorldConfig& config);

// Overrides the fields of `config` that the reader's object names, then validates the result;
// throws InputError naming the file and key.
void from_json(JsonReader& reader, sim::WorldConfig& config);
// Overrides the fields of `model` that the reader's object names; unknown keys are errors.
void from_json(JsonReader& reader, sim::wire::CameraModel& model);

// The first value of a resolved config that is not allowed, if any.
std::optional<ConfigProblem> validate(const sim::WorldConfig& config);

// The first fault time of `faults` later than `end_s`, the end of the run (a scenario's
// duration_s, a match's longest duration): a fault that can never happen is a mistake.
std::optional<ConfigProblem> validate_fault_times(const sim::FaultConfig& faults, double end_s);
Json to_json(const sim::FaultConfig& faults);
// "dead" / "spin" / "drift".
std::string_view robot_fault_kind_name(sim::RobotFaultKind kind);
std::optional<sim::RobotFaultKind> robot_fault_kind_from_string(std::string_view name);

// "yellow" / "blue".
std::optional<sim::wire::TeamColour> team_colour_from_string(std::string_view name);

}  // namespace arena
