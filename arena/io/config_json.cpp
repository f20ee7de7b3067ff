// The field lists of the config structs, read and written by two visitors, and the validation
// rules of a resolved config; see config_json.h.
#include "arena/io/config_json.h"

#include <array>
#include <cmath>
#include <sstream>
#include <string_view>
#include <type_traits>
#include <vector>

#include "arena/io/bounds.h"

namespace arena {

namespace {

using sim::wire::TeamColour;

// One field list per struct, in the order of its header; a visitor is called as v(key, field),
// or v(key, array, names) for a fixed array indexed by team or by paint.
constexpr std::array<std::string_view, 2> kTeamKeys = {"yellow", "blue"};  // by wire::index()

template <typename V>
void fields(V& v, sim::wire::Vec2& c) {
  v("x", c.x);
  v("y", c.y);
}

template <typename V>
void fields(V& v, sim::wire::Vec3& c) {
  v("x", c.x);
  v("y", c.y);
  v("z", c.z);
}

template <typename V>
void fields(V& v, sim::wire::FieldGeometry& c) {
  v("length_m", c.length_m);
  v("width_m", c.width_m);
  v("goal_width_m", c.goal_width_m);
  v("goal_depth_m", c.goal_depth_m);
  v("goal_wall_thickness_m", c.goal_wall_thickness_m);
  v("wall_thickness_m", c.wall_thickness_m);
  v("wall_height_m", c.wall_height_m);
  v("goal_height_m", c.goal_height_m);
  v("line_width_m", c.line_width_m);
  v("centre_circle_radius_m", c.centre_circle_radius_m);
  v("defense_area_depth_m", c.defense_area_depth_m);
  v("defense_area_width_m", c.defense_area_width_m);
  v("penalty_mark_distance_m", c.penalty_mark_distance_m);
}

template <typename V>
void fields(V& v, sim::PhysicsConfig& c) {
  v("physics_hz", c.physics_hz);
  v("velocity_iterations", c.velocity_iterations);
  v("position_iterations", c.position_iterations);
  v("wall_friction", c.wall_friction);
}

template <typename V>
void fields(V& v, sim::wire::CameraModel& c) {
  v("width_px", c.width_px);
  v("height_px", c.height_px);
  v("position_m", c.position_m);
  v("rx_rad", c.rx_rad);
  v("ry_rad", c.ry_rad);
  v("rz_rad", c.rz_rad);
  v("focal_px", c.focal_px);
  v("cx_px", c.cx_px);
  v("cy_px", c.cy_px);
  v("k1", c.k1);
}

template <typename V>
void fields(V& v, sim::Yuv& c) {
  v("y", c.y);
  v("u", c.u);
  v("v", c.v);
}

template <typename V>
void fields(V& v, sim::wire::MarkerSlot& c) {
  v("offset_m", c.offset_m);
  v("radius_m", c.radius_m);
}

template <typename V>
void fields(V& v, sim::wire::PatternSet& c) {
  v("centre_radius_m", c.centre_radius_m);
  v("slots", c.slots);
  v("robots", c.robots);
}

template <typename V>
void fields(V& v, sim::CameraConfig& c) {
  v("frame_hz", c.frame_hz);
  v("latency_s", c.latency_s);
  v("drop_rate", c.drop_rate);
  v("models", c.models, kTeamKeys);
  v("noise_y_sigma", c.noise_y_sigma);
  v("noise_uv_sigma", c.noise_uv_sigma);
  v("illumination_gradient", c.illumination_gradient);
  v("brightness_jitter_sigma", c.brightness_jitter_sigma);
  v("exposure_s", c.exposure_s);
  v("paints", c.paints, sim::wire::kPaintNames);
  v("patterns", c.patterns, kTeamKeys);
}

template <typename V>
void fields(V& v, sim::RobotConfig& c) {
  v("radius_m", c.radius_m);
  v("height_m", c.height_m);
  v("front_distance_m", c.front_distance_m);
  v("mass_kg", c.mass_kg);
  v("max_speed_mps", c.max_speed_mps);
  v("max_accel_mps2", c.max_accel_mps2);
  v("max_omega_radps", c.max_omega_radps);
  v("max_alpha_radps2", c.max_alpha_radps2);
  v("kick_speed_max_mps", c.kick_speed_max_mps);
  v("kick_recharge_s", c.kick_recharge_s);
  v("kick_reach_m", c.kick_reach_m);
  v("dribbler_max_force_n", c.dribbler_max_force_n);
  v("dribbler_reach_m", c.dribbler_reach_m);
  v("dribbler_hold_time_s", c.dribbler_hold_time_s);
  v("housing_length_m", c.housing_length_m);
  v("housing_bottom_m", c.housing_bottom_m);
  v("housing_top_m", c.housing_top_m);
  v("watchdog_s", c.watchdog_s);
  v("friction", c.friction);
}

template <typename V>
void fields(V& v, sim::BallConfig& c) {
  v("mass_kg", c.mass_kg);
  v("radius_m", c.radius_m);
  v("slide_decel_mps2", c.slide_decel_mps2);
  v("roll_decel_mps2", c.roll_decel_mps2);
  v("roll_ratio", c.roll_ratio);
  v("restitution", c.restitution);
  v("restitution_threshold_mps", c.restitution_threshold_mps);
  v("friction", c.friction);
}

template <typename V>
void fields(V& v, sim::RadioConfig& c) {
  v("latency_s", c.latency_s);
  v("loss_rate", c.loss_rate);
}

template <typename V>
void fields(V& v, sim::RefereeConfig& c) {
  v("half_duration_s", c.half_duration_s);
  v("half_time_break_s", c.half_time_break_s);
  v("latency_s", c.latency_s);
  v("first_kickoff", c.first_kickoff);
  v("goalie_id_yellow", c.goalie_id_yellow);
  v("goalie_id_blue", c.goalie_id_blue);
  v("restart_delay_s", c.restart_delay_s);
  v("ready_timeout_s", c.ready_timeout_s);
  v("restart_timeout_s", c.restart_timeout_s);
  v("stuck_time_s", c.stuck_time_s);
  v("stuck_distance_m", c.stuck_distance_m);
  v("stuck_wall_margin_m", c.stuck_wall_margin_m);
  v("stuck_robot_distance_m", c.stuck_robot_distance_m);
  v("ball_in_play_distance_m", c.ball_in_play_distance_m);
  v("placement_wall_margin_m", c.placement_wall_margin_m);
  v("placement_defense_margin_m", c.placement_defense_margin_m);
  v("stop_distance_m", c.stop_distance_m);
  v("placed_speed_mps", c.placed_speed_mps);
  v("penalty_clearance_m", c.penalty_clearance_m);
}

template <typename V>
void fields(V& v, sim::CameraBlackout& c) {
  v("team", c.team);
  v("start_s", c.start_s);
  v("end_s", c.end_s);
}

template <typename V>
void fields(V& v, sim::FrameDropBurst& c) {
  v("team", c.team);
  v("start_s", c.start_s);
  v("end_s", c.end_s);
  v("drop_rate", c.drop_rate);
}

template <typename V>
void fields(V& v, sim::RadioBurst& c) {
  v("team", c.team);
  v("start_s", c.start_s);
  v("end_s", c.end_s);
  v("good_loss_rate", c.good_loss_rate);
  v("bad_loss_rate", c.bad_loss_rate);
  v("mean_good_s", c.mean_good_s);
  v("mean_bad_s", c.mean_bad_s);
}

template <typename V>
void fields(V& v, sim::RobotFault& c) {
  v("team", c.team);
  v("id", c.id);
  v("t_s", c.t_s);
  v("kind", c.kind);
  v("spin_radps", c.spin_radps);
  v("drift_mps", c.drift_mps);
}

template <typename V>
void fields(V& v, sim::CameraBump& c) {
  v("team", c.team);
  v("t_s", c.t_s);
  v("dx_m", c.dx_m);
  v("dy_m", c.dy_m);
  v("dz_m", c.dz_m);
  v("drx_rad", c.drx_rad);
  v("dry_rad", c.dry_rad);
  v("drz_rad", c.drz_rad);
}

template <typename V>
void fields(V& v, sim::RefereeLinkFault& c) {
  v("start_s", c.start_s);
  v("end_s", c.end_s);
  v("delay_s", c.delay_s);
  v("loss_rate", c.loss_rate);
  v("repeat_rate", c.repeat_rate);
}

template <typename V>
void fields(V& v, sim::FaultConfig& c) {
  v("camera_blackouts", c.camera_blackouts);
  v("frame_drops", c.frame_drops);
  v("radio_bursts", c.radio_bursts);
  v("robots", c.robots);
  v("camera_bumps", c.camera_bumps);
  v("referee", c.referee);
}

// "faults" is not in this list: the header writes it only when a fault is configured, so that a
// match without faults logs exactly what it logged before faults existed (to_json, from_json).
template <typename V>
void fields(V& v, sim::WorldConfig& c) {
  v("field", c.field);
  v("physics", c.physics);
  v("camera", c.camera);
  v("robot", c.robot);
  v("ball", c.ball);
  v("radio", c.radio);
  v("referee", c.referee);
  v("robots_per_team", c.robots_per_team);
}

template <typename T>
struct IsVector : std::false_type {};
template <typename T>
struct IsVector<std::vector<T>> : std::true_type {};

// Writes each field into a JSON object: structs become objects, vectors arrays, enums names.
struct WriteVisitor {
  Json out = Json::object();

  template <typename T>
  static Json value_json(T& value) {
    if constexpr (std::is_same_v<T, TeamColour>) {
      return std::string(sim::wire::to_string(value));
    } else if constexpr (std::is_same_v<T, sim::RobotFaultKind>) {
      return std::string(robot_fault_kind_name(value));
    } else if constexpr (std::is_same_v<T, sim::wire::Paint>) {
      return std::string(sim::wire::to_string(value));
    } else if constexpr (IsVector<T>::value) {
      Json array = Json::array();
      for (auto& element : value) array.push_back(value_json(element));
      return array;
    } else if constexpr (std::is_class_v<T>) {
      WriteVisitor child;
      fields(child, value);
      return std::move(child.out);
    } else {
      return value;
    }
  }

  template <typename T>
  void operator()(const char* key, T& value) {
    out[key] = value_json(value);
  }
  template <typename T, std::size_t N>
  void operator()(const char* key, std::array<T, N>& values,
                  const std::array<std::string_view, N>& names) {
    Json object = Json::object();
    for (std::size_t i = 0; i < N; ++i) object[std::string(names[i])] = value_json(values[i]);
    out[key] = std::move(object);
  }
};

// Reads the fields an object names, strictly. A nested struct is an override too (only the
// keys given change); a vector is replaced as a whole by the array given, its structs starting
// from their defaults.
struct ReadVisitor {
  JsonReader& reader;

  template <typename T>
  void operator()(const char* key, T& value) {
    if constexpr (std::is_arithmetic_v<T>) {
      reader.read(key, value);
    } else if (reader.has(key)) {
      read_value(reader.raw(key), key, value);
    }
  }
  template <typename T, std::size_t N>
  void operator()(const char* key, std::array<T, N>& values,
                  const std::array<std::string_view, N>& names) {
    JsonReader child = reader.object(key);
    ReadVisitor visitor{child};
    for (std::size_t i = 0; i < N; ++i) visitor(std::string(names[i]).c_str(), values[i]);
    child.finish();
  }

  // `json` is the value at `key` (a key or an array index below the reader's object).
  template <typename T>
  void read_value(const Json& json, const std::string& key, T& value) {
    if constexpr (std::is_same_v<T, TeamColour>) {
      const auto colour =
          json.is_string() ? team_colour_from_string(json.get<std::string>()) : std::nullopt;
      if (!colour) reader.fail(key, "expected \"yellow\" or \"blue\", got " + describe_json(json));
      value = *colour;
    } else if constexpr (std::is_same_v<T, sim::RobotFaultKind>) {
      const auto kind =
          json.is_string() ? robot_fault_kind_from_string(json.get<std::string>()) : std::nullopt;
      if (!kind) {
        reader.fail(key, "expected \"dead\", \"spin\" or \"drift\", got " + describe_json(json));
      }
      value = *kind;
    } else if constexpr (std::is_same_v<T, sim::wire::Paint>) {
      const auto paint =
          json.is_string() ? sim::wire::paint_from_string(json.get<std::string>()) : std::nullopt;
      if (!paint) {
        reader.fail(key,
                    "expected a paint name (" + paint_list() + "), got " + describe_json(json));
      }
      value = *paint;
    } else if constexpr (IsVector<T>::value) {
      if (!json.is_array()) reader.fail(key, "expected an array, got " + describe_json(json));
      T elements(json.size());
      for (std::size_t i = 0; i < json.size(); ++i) {
        read_value(json[i], key + "[" + std::to_string(i) + "]", elements[i]);
      }
      value = std::move(elements);
    } else {
      static_assert(std::is_class_v<T>, "numbers are read by JsonReader::read");
      JsonReader child(json, reader.file(), reader.key_path(key));
      ReadVisitor visitor{child};
      fields(visitor, value);
      child.finish();
    }
  }

  static std::string paint_list() {
    std::string list;
    for (std::string_view name : sim::wire::kPaintNames) {
      list += (list.empty() ? "" : ", ") + std::string(name);
    }
    return list;
  }
};

template <typename T>
Json write(T config) {
  WriteVisitor visitor;
  fields(visitor, config);
  return std::move(visitor.out);
}

// Collects the first problem; later checks are skipped once one is found.
class Checker {
 public:
  void above(const std::string& key, double v, double lo) {
    check(std::isfinite(v) && v > lo, key,
          "must be greater than " + format_number(lo) + ", got " + format_number(v));
  }
  void at_least(const std::string& key, double v, double lo) {
    check(std::isfinite(v) && v >= lo, key,
          "must be at least " + format_number(lo) + ", got " + format_number(v));
  }
  void within(const std::string& key, double v, double lo, double hi) {
    check(std::isfinite(v) && v >= lo && v <= hi, key,
          "must be in [" + format_number(lo) + ", " + format_number(hi) + "], got " +
              format_number(v));
  }
  // A value against its bound (arena/io/bounds.h), with the bound's message.
  void in(const std::string& key, double v, const bounds::Range& range) {
    if (const auto why = bounds::out_of_range(v, range)) check(false, key, *why);
  }
  void check(bool ok, const std::string& key, const std::string& message) {
    if (!ok && !problem_) problem_ = ConfigProblem{key, message};
  }
  const std::optional<ConfigProblem>& problem() const { return problem_; }

 private:
  std::optional<ConfigProblem> problem_;
};

void check_field(Checker& c, const sim::wire::FieldGeometry& f) {
  const Json lengths = to_json(f);  // every length of the field must be positive
  for (const auto& item : lengths.items())
    c.in("field." + item.key(), item.value().get<double>(),
         bounds::positive_up_to(bounds::kMaxLengthM));
  c.check(f.goal_width_m < f.width_m, "field.goal_width_m",
          "must be less than field.width_m (" + format_number(f.width_m) + "), got " +
              format_number(f.goal_width_m));
  c.check(f.defense_area_width_m <= f.width_m, "field.defense_area_width_m",
          "must not exceed field.width_m (" + format_number(f.width_m) + "), got " +
              format_number(f.defense_area_width_m));
  c.check(f.defense_area_depth_m < f.half_length(), "field.defense_area_depth_m",
          "must be less than half of field.length_m, got " + format_number(f.defense_area_depth_m));
  c.check(
      f.penalty_mark_distance_m < f.half_length(), "field.penalty_mark_distance_m",
      "must be less than half of field.length_m, got " + format_number(f.penalty_mark_distance_m));
  c.check(f.centre_circle_radius_m < std::min(f.half_length(), f.half_width()),
          "field.centre_circle_radius_m",
          "must fit inside the field, got " + format_number(f.centre_circle_radius_m));
}

void check_physics(Checker& c, const sim::PhysicsConfig& p) {
  c.within("physics.physics_hz", p.physics_hz, 1, bounds::kMaxPhysicsHz);
  c.within("physics.velocity_iterations", p.velocity_iterations, 1, 1000);
  c.within("physics.position_iterations", p.position_iterations, 1, 1000);
  c.in("physics.wall_friction", p.wall_friction, bounds::up_to(bounds::kMaxFriction));
}

// The camera model's bounds: an image and focal length far beyond any camera, a radial distortion
// far beyond any lens (the default wide lens has k1 = -0.06).
constexpr double kMaxPixels = 1e6;
constexpr double kMaxRotationRad = 10.0;  // more than a turn and a half either way
constexpr double kMaxDistortion = 100.0;

void check_camera_model(Checker& c, const std::string& key, const sim::wire::CameraModel& m) {
  c.within(key + ".width_px", m.width_px, 2, 10000);
  c.within(key + ".height_px", m.height_px, 2, 10000);
  c.in(key + ".position_m.z", m.position_m.z, bounds::positive_up_to(bounds::kMaxLengthM));
  c.in(key + ".focal_px", m.focal_px, bounds::positive_up_to(kMaxPixels));
  c.within(key + ".position_m.x", m.position_m.x, -bounds::kMaxLengthM, bounds::kMaxLengthM);
  c.within(key + ".position_m.y", m.position_m.y, -bounds::kMaxLengthM, bounds::kMaxLengthM);
  // A rotation beyond that is a unit mistake (degrees for radians).
  c.within(key + ".rx_rad", m.rx_rad, -kMaxRotationRad, kMaxRotationRad);
  c.within(key + ".ry_rad", m.ry_rad, -kMaxRotationRad, kMaxRotationRad);
  c.within(key + ".rz_rad", m.rz_rad, -kMaxRotationRad, kMaxRotationRad);
  c.within(key + ".cx_px", m.cx_px, -kMaxPixels, kMaxPixels);
  c.within(key + ".cy_px", m.cy_px, -kMaxPixels, kMaxPixels);
  c.within(key + ".k1", m.k1, -kMaxDistortion, kMaxDistortion);
}

// Every robot of a team needs a pattern with one paint per slot, and no two alike.
void check_patterns(Checker& c, const std::string& key, const sim::wire::PatternSet& p,
                    int robots_per_team) {
  c.in(key + ".centre_radius_m", p.centre_radius_m, bounds::positive_up_to(bounds::kMaxLengthM));
  for (std::size_t i = 0; i < p.slots.size(); ++i) {
    c.in(key + ".slots[" + std::to_string(i) + "].radius_m", p.slots[i].radius_m,
         bounds::positive_up_to(bounds::kMaxLengthM));
  }
  c.check(p.robots.size() >= static_cast<std::size_t>(robots_per_team), key + ".robots",
          "needs a pattern for each of the robots_per_team = " + std::to_string(robots_per_team) +
              " robots, got " + std::to_string(p.robots.size()));
  for (std::size_t id = 0; id < p.robots.size(); ++id) {
    const std::string robot = key + ".robots[" + std::to_string(id) + "]";
    c.check(p.robots[id].size() == p.slots.size(), robot,
            "needs one paint per slot (" + std::to_string(p.slots.size()) + "), got " +
                std::to_string(p.robots[id].size()));
    for (std::size_t other = 0; other < id; ++other) {
      c.check(p.robots[id] != p.robots[other], robot,
              "has the same paints as robots[" + std::to_string(other) + "]");
    }
  }
}

void check_camera(Checker& c, const sim::CameraConfig& cam, const sim::WorldConfig& w) {
  const int physics_hz = w.physics.physics_hz;
  c.within("camera.frame_hz", cam.frame_hz, 1, physics_hz);
  c.check(cam.frame_hz > 0 && physics_hz % cam.frame_hz == 0, "camera.frame_hz",
          "must divide physics.physics_hz (" + std::to_string(physics_hz) + "), got " +
              std::to_string(cam.frame_hz));
  c.in("camera.latency_s", cam.latency_s, bounds::latency_s());
  c.in("camera.drop_rate", cam.drop_rate, bounds::rate());
  for (const TeamColour team : sim::wire::kBothTeams) {
    const std::string name(kTeamKeys[sim::wire::index(team)]);
    check_camera_model(c, "camera.models." + name, cam.models[sim::wire::index(team)]);
    check_patterns(c, "camera.patterns." + name, cam.patterns[sim::wire::index(team)],
                   w.robots_per_team);
  }
  c.in("camera.noise_y_sigma", cam.noise_y_sigma, bounds::up_to(bounds::kMaxGreyLevels));
  c.in("camera.noise_uv_sigma", cam.noise_uv_sigma, bounds::up_to(bounds::kMaxGreyLevels));
  c.within("camera.illumination_gradient", cam.illumination_gradient, 0, 1);
  c.in("camera.brightness_jitter_sigma", cam.brightness_jitter_sigma,
       bounds::up_to(bounds::kMaxGreyLevels));
  c.in("camera.exposure_s", cam.exposure_s, bounds::optional_duration_s());
  for (std::size_t i = 0; i < cam.paints.size(); ++i) {
    const std::string key = "camera.paints." + std::string(sim::wire::kPaintNames[i]);
    c.within(key + ".y", cam.paints[i].y, 0, 255);
    c.within(key + ".u", cam.paints[i].u, 0, 255);
    c.within(key + ".v", cam.paints[i].v, 0, 255);
  }
}

void check_robot(Checker& c, const sim::RobotConfig& r) {
  c.in("robot.radius_m", r.radius_m, bounds::positive_up_to(bounds::kMaxLengthM));
  c.in("robot.height_m", r.height_m, bounds::positive_up_to(bounds::kMaxLengthM));
  c.within("robot.front_distance_m", r.front_distance_m, 0, r.radius_m);
  c.above("robot.front_distance_m", r.front_distance_m, 0);
  c.in("robot.mass_kg", r.mass_kg, bounds::positive_up_to(bounds::kMaxMassKg));
  c.in("robot.max_speed_mps", r.max_speed_mps, bounds::positive_up_to(bounds::kMaxSpeedMps));
  c.in("robot.max_accel_mps2", r.max_accel_mps2, bounds::positive_up_to(bounds::kMaxAccelMps2));
  c.in("robot.max_omega_radps", r.max_omega_radps, bounds::positive_up_to(bounds::kMaxOmegaRadps));
  c.in("robot.max_alpha_radps2", r.max_alpha_radps2,
       bounds::positive_up_to(bounds::kMaxAlphaRadps2));
  c.in("robot.kick_speed_max_mps", r.kick_speed_max_mps, bounds::up_to(bounds::kMaxSpeedMps));
  c.in("robot.kick_recharge_s", r.kick_recharge_s, bounds::optional_duration_s());
  c.in("robot.kick_reach_m", r.kick_reach_m, bounds::up_to(bounds::kMaxLengthM));
  c.in("robot.dribbler_max_force_n", r.dribbler_max_force_n, bounds::up_to(bounds::kMaxForceN));
  c.in("robot.dribbler_reach_m", r.dribbler_reach_m, bounds::up_to(bounds::kMaxLengthM));
  c.in("robot.dribbler_hold_time_s", r.dribbler_hold_time_s, bounds::positive_duration_s());
  c.in("robot.housing_length_m", r.housing_length_m, bounds::up_to(bounds::kMaxLengthM));
  c.in("robot.housing_bottom_m", r.housing_bottom_m, bounds::up_to(bounds::kMaxLengthM));
  c.within("robot.housing_top_m", r.housing_top_m, r.housing_bottom_m, r.height_m);
  c.in("robot.watchdog_s", r.watchdog_s, bounds::positive_duration_s());
  c.in("robot.friction", r.friction, bounds::up_to(bounds::kMaxFriction));
}

void check_ball(Checker& c, const sim::BallConfig& b) {
  c.in("ball.mass_kg", b.mass_kg, bounds::positive_up_to(bounds::kMaxMassKg));
  c.in("ball.radius_m", b.radius_m, bounds::positive_up_to(bounds::kMaxLengthM));
  c.in("ball.slide_decel_mps2", b.slide_decel_mps2, bounds::up_to(bounds::kMaxAccelMps2));
  c.in("ball.roll_decel_mps2", b.roll_decel_mps2, bounds::up_to(bounds::kMaxAccelMps2));
  c.within("ball.roll_ratio", b.roll_ratio, 0, 1);
  c.above("ball.roll_ratio", b.roll_ratio, 0);
  c.within("ball.restitution", b.restitution, 0, 1);
  c.in("ball.restitution_threshold_mps", b.restitution_threshold_mps,
       bounds::up_to(bounds::kMaxSpeedMps));
  c.in("ball.friction", b.friction, bounds::up_to(bounds::kMaxFriction));
}

void check_radio(Checker& c, const sim::RadioConfig& r) {
  c.in("radio.latency_s", r.latency_s, bounds::latency_s());
  c.in("radio.loss_rate", r.loss_rate, bounds::rate());
}

void check_referee(Checker& c, const sim::RefereeConfig& r, const sim::WorldConfig& w) {
  c.in("referee.half_duration_s", r.half_duration_s, bounds::duration_s(w.physics.physics_hz));
  c.in("referee.half_time_break_s", r.half_time_break_s, bounds::optional_duration_s());
  c.in("referee.latency_s", r.latency_s, bounds::latency_s());
  c.within("referee.goalie_id_yellow", r.goalie_id_yellow, 0, w.robots_per_team - 1);
  c.within("referee.goalie_id_blue", r.goalie_id_blue, 0, w.robots_per_team - 1);
  c.in("referee.restart_delay_s", r.restart_delay_s, bounds::optional_duration_s());
  c.in("referee.ready_timeout_s", r.ready_timeout_s, bounds::optional_duration_s());
  c.in("referee.restart_timeout_s", r.restart_timeout_s, bounds::positive_duration_s());
  c.in("referee.stuck_time_s", r.stuck_time_s, bounds::positive_duration_s());
  c.in("referee.stuck_distance_m", r.stuck_distance_m, bounds::up_to(bounds::kMaxLengthM));
  c.in("referee.stuck_wall_margin_m", r.stuck_wall_margin_m, bounds::up_to(bounds::kMaxLengthM));
  c.in("referee.stuck_robot_distance_m", r.stuck_robot_distance_m,
       bounds::up_to(bounds::kMaxLengthM));
  c.in("referee.ball_in_play_distance_m", r.ball_in_play_distance_m,
       bounds::positive_up_to(bounds::kMaxLengthM));
  c.within("referee.placement_wall_margin_m", r.placement_wall_margin_m, 0,
           std::min(w.field.half_length(), w.field.half_width()));
  c.within("referee.placement_defense_margin_m", r.placement_defense_margin_m, 0,
           w.field.half_length() - w.field.defense_area_depth_m);
  c.in("referee.stop_distance_m", r.stop_distance_m, bounds::up_to(bounds::kMaxLengthM));
  c.in("referee.placed_speed_mps", r.placed_speed_mps, bounds::up_to(bounds::kMaxSpeedMps));
  c.in("referee.penalty_clearance_m", r.penalty_clearance_m, bounds::up_to(bounds::kMaxLengthM));
}

// Every window starts at a time in [0, 86400] s and ends after it starts; rates in [0, 1]; robots
// among the team's; a bump within the initial guess's capture range of the team's calibration.
constexpr double kMaxBumpM = 0.3;
constexpr double kMaxBumpRad = 0.1;

void check_window(Checker& c, const std::string& key, double start_s, double end_s) {
  c.in(key + ".start_s", start_s, bounds::optional_duration_s());
  c.in(key + ".end_s", end_s, bounds::optional_duration_s());
  c.check(!(end_s <= start_s), key + ".end_s",
          "must be after start_s (" + format_number(start_s) + "), got " + format_number(end_s));
}

std::string item(const char* list, std::size_t i) {
  return std::string("faults.") + list + "[" + std::to_string(i) + "]";
}

void check_faults(Checker& c, const sim::FaultConfig& f, const sim::WorldConfig& w) {
  for (std::size_t i = 0; i < f.camera_blackouts.size(); ++i) {
    const sim::CameraBlackout& b = f.camera_blackouts[i];
    check_window(c, item("camera_blackouts", i), b.start_s, b.end_s);
  }
  for (std::size_t i = 0; i < f.frame_drops.size(); ++i) {
    const sim::FrameDropBurst& b = f.frame_drops[i];
    check_window(c, item("frame_drops", i), b.start_s, b.end_s);
    c.in(item("frame_drops", i) + ".drop_rate", b.drop_rate, bounds::rate());
  }
  for (std::size_t i = 0; i < f.radio_bursts.size(); ++i) {
    const sim::RadioBurst& b = f.radio_bursts[i];
    const std::string key = item("radio_bursts", i);
    check_window(c, key, b.start_s, b.end_s);
    c.in(key + ".good_loss_rate", b.good_loss_rate, bounds::rate());
    c.in(key + ".bad_loss_rate", b.bad_loss_rate, bounds::rate());
    c.in(key + ".mean_good_s", b.mean_good_s, bounds::positive_duration_s());
    c.in(key + ".mean_bad_s", b.mean_bad_s, bounds::positive_duration_s());
  }
  for (std::size_t i = 0; i < f.robots.size(); ++i) {
    const sim::RobotFault& r = f.robots[i];
    const std::string key = item("robots", i);
    c.within(key + ".id", r.id, 0, w.robots_per_team - 1);
    c.in(key + ".t_s", r.t_s, bounds::optional_duration_s());
    c.within(key + ".spin_radps", r.spin_radps, -w.robot.max_omega_radps, w.robot.max_omega_radps);
    c.in(key + ".drift_mps.x", std::abs(r.drift_mps.x), bounds::up_to(w.robot.max_speed_mps));
    c.in(key + ".drift_mps.y", std::abs(r.drift_mps.y), bounds::up_to(w.robot.max_speed_mps));
  }
  for (std::size_t i = 0; i < f.camera_bumps.size(); ++i) {
    const sim::CameraBump& b = f.camera_bumps[i];
    const std::string key = item("camera_bumps", i);
    c.in(key + ".t_s", b.t_s, bounds::optional_duration_s());
    c.within(key + ".dx_m", b.dx_m, -kMaxBumpM, kMaxBumpM);
    c.within(key + ".dy_m", b.dy_m, -kMaxBumpM, kMaxBumpM);
    c.within(key + ".dz_m", b.dz_m, -kMaxBumpM, kMaxBumpM);
    c.within(key + ".drx_rad", b.drx_rad, -kMaxBumpRad, kMaxBumpRad);
    c.within(key + ".dry_rad", b.dry_rad, -kMaxBumpRad, kMaxBumpRad);
    c.within(key + ".drz_rad", b.drz_rad, -kMaxBumpRad, kMaxBumpRad);
  }
  for (std::size_t i = 0; i < f.referee.size(); ++i) {
    const sim::RefereeLinkFault& r = f.referee[i];
    const std::string key = item("referee", i);
    check_window(c, key, r.start_s, r.end_s);
    c.in(key + ".delay_s", r.delay_s, bounds::latency_s());
    c.in(key + ".loss_rate", r.loss_rate, bounds::rate());
    c.in(key + ".repeat_rate", r.repeat_rate, bounds::rate());
  }
}

}  // namespace

std::optional<ConfigProblem> validate_fault_times(const sim::FaultConfig& f, double end_s) {
  Checker c;
  const auto at_most = [&](const std::string& key, double t) {
    c.check(!(t > end_s), key,
            "must be at most the end of the run (" + format_number(end_s) + " s), got " +
                format_number(t));
  };
  for (std::size_t i = 0; i < f.camera_blackouts.size(); ++i) {
    at_most(item("camera_blackouts", i) + ".start_s", f.camera_blackouts[i].start_s);
    at_most(item("camera_blackouts", i) + ".end_s", f.camera_blackouts[i].end_s);
  }
  for (std::size_t i = 0; i < f.frame_drops.size(); ++i) {
    at_most(item("frame_drops", i) + ".start_s", f.frame_drops[i].start_s);
    at_most(item("frame_drops", i) + ".end_s", f.frame_drops[i].end_s);
  }
  for (std::size_t i = 0; i < f.radio_bursts.size(); ++i) {
    at_most(item("radio_bursts", i) + ".start_s", f.radio_bursts[i].start_s);
    at_most(item("radio_bursts", i) + ".end_s", f.radio_bursts[i].end_s);
  }
  for (std::size_t i = 0; i < f.robots.size(); ++i)
    at_most(item("robots", i) + ".t_s", f.robots[i].t_s);
  for (std::size_t i = 0; i < f.camera_bumps.size(); ++i)
    at_most(item("camera_bumps", i) + ".t_s", f.camera_bumps[i].t_s);
  for (std::size_t i = 0; i < f.referee.size(); ++i) {
    at_most(item("referee", i) + ".start_s", f.referee[i].start_s);
    at_most(item("referee", i) + ".end_s", f.referee[i].end_s);
  }
  return c.problem();
}

std::string_view robot_fault_kind_name(sim::RobotFaultKind kind) {
  switch (kind) {
    case sim::RobotFaultKind::kDead:
      return "dead";
    case sim::RobotFaultKind::kSpin:
      return "spin";
    case sim::RobotFaultKind::kDrift:
      return "drift";
  }
  return "dead";
}

std::optional<sim::RobotFaultKind> robot_fault_kind_from_string(std::string_view name) {
  for (sim::RobotFaultKind k :
       {sim::RobotFaultKind::kDead, sim::RobotFaultKind::kSpin, sim::RobotFaultKind::kDrift}) {
    if (robot_fault_kind_name(k) == name) return k;
  }
  return std::nullopt;
}

std::optional<TeamColour> team_colour_from_string(std::string_view name) {
  if (name == "yellow") return TeamColour::kYellow;
  if (name == "blue") return TeamColour::kBlue;
  return std::nullopt;
}

Json to_json(const sim::wire::FieldGeometry& field) {
  return write(field);
}
Json to_json(const sim::PhysicsConfig& physics) {
  return write(physics);
}
Json to_json(const sim::CameraConfig& camera) {
  return write(camera);
}
Json to_json(const sim::RobotConfig& robot) {
  return write(robot);
}
Json to_json(const sim::BallConfig& ball) {
  return write(ball);
}
Json to_json(const sim::RadioConfig& radio) {
  return write(radio);
}
Json to_json(const sim::RefereeConfig& referee) {
  return write(referee);
}
Json to_json(const sim::WorldConfig& config) {
  Json j = write(config);
  if (!config.faults.empty()) j["faults"] = write(config.faults);
  return j;
}
Json to_json(const sim::FaultConfig& faults) {
  return write(faults);
}
Json to_json(const sim::wire::CameraModel& model) {
  return write(model);
}

void from_json(JsonReader& reader, sim::WorldConfig& config) {
  ReadVisitor visitor{reader};
  fields(visitor, config);
  visitor("faults", config.faults);
  reader.finish();
  if (const auto problem = validate(config)) reader.fail(problem->key, problem->message);
}

void from_json(JsonReader& reader, sim::wire::CameraModel& model) {
  ReadVisitor visitor{reader};
  fields(visitor, model);
  reader.finish();
}

std::optional<ConfigProblem> validate(const sim::WorldConfig& config) {
  Checker c;
  // robots_per_team first: the goalie ids are checked against it.
  c.within("robots_per_team", config.robots_per_team, 1, 16);
  check_field(c, config.field);
  check_physics(c, config.physics);
  check_camera(c, config.camera, config);
  check_robot(c, config.robot);
  check_ball(c, config.ball);
  check_radio(c, config.radio);
  check_referee(c, config.referee, config);
  check_faults(c, config.faults, config);
  return c.problem();
}

}  // namespace arena
