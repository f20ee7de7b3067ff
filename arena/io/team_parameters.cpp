// The team config's "parameters" table; see team_parameters.h.
#include "arena/io/team_parameters.h"

#include <utility>

namespace arena {

namespace {

// The hysteresis pairs: the first key's threshold may not exceed the second's, or the state
// would flicker (entered and left at once).
constexpr std::pair<std::string_view, std::string_view> kOrdered[] = {
    {"skills.on_front_enter_gap_m", "skills.on_front_exit_gap_m"},
    {"skills.steal_engage_m", "skills.steal_release_m"},
    {"skills.drive_enter_side_m", "skills.drive_exit_side_m"},
    {"skills.goalie_clear_enter_mps", "skills.goalie_clear_exit_mps"},
    {"tactics.goalie.clear_enter_mps", "tactics.goalie.clear_leave_mps"},
    {"predicates.possession.enter_m", "predicates.possession.leave_m"},
};

const std::vector<TeamParameter>& table() {
  static const std::vector<TeamParameter> rows = {
      {"skills.approach_gap_m",
       "m",
       {0.0, 1.0, false, ""},
       [](stp::TeamConfig& c) -> double& { return c.skills.approach_gap_m; },
       "GotoBall's staging point lies this far behind the touching position"},
      {"skills.final_approach_m",
       "m",
       {0.0, 2.0, true, ""},
       [](stp::TeamConfig& c) -> double& { return c.skills.final_approach_m; },
       "GotoBall starts its final approach within this of the ball (centre to centre)"},
      {"skills.approach_speed_mps",
       "m/s",
       {0.0, 5.0, true, ""},
       [](stp::TeamConfig& c) -> double& { return c.skills.approach_speed_mps; },
       "speed of GotoBall's final approach"},
      {"skills.dribble_on_m",
       "m",
       {0.0, 2.0, false, ""},
       [](stp::TeamConfig& c) -> double& { return c.skills.dribble_on_m; },
       "the dribbler is switched on within this of the ball"},
      {"skills.dribble_max_speed_mps",
       "m/s",
       {0.0, 5.0, true, ""},
       [](stp::TeamConfig& c) -> double& { return c.skills.dribble_max_speed_mps; },
       "top speed while carrying the ball on the dribbler"},
      {"skills.intercept_speed_mps",
       "m/s",
       {0.0, 5.0, true, ""},
       [](stp::TeamConfig& c) -> double& { return c.skills.intercept_speed_mps; },
       "a moving ball is met where it will be after distance / this"},
      {"skills.intercept_max_s",
       "s",
       {0.0, 5.0, false, ""},
       [](stp::TeamConfig& c) -> double& { return c.skills.intercept_max_s; },
       "... looking no further ahead than this"},
      {"skills.on_front_enter_gap_m",
       "m",
       {0.0, 0.2, false, ""},
       [](stp::TeamConfig& c) -> double& { return c.skills.on_front_enter_gap_m; },
       "ball-on-front sensor: the ball is on the front within this gap (hysteresis: below "
       "on_front_exit_gap_m)"},
      {"skills.on_front_exit_gap_m",
       "m",
       {0.0, 0.3, false, ""},
       [](stp::TeamConfig& c) -> double& { return c.skills.on_front_exit_gap_m; },
       "... and stays on it until this far"},
      {"skills.steal_engage_m",
       "m",
       {0.0, 2.0, true, ""},
       [](stp::TeamConfig& c) -> double& { return c.skills.steal_engage_m; },
       "GotoBall hands over to StealBall within this of an opponent's ball (hysteresis: below "
       "steal_release_m)"},
      {"skills.steal_release_m",
       "m",
       {0.0, 2.0, true, ""},
       [](stp::TeamConfig& c) -> double& { return c.skills.steal_release_m; },
       "StealBall gives up beyond this"},
      {"skills.steal_speed_mps",
       "m/s",
       {0.0, 5.0, true, ""},
       [](stp::TeamConfig& c) -> double& { return c.skills.steal_speed_mps; },
       "StealBall's drive speed"},
      {"skills.steal_timeout_s",
       "s",
       {0.0, 60.0, true, ""},
       [](stp::TeamConfig& c) -> double& { return c.skills.steal_timeout_s; },
       "a steal without the ball after this approaches anew"},
      {"skills.drive_enter_side_m",
       "m",
       {0.0, 0.2, false, ""},
       [](stp::TeamConfig& c) -> double& { return c.skills.drive_enter_side_m; },
       "DriveToGoal drives the ball within this of the front's centre (hysteresis: below "
       "drive_exit_side_m)"},
      {"skills.drive_exit_side_m",
       "m",
       {0.0, 0.2, false, ""},
       [](stp::TeamConfig& c) -> double& { return c.skills.drive_exit_side_m; },
       "... and gives up beyond this"},
      {"skills.pivot_rad",
       "rad",
       {0.0, 3.1416, true, ""},
       [](stp::TeamConfig& c) -> double& { return c.skills.pivot_rad; },
       "aim error above this: turn about the ball before driving"},
      {"skills.drive_carrot_m",
       "m",
       {0.0, 2.0, true, ""},
       [](stp::TeamConfig& c) -> double& { return c.skills.drive_carrot_m; },
       "DriveToGoal steers toward a point at most this far ahead of the ball"},
      {"skills.kick_timeout_s",
       "s",
       {0.0, 10.0, true, ""},
       [](stp::TeamConfig& c) -> double& { return c.skills.kick_timeout_s; },
       "no kick within this: back to driving"},
      {"skills.kick_approach_speed_mps",
       "m/s",
       {0.0, 5.0, true, ""},
       [](stp::TeamConfig& c) -> double& { return c.skills.kick_approach_speed_mps; },
       "speed of the last approach before a kick"},
      {"skills.spin_omega_radps",
       "rad/s",
       {0.0, 50.0, true, ""},
       [](stp::TeamConfig& c) -> double& { return c.skills.spin_omega_radps; },
       "SpinAtBall's turn rate"},
      {"skills.spin_timeout_s",
       "s",
       {0.0, 10.0, true, ""},
       [](stp::TeamConfig& c) -> double& { return c.skills.spin_timeout_s; },
       "SpinAtBall gives up after this"},
      {"skills.receive_cushion_s",
       "s",
       {0.0, 2.0, false, ""},
       [](stp::TeamConfig& c) -> double& { return c.skills.receive_cushion_s; },
       "a receiver gives way in the last this-long before the ball arrives"},
      {"skills.receive_cushion_m",
       "m",
       {0.0, 1.0, false, ""},
       [](stp::TeamConfig& c) -> double& { return c.skills.receive_cushion_m; },
       "... by this far"},
      {"skills.goalie_clear_enter_mps",
       "m/s",
       {0.0, 5.0, false, ""},
       [](stp::TeamConfig& c) -> double& { return c.skills.goalie_clear_enter_mps; },
       "the goalie machine clears a ball in our area slower than this (hysteresis: below "
       "goalie_clear_exit_mps)"},
      {"skills.goalie_clear_exit_mps",
       "m/s",
       {0.0, 5.0, false, ""},
       [](stp::TeamConfig& c) -> double& { return c.skills.goalie_clear_exit_mps; },
       "... and blocks again once it is faster than this"},
      {"tactics.goalie.distance_m",
       "m",
       {0.0, 1.0, true, ""},
       [](stp::TeamConfig& c) -> double& { return c.plays.executor.tactics.goalie.distance_m; },
       "the goalie stands this far in front of the goal line (robot centre)"},
      {"tactics.goalie.clear_enter_mps",
       "m/s",
       {0.0, 5.0, false, ""},
       [](stp::TeamConfig& c) -> double& {
         return c.plays.executor.tactics.goalie.clear_enter_mps;
       },
       "the goalie tactic clears a ball in the area slower than this (hysteresis: below "
       "clear_leave_mps)"},
      {"tactics.goalie.clear_leave_mps",
       "m/s",
       {0.0, 5.0, false, ""},
       [](stp::TeamConfig& c) -> double& {
         return c.plays.executor.tactics.goalie.clear_leave_mps;
       },
       "... and blocks again once it is faster than this"},
      {"tactics.shoot.threshold",
       "1",
       {0.0, 1.0, false, ""},
       [](stp::TeamConfig& c) -> double& { return c.plays.executor.tactics.shoot.threshold; },
       "Table 3's THRESHOLD: the least aim score worth a kick"},
      {"tactics.shoot.hysteresis",
       "1",
       {0.0, 1.0, false, ""},
       [](stp::TeamConfig& c) -> double& { return c.plays.executor.tactics.shoot.hysteresis; },
       "Table 3's HYSTERESIS: added to the score of last frame's choice"},
      {"tactics.shoot.dribble_radius_m",
       "m",
       {0.0, 2.0, false, ""},
       [](stp::TeamConfig& c) -> double& {
         return c.plays.executor.tactics.shoot.dribble_radius_m;
       },
       "shoot searches a dribble target within this of the ball"},
      {"predicates.band_m",
       "m",
       {0.0, 0.5, false, ""},
       [](stp::TeamConfig& c) -> double& { return c.predicates.band_m; },
       "dead band either side of every position threshold of the play predicates"},
      {"predicates.memory_s",
       "s",
       {0.0, 10.0, false, ""},
       [](stp::TeamConfig& c) -> double& { return c.predicates.memory_s; },
       "a loose ball still belongs to the side that had it this recently"},
      {"predicates.hold_s",
       "s",
       {0.0, 5.0, false, ""},
       [](stp::TeamConfig& c) -> double& { return c.predicates.hold_s; },
       "offense and defense change only after the rule has said so this long"},
      {"predicates.possession.enter_m",
       "m",
       {0.0, 1.0, true, ""},
       [](stp::TeamConfig& c) -> double& { return c.predicates.possession.enter_m; },
       "a robot claims the ball within this (centre distance; hysteresis: below leave_m)"},
      {"predicates.possession.leave_m",
       "m",
       {0.0, 1.0, true, ""},
       [](stp::TeamConfig& c) -> double& { return c.predicates.possession.leave_m; },
       "the holder loses the ball beyond this"},
      {"predicates.possession.lead_m",
       "m",
       {0.0, 0.5, false, ""},
       [](stp::TeamConfig& c) -> double& { return c.predicates.possession.lead_m; },
       "a claimant must be this much closer than the other side's closest robot"},
      {"predicates.possession.hold_s",
       "s",
       {0.0, 5.0, false, ""},
       [](stp::TeamConfig& c) -> double& { return c.predicates.possession.hold_s; },
       "a change of owner must persist this long"},
      {"navigation.max_speed_mps",
       "m/s",
       {0.0, 10.0, true, ""},
       [](stp::TeamConfig& c) -> double& { return c.navigation.limits.max_speed_mps; },
       "motion control's top speed (paper, section 2.1: 2 m/s)"},
      {"navigation.max_accel_mps2",
       "m/s^2",
       {0.0, 50.0, true, ""},
       [](stp::TeamConfig& c) -> double& { return c.navigation.limits.max_accel_mps2; },
       "motion control's acceleration (paper, section 2.1: 3 m/s^2)"},
      {"navigation.max_omega_radps",
       "rad/s",
       {0.0, 100.0, true, ""},
       [](stp::TeamConfig& c) -> double& { return c.navigation.limits.max_omega_radps; },
       "top turn rate"},
      {"navigation.max_alpha_radps2",
       "rad/s^2",
       {0.0, 1000.0, true, ""},
       [](stp::TeamConfig& c) -> double& { return c.navigation.limits.max_alpha_radps2; },
       "angular acceleration"},
      {"navigation.robot_margin_m",
       "m",
       {0.0, 0.5, false, ""},
       [](stp::TeamConfig& c) -> double& { return c.navigation.robot_margin_m; },
       "clearance planned paths keep from other robots"},
      {"navigation.defense_margin_m",
       "m",
       {0.0, 0.5, false, ""},
       [](stp::TeamConfig& c) -> double& { return c.navigation.defense_margin_m; },
       "clearance planned paths keep from a forbidden defense area"},
      {"navigation.waypoint_lookahead_m",
       "m",
       {0.0, 2.0, false, ""},
       [](stp::TeamConfig& c) -> double& { return c.navigation.waypoint_lookahead_m; },
       "intermediate way-points are driven through, the target pushed this far past them"},
      {"navigation.errt.goal_bias",
       "1",
       {0.0, 1.0, false, ""},
       [](stp::TeamConfig& c) -> double& { return c.navigation.errt.goal_bias; },
       "ERRT's p_goal: probability of extending toward the goal"},
      {"navigation.errt.waypoint_bias",
       "1",
       {0.0, 1.0, false, ""},
       [](stp::TeamConfig& c) -> double& { return c.navigation.errt.waypoint_bias; },
       "ERRT's p_waypoint: probability of extending toward a cached way-point"},
      {"navigation.errt.step_m",
       "m",
       {0.0, 1.0, true, ""},
       [](stp::TeamConfig& c) -> double& { return c.navigation.errt.step_m; },
       "ERRT's longest tree edge"},
      {"navigation.errt.keep_path_gain",
       "1",
       {0.0, 1.0, false, ""},
       [](stp::TeamConfig& c) -> double& { return c.navigation.errt.keep_path_gain; },
       "a new path replaces the kept one only when it is this share shorter"},
      {"control.lookahead_s",
       "s",
       {0.0, 1.0, false, ""},
       [](stp::TeamConfig& c) -> double& { return c.control_lookahead_s; },
       "control acts on the belief predicted this far ahead (the radio latency)"},
  };
  return rows;
}

std::string markdown_cell(std::string_view text) {
  std::string out;
  for (char c : text) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

}  // namespace

std::span<const TeamParameter> team_parameters() {
  return table();
}

const TeamParameter* find_team_parameter(std::string_view key) {
  for (const TeamParameter& p : table())
    if (p.key == key) return &p;
  return nullptr;
}

double parameter_value(const stp::TeamConfig& config, const TeamParameter& p) {
  // The accessor only names the field; reading it does not change the config.
  return p.field(const_cast<stp::TeamConfig&>(config));
}

double parameter_default(const TeamParameter& p) {
  static const stp::TeamConfig defaults;
  return parameter_value(defaults, p);
}

std::optional<std::string> check_parameter_order(const stp::TeamConfig& config) {
  for (const auto& [low, high] : kOrdered) {
    const double lo = parameter_value(config, *find_team_parameter(low));
    const double hi = parameter_value(config, *find_team_parameter(high));
    if (lo <= hi) continue;
    return std::string(low) + ": must not exceed " + std::string(high) + " (" + format_number(hi) +
           "; the pair is a hysteresis), got " + format_number(lo);
  }
  return std::nullopt;
}

std::optional<std::string> set_team_parameter(stp::TeamConfig& config, std::string_view key,
                                              double value) {
  const TeamParameter* p = find_team_parameter(key);
  if (p == nullptr) return std::string(key) + ": not a team parameter (docs/team-config.md)";
  if (std::optional<std::string> bad = bounds::check(key, value, p->range)) return bad;
  p->field(config) = value;
  return check_parameter_order(config);
}

void read_team_parameters(JsonReader& reader, stp::TeamConfig& config) {
  if (!reader.has("parameters")) return;
  JsonReader params = reader.object("parameters");
  for (const TeamParameter& p : table()) {
    if (!params.has(p.key)) continue;
    double value = p.field(config);
    params.read(p.key, value);
    if (std::optional<std::string> bad = bounds::out_of_range(value, p.range)) {
      const std::string unit = p.unit == "1" ? "" : " (" + std::string(p.unit) + ")";
      params.fail(p.key, *bad + unit);
    }
    p.field(config) = value;
  }
  params.finish();
  if (std::optional<std::string> bad = check_parameter_order(config)) {
    const std::string key = bad->substr(0, bad->find(':'));
    params.fail(key, bad->substr(key.size() + 2));
  }
}

Json parameters_json(const stp::TeamConfig& config) {
  Json j = Json::object();
  for (const TeamParameter& p : table()) {
    const double v = parameter_value(config, p);
    if (v != parameter_default(p)) j[std::string(p.key)] = v;
  }
  return j;
}

bool same_parameters(const stp::TeamConfig& a, const stp::TeamConfig& b) {
  for (const TeamParameter& p : table())
    if (parameter_value(a, p) != parameter_value(b, p)) return false;
  return true;
}

std::string parameters_markdown() {
  std::string out = "| key | unit | default | range | meaning |\n|---|---|---|---|---|\n";
  for (const TeamParameter& p : table()) {
    out += "| `" + std::string(p.key) + "` | " + std::string(p.unit) + " | " +
           format_number(parameter_default(p)) + " | " + bounds::to_string(p.range) + " | " +
           markdown_cell(p.meaning) + " |\n";
  }
  return out;
}

}  // namespace arena
