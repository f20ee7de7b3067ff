// Reading a match log into replay columns; see replay_log_reader.h.
#include "arena/report/replay_log_reader.h"

#include <simdjson.h>

#include <cmath>
#include <istream>
#include <string>

#include "arena/io/line_limit.h"

namespace arena {

namespace {

using simdjson::dom::array;
using simdjson::dom::element;
using simdjson::dom::object;

// Metres or radians to the page's integer thousandths.
std::int32_t milli(double v) {
  return static_cast<std::int32_t>(std::lround(v * 1000.0));
}

// One frame line being read: its name for messages ("LOG:5") and the key path to the value.
class Line {
 public:
  Line(const std::string& name, ReplayStrings& strings) : name_(name), strings_(strings) {}

  [[noreturn]] void fail(const std::string& key, const std::string& message) const {
    throw InputError(name_ + ": key '" + key + "': " + message);
  }

  std::optional<element> find(object o, const char* key) const {
    element e;
    if (o[key].get(e) != simdjson::SUCCESS) return std::nullopt;
    return e;
  }
  element require(object o, const char* key, const std::string& path) const {
    const auto e = find(o, key);
    if (!e) fail(path, "missing (this key is required)");
    return *e;
  }
  object object_of(element e, const std::string& path) const {
    object o;
    if (e.get(o) != simdjson::SUCCESS) fail(path, "expected an object");
    return o;
  }
  array array_of(element e, const std::string& path) const {
    array a;
    if (e.get(a) != simdjson::SUCCESS) fail(path, "expected a list");
    return a;
  }
  double number(element e, const std::string& path) const {
    double v = 0.0;
    if (e.get(v) != simdjson::SUCCESS || !std::isfinite(v)) fail(path, "expected a number");
    return v;
  }
  std::int32_t integer(element e, const std::string& path) const {
    std::int64_t v = 0;
    if (e.get(v) != simdjson::SUCCESS || v < INT32_MIN || v > INT32_MAX)
      fail(path, "expected an integer");
    return static_cast<std::int32_t>(v);
  }
  std::int32_t text(element e, const std::string& path) const {
    std::string_view v;
    if (e.get(v) != simdjson::SUCCESS) fail(path, "expected a string");
    return strings_.index(v);
  }
  // A string, or -1 for null or absence.
  std::int32_t optional_text(object o, const char* key, const std::string& path) const {
    const auto e = find(o, key);
    return !e || e->is_null() ? -1 : text(*e, path);
  }
  std::int32_t milli_of(object o, const char* key, const std::string& path) const {
    return milli(number(require(o, key, path + key), path + key));
  }
  // f(item, "PATH.KEY[i].") for each item of the list under `key`, none when absent.
  template <class F>
  void each(object o, const char* key, const std::string& path, F&& f) const {
    const auto e = find(o, key);
    if (!e) return;
    std::size_t i = 0;
    for (element item : array_of(*e, path + key)) {
      f(item, path + key + "[" + std::to_string(i++) + "]");
    }
  }
  std::int32_t colour(element e, const std::string& path) const {
    std::string_view v;
    if (e.get(v) == simdjson::SUCCESS && (v == "yellow" || v == "blue")) return v == "blue";
    fail(path, "expected \"yellow\" or \"blue\"");
  }

 private:
  const std::string& name_;
  ReplayStrings& strings_;
};

// [x, y] in millimetres into two columns.
void append_point(const Line& l, element e, const std::string& path, ReplayColumn& xs,
                  ReplayColumn& ys) {
  const array a = l.array_of(e, path);
  if (a.size() != 2) l.fail(path, "expected a point [x, y]");
  xs.push_back(milli(l.number(a.at(0).value_unsafe(), path)));
  ys.push_back(milli(l.number(a.at(1).value_unsafe(), path)));
}

void read_belief(const Line& l, object team, const std::string& p, TeamReplayColumns& t) {
  std::int32_t balls = 0, own = 0, opponents = 0;
  if (const auto found = l.find(team, "belief")) {
    const std::string b = p + "belief.";
    const object belief = l.object_of(*found, p + "belief");
    const auto ball = l.find(belief, "ball");
    if (ball && !ball->is_null()) {
      const object o = l.object_of(*ball, b + "ball");
      t.ball_x.push_back(l.milli_of(o, "x", b + "ball."));
      t.ball_y.push_back(l.milli_of(o, "y", b + "ball."));
      const auto seen = l.find(o, "seen");
      bool s = false;
      t.ball_seen.push_back(seen && seen->get(s) == simdjson::SUCCESS && s);
      balls = 1;
    }
    l.each(belief, "own", b, [&](element e, const std::string& r) {
      const object o = l.object_of(e, r);
      t.own_id.push_back(l.integer(l.require(o, "id", r + ".id"), r + ".id"));
      t.own_x.push_back(l.milli_of(o, "x", r + "."));
      t.own_y.push_back(l.milli_of(o, "y", r + "."));
      const auto theta = l.find(o, "theta");
      t.own_theta.push_back(theta ? milli(l.number(*theta, r + ".theta")) : 0);
      ++own;
    });
    l.each(belief, "opponents", b, [&](element e, const std::string& r) {
      const object o = l.object_of(e, r);
      t.opp_x.push_back(l.milli_of(o, "x", r + "."));
      t.opp_y.push_back(l.milli_of(o, "y", r + "."));
      ++opponents;
    });
  }
  t.ball_n.push_back(balls);
  t.own_n.push_back(own);
  t.opp_n.push_back(opponents);
}

void read_plan(const Line& l, object o, const std::string& r, TeamReplayColumns& t) {
  t.plan_id.push_back(l.integer(l.require(o, "id", r + "id"), r + "id"));
  t.plan_tactic.push_back(l.text(l.require(o, "tactic", r + "tactic"), r + "tactic"));
  t.plan_skill.push_back(l.optional_text(o, "skill", r + "skill"));
  std::int32_t flags = 0;
  if (const auto aim = l.find(o, "aim")) {
    append_point(l, *aim, r + "aim", t.plan_aim_x, t.plan_aim_y);
    flags |= kPlanAim;
  } else {
    t.plan_aim_x.push_back(0), t.plan_aim_y.push_back(0);
  }
  if (const auto target = l.find(o, "target")) {
    append_point(l, *target, r + "target", t.plan_target_x, t.plan_target_y);
    flags |= kPlanTarget;
  } else {
    t.plan_target_x.push_back(0), t.plan_target_y.push_back(0);
  }
  t.plan_flags.push_back(flags);
  std::int32_t points = 0;
  l.each(o, "path", r, [&](element point, const std::string& q) {
    append_point(l, point, q, t.path_x, t.path_y);
    ++points;
  });
  t.plan_path_n.push_back(points);
}

void read_plans(const Line& l, object team, const std::string& p, TeamReplayColumns& t) {
  std::int32_t plans = 0;
  l.each(team, "robots", p, [&](element e, const std::string& r) {
    read_plan(l, l.object_of(e, r), r + ".", t);
    ++plans;
  });
  t.plan_n.push_back(plans);
}

void read_plays(const Line& l, object team, const std::string& p, TeamReplayColumns& t) {
  std::int32_t running = -1, weights = 0, started = 0, ended = 0;
  if (const auto found = l.find(team, "plays")) {
    const std::string q = p + "plays.";
    const object plays = l.object_of(*found, p + "plays");
    if (const auto r = l.find(plays, "running"); r && !r->is_null()) {
      const object o = l.object_of(*r, q + "running");
      running = l.text(l.require(o, "play", q + "running.play"), q + "running.play");
    }
    l.each(plays, "started", q, [&](element e, const std::string& s) {
      const object o = l.object_of(e, s);
      t.started_play.push_back(l.text(l.require(o, "play", s + ".play"), s + ".play"));
      const auto entry = l.find(o, "entry");
      t.started_entry.push_back(entry ? l.integer(*entry, s + ".entry") : -1);
      ++started;
    });
    l.each(plays, "ended", q, [&](element e, const std::string& s) {
      const object o = l.object_of(e, s);
      t.ended_play.push_back(l.text(l.require(o, "play", s + ".play"), s + ".play"));
      t.ended_result.push_back(l.optional_text(o, "result", s + ".result"));
      ++ended;
    });
    l.each(plays, "weights", q, [&](element e, const std::string& s) {
      t.weight.push_back(milli(l.number(e, s)));
      ++weights;
    });
  }
  t.play.push_back(running);
  t.weight_n.push_back(weights);
  t.started_n.push_back(started);
  t.ended_n.push_back(ended);
}

void read_team(const Line& l, std::optional<object> teams, const char* colour,
               TeamReplayColumns& t) {
  const std::string p = std::string("teams.") + colour + ".";
  std::optional<element> found;
  if (teams) found = l.find(*teams, colour);
  if (!found) {
    for (ReplayColumn* c :
         {&t.ball_n, &t.own_n, &t.opp_n, &t.plan_n, &t.weight_n, &t.started_n, &t.ended_n})
      c->push_back(0);
    t.play.push_back(-1);
    return;
  }
  const object team = l.object_of(*found, p.substr(0, p.size() - 1));
  read_belief(l, team, p, t);
  read_plans(l, team, p, t);
  read_plays(l, team, p, t);
}

void read_frame(const Line& l, object frame, ReplayColumns& c) {
  {
    std::string_view type;
    if (!l.find(frame, "type") || frame["type"].get(type) != simdjson::SUCCESS || type != "frame")
      l.fail("type", "not a frame line (expected \"type\": \"frame\")");
  }
  c.tick.push_back(l.integer(l.require(frame, "tick", "tick"), "tick"));
  c.phase.push_back(l.optional_text(frame, "phase", "phase"));
  c.referee.push_back(l.optional_text(frame, "referee", "referee"));
  std::int32_t yellow = 0, blue = 0;
  if (const auto score = l.find(frame, "score")) {
    const object o = l.object_of(*score, "score");
    if (const auto y = l.find(o, "yellow")) yellow = l.integer(*y, "score.yellow");
    if (const auto b = l.find(o, "blue")) blue = l.integer(*b, "score.blue");
  }
  c.score_yellow.push_back(yellow);
  c.score_blue.push_back(blue);
  const object ball = l.object_of(l.require(frame, "ball", "ball"), "ball");
  c.ball_x.push_back(l.milli_of(ball, "x", "ball."));
  c.ball_y.push_back(l.milli_of(ball, "y", "ball."));
  std::int32_t robots = 0;
  l.array_of(l.require(frame, "robots", "robots"), "robots");
  l.each(frame, "robots", "", [&](element e, const std::string& path) {
    const std::string r = path + ".";
    const object o = l.object_of(e, path);
    const std::int32_t team = l.colour(l.require(o, "team", r + "team"), r + "team");
    const std::int32_t id = l.integer(l.require(o, "id", r + "id"), r + "id");
    c.robot_key.push_back(16 * team + id);
    c.robot_x.push_back(l.milli_of(o, "x", r));
    c.robot_y.push_back(l.milli_of(o, "y", r));
    const auto theta = l.find(o, "theta");
    c.robot_theta.push_back(theta ? milli(l.number(*theta, r + "theta")) : 0);
    ++robots;
  });
  c.robot_n.push_back(robots);
  std::int32_t events = 0;
  l.each(frame, "events", "", [&](element e, const std::string& path) {
    const std::string r = path + ".";
    const object o = l.object_of(e, path);
    c.event_kind.push_back(l.text(l.require(o, "kind", r + "kind"), r + "kind"));
    const auto team = l.find(o, "team");
    c.event_team.push_back(team && !team->is_null() ? l.colour(*team, r + "team") : -1);
    c.event_detail.push_back(l.optional_text(o, "detail", r + "detail"));
    ++events;
  });
  c.event_n.push_back(events);
  std::optional<object> teams;
  if (const auto found = l.find(frame, "teams")) teams = l.object_of(*found, "teams");
  read_team(l, teams, "yellow", c.teams[0]);
  read_team(l, teams, "blue", c.teams[1]);
}

void clear(ReplayColumns& c) {
  const auto empty = [](const char*, ReplayColumn& column, const ReplayColumn*) { column.clear(); };
  for_each_frame_column(c, empty);
  for (TeamReplayColumns& t : c.teams) for_each_team_column(t, empty);
}

}  // namespace

std::size_t read_replay_log(const std::filesystem::path& log, std::size_t chunk_frames,
                            ReplayStrings& strings, const ReplayLogHandlers& handlers) {
  OpenLog open = open_log(log);
  std::istream& in = open.in;
  handlers.header(open.header);
  std::string text;
  simdjson::dom::parser parser;
  ReplayColumns columns;
  std::size_t frames = 0;
  std::string name;
  for (std::int64_t number = 2; read_line(in, text, log.string(), number); ++number) {
    name = log.string() + ":" + std::to_string(number);
    // simdjson reads up to SIMDJSON_PADDING bytes past the text; the spare capacity holds them.
    if (text.capacity() - text.size() < simdjson::SIMDJSON_PADDING)
      text.reserve(text.size() + simdjson::SIMDJSON_PADDING);
    element doc;
    if (const auto error = parser.parse(text).get(doc); error != simdjson::SUCCESS)
      throw InputError(name + ": not JSON (" + simdjson::error_message(error) + ")");
    const Line line(name, strings);
    read_frame(line, line.object_of(doc, "(line)"), columns);
    if (++frames % chunk_frames == 0) {
      handlers.chunk(columns);
      clear(columns);
    }
  }
  if (in.bad()) throw InputError(log.string() + ": cannot read file");
  if (columns.frames() > 0) handlers.chunk(columns);
  if (frames == 0) throw InputError(log.string() + ": no frame lines");
  return frames;
}

}  // namespace arena
