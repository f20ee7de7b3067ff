// Reading a frame of a match log back; see log_frame.h.
#include "arena/report/log_frame.h"

#include <iomanip>
#include <istream>
#include <sstream>
#include <string>

#include "arena/io/config_json.h"
#include "arena/io/line_limit.h"
#include "arena/report/log_header.h"

namespace arena {

namespace {

using sim::wire::TeamColour;
using sim::wire::Vec2;

// "LOG:5" names a line the way a compiler does.
std::string line_name(const std::filesystem::path& log, std::int64_t line) {
  return log.string() + ":" + std::to_string(line);
}

std::string read_string(JsonReader& reader, std::string_view key) {
  std::string value;
  reader.read_required(key, value);
  return value;
}

TeamColour read_team(JsonReader& reader, std::string_view key) {
  const std::string name = read_string(reader, key);
  const auto colour = team_colour_from_string(name);
  if (!colour) reader.fail(key, "expected \"yellow\" or \"blue\", got \"" + name + "\"");
  return *colour;
}

Vec2 point_of(JsonReader& reader, const std::string& key, const Json& value) {
  if (!value.is_array() || value.size() != 2 || !value[0].is_number() || !value[1].is_number()) {
    reader.fail(key, "expected a point [x, y], got " + describe_json(value));
  }
  return {value[0].get<double>(), value[1].get<double>()};
}

std::optional<Vec2> read_point(JsonReader& reader, const std::string& key) {
  if (!reader.has(key)) return std::nullopt;
  return point_of(reader, key, reader.raw(key));
}

std::vector<Vec2> read_path(JsonReader& reader) {
  std::vector<Vec2> path;
  if (!reader.has("path")) return path;
  const Json& value = reader.raw("path");
  if (!value.is_array())
    reader.fail("path", "expected a list of points, got " + describe_json(value));
  for (std::size_t i = 0; i < value.size(); ++i) {
    path.push_back(point_of(reader, "path[" + std::to_string(i) + "]", value[i]));
  }
  return path;
}

PicturePlan read_plan(JsonReader reader, TeamColour team) {
  PicturePlan plan;
  plan.team = team;
  reader.read_required("id", plan.id);
  plan.tactic = read_string(reader, "tactic");
  reader.read("skill", plan.skill);
  plan.aim_m = read_point(reader, "aim");
  plan.target_m = read_point(reader, "target");
  plan.path_m = read_path(reader);
  return plan;
}

std::string caption(const LogHeader& h, std::int64_t frame, JsonReader& line) {
  std::int64_t tick = 0;
  double t = 0.0;
  std::string phase;
  line.read("tick", tick);
  line.read("t", t);
  line.read("phase", phase);
  std::ostringstream out;
  out << h.scenario << " (seed " << h.seed << ") frame " << frame << ": tick " << tick
      << ", t = " << std::fixed << std::setprecision(3) << t << " s";
  if (!phase.empty()) out << ", " << phase;
  if (line.has("score")) {
    JsonReader score = line.object("score");
    int yellow = 0, blue = 0;
    score.read("yellow", yellow);
    score.read("blue", blue);
    out << ", yellow " << yellow << " : " << blue << " blue";
  }
  return out.str();
}

FieldPicture read_frame(const Json& json, const std::string& name, const LogHeader& h,
                        std::int64_t frame) {
  JsonReader line(json, name);
  if (!line.has("type") || line.raw("type") != "frame") {
    line.fail_here("not a frame line (expected \"type\": \"frame\")");
  }
  FieldPicture p;
  p.field = h.config.field;
  p.robot_radius_m = h.config.robot.radius_m;
  p.ball_radius_m = h.config.ball.radius_m;
  p.caption = caption(h, frame, line);
  line.require("ball");
  JsonReader ball = line.object("ball");
  Vec2 ball_m;
  ball.read_required("x", ball_m.x);
  ball.read_required("y", ball_m.y);
  p.ball_m = ball_m;
  for (JsonReader& r : line.object_array("robots")) {
    PictureRobot robot;
    robot.team = read_team(r, "team");
    r.read_required("id", robot.id);
    r.read_required("x", robot.pos_m.x);
    r.read_required("y", robot.pos_m.y);
    r.read("theta", robot.theta_rad);
    p.robots.push_back(robot);
  }
  if (line.has("teams")) {
    JsonReader teams = line.object("teams");
    for (const TeamColour colour : sim::wire::kBothTeams) {
      const std::string key(sim::wire::to_string(colour));
      if (!teams.has(key)) continue;
      JsonReader team = teams.object(key);
      for (JsonReader& r : team.object_array("robots")) p.plans.push_back(read_plan(r, colour));
    }
  }
  return p;
}

}  // namespace

Result<FieldPicture> read_log_frame(const std::filesystem::path& log, std::int64_t frame) {
  try {
    OpenLog open = open_log(log);
    std::istream& in = open.in;
    const LogHeader& header = open.header;
    std::string text;
    // Frame k is line k + 2: every line after the header is a frame line.
    std::int64_t frames = 0;
    for (std::int64_t line = 2; read_line(in, text, log.string(), line); ++line, ++frames) {
      if (frames != frame) continue;
      return read_frame(parse_log_line(text, log, line), line_name(log, line), header, frame);
    }
    if (in.bad()) throw InputError(log.string() + ": cannot read file");
    throw InputError(log.string() + ": --frame " + std::to_string(frame) +
                     " is out of range: the log has " + std::to_string(frames) + " frame lines" +
                     (frames > 0 ? ", 0 to " + std::to_string(frames - 1) : std::string()));
  } catch (const InputError& e) {
    return e;
  }
}

}  // namespace arena
