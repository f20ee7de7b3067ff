// Reading, validating and running scenarios; see scenario.h for the format and the rules.
#include "arena/scenario.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <map>
#include <sstream>
#include <system_error>

#include "arena/config_json.h"

namespace arena {

namespace {

using sim::wire::TeamColour;
using sim::wire::Vec2;

constexpr double kMaxDurationS = 86400.0;  // a day of simulated time is far beyond any use

std::string point(Vec2 p) {
  std::ostringstream out;
  out.precision(10);
  out << "(" << p.x << ", " << p.y << ")";
  return out.str();
}

// The tick of the last frame line: duration_s rounded down to a whole camera period (the
// config is validated, so frame_hz divides physics_hz as in World::camera_period_ticks()).
std::int64_t last_frame_tick(const sim::WorldConfig& config, double duration_s) {
  const sim::wire::TickRate rate{config.physics.physics_hz};
  const std::int64_t period = config.physics.physics_hz / config.camera.frame_hz;
  return rate.ticks(duration_s) / period * period;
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

TeamSetup read_team_setup(JsonReader& reader, std::string_view key) {
  TeamSetup setup;
  if (!reader.has(key)) return setup;
  const Json& value = reader.raw(key);
  if (!value.is_string() || value.get<std::string>() != "none") {
    reader.fail(key, "expected \"none\" (the only team setup so far), got " + describe_json(value));
  }
  return setup;
}

ScenarioTeams read_teams(JsonReader reader) {
  ScenarioTeams teams;
  teams.yellow = read_team_setup(reader, "yellow");
  teams.blue = read_team_setup(reader, "blue");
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
  if (!(s.duration_s > 0 && s.duration_s <= kMaxDurationS)) {
    root.fail("duration_s", "must be in (0, " + format_number(kMaxDurationS) + "], got " +
                                format_number(s.duration_s));
  }
  JsonReader config = root.object("config");
  from_json(config, s.config);
  s.ball = read_ball(root.object("ball"), s.config);
  s.robots = read_robots(root, s.config);
  s.teams = read_teams(root.object("teams"));
  for (JsonReader& event : root.object_array("events")) s.events.push_back(read_event(event, s));
  root.finish();
  return s;
}

// ---- running -------------------------------------------------------------------------------

// The scripted events in the order they apply: by tick, file order within a tick.
class EventSchedule {
 public:
  EventSchedule(const std::vector<ScenarioEvent>& events, sim::wire::TickRate rate) {
    for (const ScenarioEvent& e : events) entries_.push_back({rate.ticks(e.t_s), &e});
    std::stable_sort(entries_.begin(), entries_.end(),
                     [](const Entry& a, const Entry& b) { return a.tick < b.tick; });
  }
  // The events of tick `now`, each once.
  std::vector<const ScenarioEvent*> take_due(sim::wire::Time now) {
    std::vector<const ScenarioEvent*> due;
    while (next_ < entries_.size() && entries_[next_].tick <= now.tick)
      due.push_back(entries_[next_++].event);
    return due;
  }
  bool referee_at_start() const {
    return std::any_of(entries_.begin(), entries_.end(), [](const Entry& e) {
      return e.tick == 0 && std::holds_alternative<RefereeInjection>(e.event->action);
    });
  }

 private:
  struct Entry {
    std::int64_t tick;
    const ScenarioEvent* event;
  };
  std::vector<Entry> entries_;
  std::size_t next_ = 0;
};

// The scripted robot commands, each re-sent every control period until the robot's next one.
class ScriptedRadio {
 public:
  explicit ScriptedRadio(std::int64_t period_ticks) : period_(period_ticks) {}

  void command(const RobotCommand& c, sim::wire::Time now) {
    current_[{sim::wire::index(c.team), c.packet.robot_id}] = {c.packet, now};
  }
  // Sends, per team in robot id order, the packets whose time has come.
  void send_due(sim::World& world) {
    for (TeamColour team : sim::wire::kBothTeams) {
      std::vector<sim::wire::RadioPacket> packets;
      for (auto& [key, scripted] : current_) {
        if (key.first != sim::wire::index(team) || scripted.next_send > world.now()) continue;
        packets.push_back(scripted.packet);
        scripted.next_send = scripted.next_send + period_;
      }
      if (!packets.empty()) world.send_radio(team, packets);
    }
  }

 private:
  struct Scripted {
    sim::wire::RadioPacket packet;
    sim::wire::Time next_send;
  };
  std::int64_t period_;
  std::map<std::pair<int, int>, Scripted> current_;  // by (team index, robot id)
};

void apply_event(const ScenarioEvent& event, sim::World& world, ScriptedRadio& radio) {
  if (const auto* c = std::get_if<RobotCommand>(&event.action)) {
    radio.command(*c, world.now());
  } else if (const auto* r = std::get_if<RefereeInjection>(&event.action)) {
    world.inject_referee(r->command);
  } else if (const auto* b = std::get_if<BallPlacement>(&event.action)) {
    world.place_ball(b->ball.pos_m, b->ball.vel_mps);
  }
}

void set_up(const Scenario& s, sim::World& world, const EventSchedule& schedule) {
  for (const RobotStart& r : s.robots) world.place_robot(r.team, r.id, r.pos_m, r.theta_rad);
  world.place_ball(s.ball.pos_m, s.ball.vel_mps);
  if (!schedule.referee_at_start()) world.start_running();
}

MatchSummary summarise(const Scenario& s, std::uint64_t seed, sim::World& world, MatchLog& log) {
  MatchSummary summary;
  summary.scenario = s.name;
  summary.description = s.description;
  summary.seed = seed;
  summary.duration_s = s.duration_s;
  summary.rate = world.rate();
  summary.ticks = world.now().tick;
  summary.frames = log.frames();
  summary.score = world.referee().score();
  summary.referee_events = world.referee().events();
  for (TeamColour team : sim::wire::kBothTeams) {
    summary.radio[sim::wire::index(team)] = world.radio(team).stats();
  }
  summary.log_digest = log.digest();
  return summary;
}

}  // namespace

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

MatchSummary run_scenario(const Scenario& s, std::uint64_t seed, LogSink& sink) {
  sim::World world(s.config, seed);
  const std::int64_t period = world.camera_period_ticks();
  EventSchedule schedule(s.events, world.rate());
  ScriptedRadio radio(period);
  MatchLog log(sink);
  const std::int64_t end_tick = last_frame_tick(s.config, s.duration_s);
  set_up(s, world, schedule);
  log.write_header(seed, s.name, s.config);
  while (true) {
    for (const ScenarioEvent* e : schedule.take_due(world.now())) apply_event(*e, world, radio);
    radio.send_due(world);
    if (world.now().tick % period == 0) log.write_frame(world);
    if (world.now().tick >= end_tick) break;
    log.add_tick(world.step());
  }
  return summarise(s, seed, world, log);
}

Result<MatchSummary> run_scenario_to_dir(const Scenario& s, std::uint64_t seed,
                                         const std::filesystem::path& out_dir) {
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec)
    return InputError(out_dir.string() + ": cannot create the output folder: " + ec.message());
  const std::filesystem::path log_path = out_dir / "log.jsonl";
  FileLogSink sink(log_path);
  if (!sink.ok()) return InputError(log_path.string() + ": cannot open for writing");

  const auto start = std::chrono::steady_clock::now();  // wall time: the summary only
  MatchSummary summary = run_scenario(s, seed, sink);
  summary.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!sink.close()) return InputError(log_path.string() + ": write failed");

  const std::filesystem::path summary_path = out_dir / "summary.json";
  std::ofstream out(summary_path, std::ios::binary | std::ios::trunc);
  out << to_json(summary).dump(2) << "\n";
  out.close();
  if (!out) return InputError(summary_path.string() + ": write failed");
  return summary;
}

}  // namespace arena
