// Reading, validating and running scenarios; see scenario.h for the format and the rules.
#include "arena/run/scenario.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "arena/io/bounds.h"
#include "arena/io/config_json.h"

namespace arena {

namespace {

using sim::wire::TeamColour;
using sim::wire::Vec2;

std::string point(Vec2 p) {
  std::ostringstream out;
  out.precision(10);
  out << "(" << p.x << ", " << p.y << ")";
  return out.str();
}

// ---- reading -------------------------------------------------------------------------------

void check_name(JsonReader& root, const std::string& name) {
  const bool allowed =
      !name.empty() && name.front() != '.' && std::all_of(name.begin(), name.end(), [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
               c == '_' || c == '-' || c == '.';
      });
  if (!allowed) {
    root.fail("name",
              "must be letters, digits, '_', '-' or '.' (it names the output folder), got \"" +
                  name + "\"");
  }
}

// Wholly inside the walls of the field, or inside a goal box.
bool ball_fits(const sim::WorldConfig& c, Vec2 p) {
  const double r = c.ball.radius_m;
  const auto& f = c.field;
  const bool in_field = std::abs(p.x) <= f.half_length() - r && std::abs(p.y) <= f.half_width() - r;
  const bool in_goal = std::abs(p.x) <= f.half_length() + f.goal_depth_m - r &&
                       std::abs(p.y) <= f.goal_width_m / 2 - r;
  return in_field || in_goal;
}

BallStart read_ball(JsonReader reader, const sim::WorldConfig& config) {
  BallStart ball;
  reader.read("x", ball.pos_m.x);
  reader.read("y", ball.pos_m.y);
  reader.read("vx", ball.vel_mps.x);
  reader.read("vy", ball.vel_mps.y);
  reader.finish();
  if (!ball_fits(config, ball.pos_m)) {
    reader.fail_here("the ball at " + point(ball.pos_m) + " is not inside the field or a goal");
  }
  return ball;
}

TeamColour read_colour(JsonReader& reader, std::string_view key) {
  std::string name;
  reader.read_required(key, name);
  const auto colour = team_colour_from_string(name);
  if (!colour) reader.fail(key, "expected \"yellow\" or \"blue\", got string \"" + name + "\"");
  return *colour;
}

void check_robot_id(JsonReader& reader, std::string_view key, int id, const sim::WorldConfig& c) {
  if (id < 0 || id >= c.robots_per_team) {
    reader.fail(key, "robot id must be in [0, " + std::to_string(c.robots_per_team - 1) +
                         "] (config.robots_per_team = " + std::to_string(c.robots_per_team) +
                         "), got " + std::to_string(id));
  }
}

RobotStart read_robot(JsonReader reader, const sim::WorldConfig& config) {
  RobotStart robot;
  robot.team = read_colour(reader, "team");
  reader.read_required("id", robot.id);
  check_robot_id(reader, "id", robot.id, config);
  reader.read_required("x", robot.pos_m.x);
  reader.read_required("y", robot.pos_m.y);
  reader.read("theta", robot.theta_rad);
  reader.finish();
  const double x_max = config.field.half_length() - config.robot.radius_m;
  const double y_max = config.field.half_width() - config.robot.radius_m;
  if (std::abs(robot.pos_m.x) > x_max || std::abs(robot.pos_m.y) > y_max) {
    reader.fail_here("the robot at " + point(robot.pos_m) +
                     " is not wholly inside the field (|x| <= " + format_number(x_max) +
                     ", |y| <= " + format_number(y_max) + ")");
  }
  return robot;
}

std::string robot_name(TeamColour team, int id) {
  return std::string(sim::wire::to_string(team)) + "/" + std::to_string(id);
}

std::vector<RobotStart> read_robots(JsonReader& root, const sim::WorldConfig& config) {
  std::vector<RobotStart> robots;
  for (JsonReader& element : root.object_array("robots")) {
    const RobotStart robot = read_robot(element, config);
    for (std::size_t i = 0; i < robots.size(); ++i) {
      const std::string other = "robots[" + std::to_string(i) + "]";
      if (robots[i].team == robot.team && robots[i].id == robot.id) {
        element.fail_here(robot_name(robot.team, robot.id) + " is already listed as " + other);
      }
      if ((robots[i].pos_m - robot.pos_m).norm() < 2 * config.robot.radius_m) {
        element.fail_here("overlaps " + other + " (" + robot_name(robots[i].team, robots[i].id) +
                          ")");
      }
    }
    robots.push_back(robot);
  }
  return robots;
}

// After the config: a team config is checked against robots_per_team and the referee's goalies.
ScenarioTeams read_teams(JsonReader reader, const sim::WorldConfig& config) {
  ScenarioTeams teams;
  teams.yellow = read_team_setup(reader, "yellow", config, TeamColour::kYellow);
  teams.blue = read_team_setup(reader, "blue", config, TeamColour::kBlue);
  reader.finish();
  return teams;
}

// "yellow/0" -> a listed robot.
RobotCommand read_command_target(JsonReader& event, const Scenario& s) {
  std::string name;
  event.read_required("robot", name);
  const std::size_t slash = std::min(name.find('/'), name.size());
  const auto colour = team_colour_from_string(std::string_view(name).substr(0, slash));
  int id = -1;
  const char* first = name.data() + std::min(slash + 1, name.size());
  const char* last = name.data() + name.size();
  const bool parsed = slash < name.size() && colour && first != last &&
                      std::from_chars(first, last, id).ptr == last;
  if (!parsed) event.fail("robot", "expected \"yellow/ID\" or \"blue/ID\", got \"" + name + "\"");
  check_robot_id(event, "robot", id, s.config);
  const bool listed = std::any_of(s.robots.begin(), s.robots.end(), [&](const RobotStart& r) {
    return r.team == *colour && r.id == id;
  });
  if (!listed) event.fail("robot", name + " is not on the field (it is not listed in robots)");
  RobotCommand command;
  command.team = *colour;
  command.packet.robot_id = id;
  return command;
}

RobotCommand read_robot_command(JsonReader& event, const Scenario& s) {
  RobotCommand command = read_command_target(event, s);
  JsonReader c = event.object("command");
  sim::wire::RadioPacket& p = command.packet;
  c.read("vx", p.vx_mps);
  c.read("vy", p.vy_mps);
  c.read("omega", p.omega_radps);
  c.read("kick", p.kick_speed_mps);
  c.read("dribble", p.dribble);
  c.finish();
  if (p.kick_speed_mps < 0)
    c.fail("kick", "must be at least 0, got " + format_number(p.kick_speed_mps));
  return command;
}

RefereeInjection read_referee_injection(JsonReader& event) {
  std::string text;
  event.read_required("referee", text);
  const auto command =
      text.size() == 1 ? sim::wire::referee_command_from_char(text[0]) : std::nullopt;
  if (!command) {
    event.fail(
        "referee",
        "expected one RefBox character (H S s ' ' 1 h 2 k K f F i I p P g G t T z c y Y r R), "
        "got \"" +
            text + "\"");
  }
  return {*command};
}

ScenarioEvent read_event(JsonReader& event, const Scenario& s) {
  ScenarioEvent e;
  event.read_required("t", e.t_s);
  if (e.t_s < 0 || e.t_s > s.duration_s) {
    event.fail("t", "must be in [0, duration_s = " + format_number(s.duration_s) + "], got " +
                        format_number(e.t_s));
  }
  const sim::wire::TickRate rate{s.config.physics.physics_hz};
  const std::int64_t last = last_frame_tick(s.config, s.duration_s);
  if (rate.ticks(e.t_s) > last) {
    event.fail("t", "comes after the last frame at " + format_number(rate.seconds(last)) +
                        " s (duration_s rounded down to a camera period), got " +
                        format_number(e.t_s));
  }
  const int kinds =
      int{event.has("command")} + int{event.has("referee")} + int{event.has("place_ball")};
  if (kinds != 1) event.fail_here("an event needs exactly one of command, referee, place_ball");
  if (event.has("command")) {
    e.action = read_robot_command(event, s);
  } else if (event.has("robot")) {
    event.fail("robot", "is only allowed with a command");
  } else if (event.has("referee")) {
    e.action = read_referee_injection(event);
  } else {
    e.action = BallPlacement{read_ball(event.object("place_ball"), s.config)};
  }
  event.finish();
  return e;
}

Scenario read_scenario(JsonReader& root) {
  Scenario s;
  root.read_required("name", s.name);
  check_name(root, s.name);
  root.read("description", s.description);
  root.read("seed", s.seed);
  root.read_required("duration_s", s.duration_s);
  std::string start = "running";
  root.read("start", start);
  if (start == "match") {
    s.start = ScenarioStart::kMatch;
  } else if (start != "running") {
    root.fail("start", "expected \"running\" or \"match\", got \"" + start + "\"");
  }
  JsonReader config = root.object("config");
  read_perception(config, s.perception);  // first: from_json rejects keys not yet read
  from_json(config, s.config);
  // At least one tick of the scenario's own physics rate, which the config has just given.
  if (const auto why =
          bounds::out_of_range(s.duration_s, bounds::duration_s(s.config.physics.physics_hz))) {
    root.fail("duration_s", *why);
  }
  if (const auto problem = validate_fault_times(s.config.faults, s.duration_s))
    config.fail(problem->key, problem->message);
  s.ball = read_ball(root.object("ball"), s.config);
  s.robots = read_robots(root, s.config);
  s.teams = read_teams(root.object("teams"), s.config);
  for (JsonReader& event : root.object_array("events")) s.events.push_back(read_event(event, s));
  s.expect = read_expect(root, s.duration_s, s.config.robots_per_team);
  root.finish();
  return s;
}

}  // namespace

std::int64_t last_frame_tick(const sim::WorldConfig& config, double duration_s) {
  const sim::wire::TickRate rate{config.physics.physics_hz};
  const std::int64_t period = config.physics.physics_hz / config.camera.frame_hz;
  return rate.ticks(duration_s) / period * period;
}

Result<Scenario> parse_scenario(std::string_view text, std::string_view file) {
  try {
    const Json json = parse_json_text(text, file);
    JsonReader root(json, std::string(file));
    return read_scenario(root);
  } catch (const InputError& e) {
    return e;
  }
}

Result<Scenario> load_scenario(const std::filesystem::path& path) {
  try {
    const Json json = parse_json_file(path);
    JsonReader root(json, path.string());
    return read_scenario(root);
  } catch (const InputError& e) {
    return e;
  }
}

}  // namespace arena
