// Reading a match log line by line; see log_stream.h.
#include "arena/log/log_stream.h"

#include <nlohmann/json.hpp>

#include "arena/io/config_json.h"
#include "arena/io/line_limit.h"

namespace arena {

namespace {

using sim::wire::TeamColour;
// Frame line parts are parsed into nlohmann's plain value (sorted keys): they are read, never
// written back, so the key order that arena::Json keeps is not needed.
using Value = nlohmann::json;

std::string line_name(const std::filesystem::path& path, std::int64_t line) {
  return path.string() + ":" + std::to_string(line);
}

// Reads members of one frame line's values, naming the file, the line and the key path.
class LineReader {
 public:
  LineReader(const std::filesystem::path& path, std::int64_t line)
      : where_(line_name(path, line)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& message) const {
    throw InputError(where_ + ": key '" + key + "': " + message);
  }
  [[noreturn]] void fail_at(std::size_t column, const std::string& message) const {
    throw InputError(where_ + ":" + std::to_string(column) + ": " + message);
  }

  Value parse(const JsonSpan& span) const {
    try {
      return Value::parse(span.value);
    } catch (const Value::parse_error& e) {
      // nlohmann counts bytes from 1 up to the token it stopped at.
      fail_at(span.offset + e.byte,
              std::string("syntax error in '") + std::string(span.key) + "': " + message_of(e));
    }
  }

  const Value& member(const Value& object, const char* key, const std::string& path) const {
    if (!object.is_object()) fail(path, "expected an object, got " + type_of(object));
    const auto it = object.find(key);
    if (it == object.end()) fail(path + "." + key, "missing (this key is required)");
    return *it;
  }
  double number(const Value& object, const char* key, const std::string& path) const {
    const Value& v = member(object, key, path);
    if (!v.is_number()) fail(path + "." + key, "expected a number, got " + type_of(v));
    return v.get<double>();
  }
  std::int64_t integer(const Value& object, const char* key, const std::string& path) const {
    const Value& v = member(object, key, path);
    if (!v.is_number_integer()) fail(path + "." + key, "expected an integer, got " + type_of(v));
    return v.get<std::int64_t>();
  }
  static std::string type_of(const Value& v) { return v.type_name(); }

 private:
  static std::string message_of(const Value::parse_error& e) {
    const std::string what = e.what();
    const auto at = what.find("syntax error");
    return at == std::string::npos ? what : what.substr(at + 13);
  }
  std::string where_;
};

TeamColour team_of(const LineReader& reader, const Value& v, const std::string& key) {
  if (v.is_string()) {
    if (v.get_ref<const std::string&>() == "yellow") return TeamColour::kYellow;
    if (v.get_ref<const std::string&>() == "blue") return TeamColour::kBlue;
  }
  reader.fail(key, "expected \"yellow\" or \"blue\", got " + v.dump());
}

// One row of numbers of a camera frame ([x, y, confidence] and the like): `name`[`index`] of the
// frame at `at`. Its key is spelled only for a message, so a good row costs no string.
class Row {
 public:
  Row(const LineReader& reader, const Value& value, const std::string& at, const char* name,
      std::size_t index, std::size_t size)
      : reader_(reader), value_(value), at_(at), name_(name), index_(index) {
    if (!value.is_array() || value.size() != size) {
      fail("expected a list of " + std::to_string(size) + " values, got " + value.dump());
    }
  }
  double number(std::size_t i) const {
    if (!value_[i].is_number()) fail("expected a number at [" + std::to_string(i) + "]");
    return value_[i].get<double>();
  }
  std::optional<double> optional_number(std::size_t i) const {
    if (value_[i].is_null()) return std::nullopt;
    return number(i);
  }
  std::optional<int> optional_id(std::size_t i) const {
    if (value_[i].is_null()) return std::nullopt;
    if (!value_[i].is_number_integer())
      fail("expected an id or null at [" + std::to_string(i) + "]");
    return value_[i].get<int>();
  }

 private:
  [[noreturn]] void fail(const std::string& message) const {
    reader_.fail(at_ + "." + name_ + "[" + std::to_string(index_) + "]", message);
  }
  const LineReader& reader_;
  const Value& value_;
  const std::string& at_;
  const char* name_;
  std::size_t index_;
};

const Value& list_member(const LineReader& reader, const Value& frame, const char* key,
                         const std::string& at) {
  const Value& list = reader.member(frame, key, at);
  if (!list.is_array()) reader.fail(at + "." + key, "expected a list");
  return list;
}

void read_detections(const LineReader& reader, const Value& list, const std::string& key,
                     std::vector<sim::wire::DetectionFrame>& out) {
  if (!list.is_array()) reader.fail(key, "expected a list of camera frames");
  for (std::size_t f = 0; f < list.size(); ++f) {
    const std::string at = key + "[" + std::to_string(f) + "]";
    const Value& frame = list[f];
    sim::wire::DetectionFrame d;
    d.sequence = reader.integer(frame, "frame", at);
    const Value& balls = list_member(reader, frame, "balls", at);
    const Value& own = list_member(reader, frame, "own", at);
    const Value& opponents = list_member(reader, frame, "opponents", at);
    for (std::size_t i = 0; i < balls.size(); ++i) {
      const Row b(reader, balls[i], at, "balls", i, 3);
      d.balls.push_back({{b.number(0), b.number(1)}, b.number(2)});
    }
    for (std::size_t i = 0; i < own.size(); ++i) {
      const Row r(reader, own[i], at, "own", i, 5);
      d.own.push_back(
          {r.optional_id(0), {r.number(1), r.number(2)}, r.optional_number(3), r.number(4), 0.0});
    }
    for (std::size_t i = 0; i < opponents.size(); ++i) {
      const Row r(reader, opponents[i], at, "opponents", i, 3);
      d.opponents.push_back(
          {std::nullopt, {r.number(0), r.number(1)}, std::nullopt, r.number(2), 0.0});
    }
    out.push_back(std::move(d));
  }
}

std::optional<char> referee_char(const LineReader& reader, const Value& v, const std::string& key) {
  if (v.is_null()) return std::nullopt;
  if (!v.is_string() || v.get_ref<const std::string&>().size() != 1)
    reader.fail(key, "expected one RefBox character, got " + v.dump());
  const char c = v.get_ref<const std::string&>()[0];
  if (!sim::wire::referee_command_from_char(c))
    reader.fail(key, "not a RefBox character: " + v.dump());
  return c;
}

std::string team_name(const Json& value) {
  if (value.is_string()) return value.get<std::string>();
  if (value.is_object() && value.contains("playbook") && value["playbook"].is_string())
    return value["playbook"].get<std::string>();
  return "tactics";
}

}  // namespace

LogStream::LogStream(const std::filesystem::path& path) : path_(path), in_(path) {
  if (!in_) throw InputError(path.string() + ": cannot read the file");
  if (!read_line(in_, text_, path.string(), 1))
    throw InputError(path.string() + ": empty file, not a match log");
  line_ = 1;
  Json json;
  try {
    json = parse_json_text(text_, "");
  } catch (const InputError& e) {
    // "NAME:1:COL: what" of the line alone becomes "LOG:1:COL: not a match log header: what".
    const std::string message = e.what();
    const std::size_t colon = message.rfind(":1:", 0) == 0 ? message.find(": ", 3) : 0;
    const std::string column = colon > 0 ? message.substr(2, colon - 2) : "";
    const std::string what = colon > 0 ? message.substr(colon + 2) : message;
    throw InputError(line_name(path, 1) + column + ": not a match log header: " + what);
  }
  JsonReader reader(json, line_name(path, 1));
  header_.version = read_log_header_version(json, reader);
  reader.read("seed", header_.seed);
  reader.read("scenario", header_.scenario);
  JsonReader config = reader.object("config");
  read_perception(config, header_.perception);  // first: from_json rejects keys not yet read
  from_json(config, header_.config);
  for (TeamColour team : sim::wire::kBothTeams) {
    const std::string name(sim::wire::to_string(team));
    const std::size_t i = sim::wire::index(team);
    header_.teams[i] = reader.has("teams") && reader.raw("teams").contains(name)
                           ? team_name(reader.raw("teams")[name])
                           : "none";
    header_.perceives[i] = header_.teams[i] != "none";
    if (reader.has("teams") && reader.raw("teams").contains(name))
      header_.setups[i] = reader.raw("teams")[name];
    if (reader.has("calibration") && reader.raw("calibration").contains(name)) {
      JsonReader calibration = reader.object("calibration");
      JsonReader model = calibration.object(name);
      header_.calibrations[i] = sim::wire::CameraModel{};
      from_json(model, *header_.calibrations[i]);
    }
  }
}

bool LogStream::next(LogFrameLine& frame, const LogParts& wanted) {
  if (!read_line(in_, text_, path_.string(), line_ + 1)) return false;
  ++line_;
  const LineReader reader(path_, line_);
  if (const auto error = object_spans(text_, spans_)) {
    const bool cut = std::string_view(error->what).find("cut short") != std::string_view::npos;
    reader.fail_at(error->offset + 1,
                   std::string(error->what) + (cut ? " (the log is truncated or corrupt)" : ""));
  }
  const JsonSpan* type = find_span(spans_, "type");
  if (type == nullptr || type->value != "\"frame\"")
    reader.fail("type", "expected \"frame\" (every line after the header is a frame line)");
  auto required = [&](const char* key) -> Value {
    const JsonSpan* span = find_span(spans_, key);
    if (span == nullptr) reader.fail(key, "missing (this key is required)");
    return reader.parse(*span);
  };
  frame.line = line_;
  const Value tick = required("tick");
  if (!tick.is_number_integer()) reader.fail("tick", "expected an integer");
  frame.tick = tick.get<std::int64_t>();
  const Value t = required("t");
  if (!t.is_number()) reader.fail("t", "expected a number");
  frame.t_s = t.get<double>();
  const Value ball = required("ball");
  frame.ball_m = {reader.number(ball, "x", "ball"), reader.number(ball, "y", "ball")};
  frame.robots.clear();
  const Value robots = wanted.robots ? required("robots") : Value::array();
  if (!robots.is_array()) reader.fail("robots", "expected a list");
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const std::string key = "robots[" + std::to_string(i) + "]";
    const Value& r = robots[i];
    LoggedRobot robot;
    robot.team = team_of(reader, reader.member(r, "team", key), key + ".team");
    robot.id = static_cast<int>(reader.integer(r, "id", key));
    robot.pos_m = {reader.number(r, "x", key), reader.number(r, "y", key)};
    robot.theta_rad = reader.number(r, "theta", key);
    frame.robots.push_back(robot);
  }
  frame.referee = referee_char(reader, required("referee"), "referee");
  const Value phase = required("phase");
  if (!phase.is_string()) reader.fail("phase", "expected a phase name");
  frame.phase = phase.get<std::string>();
  const Value score = required("score");
  frame.score = {static_cast<int>(reader.integer(score, "yellow", "score")),
                 static_cast<int>(reader.integer(score, "blue", "score"))};
  frame.delivered.clear();
  if (const JsonSpan* delivered = find_span(spans_, "delivered")) {
    const Value list = reader.parse(*delivered);
    if (!list.is_array()) reader.fail("delivered", "expected a list of RefBox characters");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const auto c = referee_char(reader, list[i], "delivered[" + std::to_string(i) + "]");
      if (!c) reader.fail("delivered[" + std::to_string(i) + "]", "expected a character");
      frame.delivered.push_back(*c);
    }
  }
  for (auto& d : frame.detections) d.clear();
  if (const JsonSpan* teams = find_span(spans_, "teams")) {
    std::vector<JsonSpan>& members = team_spans_;
    std::vector<JsonSpan>& members_of_team = part_spans_;
    if (const auto error = object_spans(teams->value, members))
      reader.fail_at(teams->offset + error->offset + 1, std::string("'teams': ") + error->what);
    for (const JsonSpan& member : members) {
      const std::string name(member.key);
      if (name != "yellow" && name != "blue") reader.fail("teams." + name, "not a team");
      if (const auto error = object_spans(member.value, members_of_team)) {
        reader.fail_at(teams->offset + member.offset + error->offset + 1,
                       "'teams." + name + "': " + error->what);
      }
      const TeamColour team = name == "yellow" ? TeamColour::kYellow : TeamColour::kBlue;
      if (!wanted.detections[sim::wire::index(team)]) continue;
      const JsonSpan* detections = find_span(members_of_team, "detections");
      if (detections == nullptr) continue;
      JsonSpan span = *detections;
      span.offset += teams->offset + member.offset;
      read_detections(reader, reader.parse(span), "teams." + name + ".detections",
                      frame.detections[sim::wire::index(team)]);
    }
  }
  return true;
}

}  // namespace arena
