// Match log lines as JSON; see match_log.h and docs/log-format.md.
#include "arena/log/match_log.h"

#include <cmath>
#include <numbers>

#include "arena/io/config_json.h"
#include "arena/io/json_writer.h"
#include "arena/io/number_format.h"
#include "sim/wire/angle.h"

namespace arena {

int read_log_header_version(const Json& line, JsonReader& header) {
  if (!line.is_object() || !header.has("type") || header.raw("type") != "header" ||
      !header.has("format") || header.raw("format") != kLogFormat) {
    header.fail_here("not a match log header (expected \"type\": \"header\", \"format\": \"" +
                     std::string(kLogFormat) + "\")");
  }
  int version = 0;
  header.read_required("version", version);
  if (version < 1 || version > kLogVersion) {
    header.fail("version", "this arena reads log versions 1 to " + std::to_string(kLogVersion) +
                               ", got " + std::to_string(version));
  }
  return version;
}

namespace {

using sim::wire::TeamColour;

// Box2D keeps turning angles without bound; the log gives headings in (-pi, pi].
using sim::wire::wrap_angle;

// The frame line and its parts are streamed with a JsonWriter (json_writer.h), in the key order
// and with the bytes the nlohmann objects they replace were dumped with; those objects made a
// line several times dearer (tests/bench/log_frame_bench.cpp). The to_json() functions of
// match_log.h read the writer's bytes back (parsed() below), so each part has one definition and
// its Json value cannot drift from the bytes of the line. The header and the summary, written once,
// are still built as Json.

void put_vec(JsonWriter& out, const char* x_key, const char* y_key, sim::wire::Vec2 v) {
  out.member(x_key, round_for_log(v.x));
  out.member(y_key, round_for_log(v.y));
}

void write_ball(JsonWriter& out, const sim::BallTruth& ball) {
  out.begin_object();
  put_vec(out, "x", "y", ball.pos_m);
  put_vec(out, "vx", "vy", ball.vel_mps);
  out.end_object();
}

void write_robot(JsonWriter& out, const sim::RobotTruth& robot) {
  out.begin_object();
  out.member("team", sim::wire::to_string(robot.team));
  out.member("id", robot.id);
  put_vec(out, "x", "y", robot.pos_m);
  out.member("theta", round_for_log(wrap_angle(robot.theta_rad)));
  put_vec(out, "vx", "vy", robot.vel_mps);
  out.member("omega", round_for_log(robot.omega_radps));
  out.end_object();
}

void write_score(JsonWriter& out, const sim::Score& score) {
  out.begin_object().member("yellow", score.yellow).member("blue", score.blue).end_object();
}

void write_command(JsonWriter& out, std::optional<sim::wire::RefereeCommand> command) {
  if (!command) {
    out.null();
    return;
  }
  const char c = sim::wire::to_char(*command);
  out.value(std::string_view(&c, 1));
}

void write_belief_ball(JsonWriter& out, const stp::tracking::BallBelief& ball) {
  if (!ball.valid) {
    out.null();
    return;
  }
  out.begin_object();
  put_vec(out, "x", "y", ball.pos_m);
  put_vec(out, "vx", "vy", ball.vel_mps);
  out.member("seen", ball.seen);
  if (ball.on_dribbler_of) {
    const bool own = ball.on_dribbler_of->side == stp::tracking::Side::kOwn;
    out.key("on_dribbler_of").begin_object();
    out.member("side", own ? "own" : "opponent").member("id", ball.on_dribbler_of->id);
    out.end_object();
  }
  out.end_object();
}

void write_belief_own(JsonWriter& out, const stp::tracking::OwnRobotBelief& robot) {
  out.begin_object();
  out.member("id", robot.id);
  put_vec(out, "x", "y", robot.pos_m);
  out.member("theta", round_for_log(wrap_angle(robot.theta_rad)));
  put_vec(out, "vx", "vy", robot.vel_mps);
  out.end_object();
}

void write_belief_opponent(JsonWriter& out, const stp::tracking::OpponentBelief& robot) {
  out.begin_object();
  out.member("track", robot.track_id);
  put_vec(out, "x", "y", robot.pos_m);
  put_vec(out, "vx", "vy", robot.vel_mps);
  out.end_object();
}

void write_counts(JsonWriter& out, const stp::vision::VisionCounts& c) {
  out.begin_object();
  out.member("regions", c.regions).member("balls", c.balls);
  out.member("own", c.own).member("opponents", c.opponents);
  out.end_object();
}

// Detections are written to 0.1 mm, 0.1 mrad and 0.001 of confidence, coarser than the rest of a
// frame line: they are a tenth of the camera noise's sigma, and they are the largest added part
// of a line (docs/log-format.md).
double round_detection(double v) {
  const double r = std::round(v * 1e4) / 1e4;
  return r == 0.0 ? 0.0 : r;
}
double round_confidence(double v) {
  const double r = std::round(v * 1e3) / 1e3;
  return r == 0.0 ? 0.0 : r;
}

void write_optional(JsonWriter& out, const std::optional<double>& v) {
  if (v) {
    out.value(round_detection(wrap_angle(*v)));
  } else {
    out.null();
  }
}

// One camera frame's detections: its frame number (capture tick / camera period), the balls as
// [x, y, confidence], own robots as [id, x, y, theta, confidence] (id and theta null when
// vision gave none) and opponents as [x, y, confidence].
void write_detections(JsonWriter& out, const sim::wire::DetectionFrame& d) {
  out.begin_object();
  out.member("frame", d.sequence);
  out.key("balls").begin_array();
  for (const sim::wire::BallDetection& b : d.balls) {
    out.begin_array().value(round_detection(b.pos_m.x)).value(round_detection(b.pos_m.y));
    out.value(round_confidence(b.confidence)).end_array();
  }
  out.end_array();
  out.key("own").begin_array();
  for (const sim::wire::RobotDetection& r : d.own) {
    out.begin_array();
    if (r.id) {
      out.value(*r.id);
    } else {
      out.null();
    }
    out.value(round_detection(r.pos_m.x)).value(round_detection(r.pos_m.y));
    write_optional(out, r.theta_rad);
    out.value(round_confidence(r.confidence)).end_array();
  }
  out.end_array();
  out.key("opponents").begin_array();
  for (const sim::wire::RobotDetection& r : d.opponents) {
    out.begin_array().value(round_detection(r.pos_m.x)).value(round_detection(r.pos_m.y));
    out.value(round_confidence(r.confidence)).end_array();
  }
  out.end_array();
  out.end_object();
}

// [x, y], rounded like every float of a frame line.
void write_point(JsonWriter& out, sim::wire::Vec2 p) {
  out.begin_array().value(round_for_log(p.x)).value(round_for_log(p.y)).end_array();
}

void write_packet(JsonWriter& out, const sim::wire::RadioPacket& p) {
  out.begin_object();
  out.member("vx", round_for_log(p.vx_mps));
  out.member("vy", round_for_log(p.vy_mps));
  out.member("omega", round_for_log(p.omega_radps));
  out.member("kick", round_for_log(p.kick_speed_mps));
  out.member("dribble", p.dribble);
  out.end_object();
}

void write_json(JsonWriter& out, const stp::RobotReport& r) {
  out.begin_object();
  out.member("id", r.id);
  out.member("tactic", r.tactic);
  out.member("machine", r.machine);
  out.member("skill", r.skill);
  out.member("status", stp::tactics::to_string(r.status));
  if (r.aim_m) write_point(out.key("aim"), *r.aim_m);
  if (r.target_m) write_point(out.key("target"), *r.target_m);
  out.member("note", r.note);
  if (!r.path_m.empty()) {
    out.key("path").begin_array();
    for (const sim::wire::Vec2& p : r.path_m) write_point(out, p);
    out.end_array();
  }
  if (!r.plan_status.empty()) out.member("plan", r.plan_status);
  write_packet(out.key("packet"), r.packet);
  out.end_object();
}

void write_json(JsonWriter& out, const TeamBelief& b) {
  out.begin_object();
  out.key("belief").begin_object();
  write_belief_ball(out.key("ball"), b.belief.ball);
  out.key("own").begin_array();
  for (const auto& r : b.belief.own) write_belief_own(out, r);
  out.end_array();
  out.key("opponents").begin_array();
  for (const auto& r : b.belief.opponents) write_belief_opponent(out, r);
  out.end_array();
  out.end_object();
  write_counts(out.key("vision"), b.counts);
  if (!b.detections.empty()) {
    out.key("detections").begin_array();
    for (const sim::wire::DetectionFrame& d : b.detections) write_detections(out, d);
    out.end_array();
  }
  if (!b.robots.empty()) {
    out.key("robots").begin_array();
    for (const stp::RobotReport& r : b.robots) write_json(out, r);
    out.end_array();
  }
  if (b.plays) write_json(out.key("plays"), *b.plays);
  out.end_object();
}

// An event with the rate its time is given in, for parsed().
struct TimedEvent {
  const sim::RefereeEvent& event;
  sim::wire::TickRate rate;
};

void write_json(JsonWriter& out, const TimedEvent& e) {
  out.begin_object();
  out.member("tick", e.event.time.tick);
  out.member("t", round_for_log(e.rate.seconds(e.event.time)));
  out.member("kind", e.event.kind);
  out.key("team");
  if (e.event.team) {
    out.value(sim::wire::to_string(*e.event.team));
  } else {
    out.null();
  }
  out.member("detail", e.event.detail);
  out.end_object();
}

// A part of a frame line as a Json value: its written bytes read back. The parser gives back
// every double exactly (the writer's digits round-trip), so the value dumps to the same bytes.
template <typename T>
Json parsed(const T& part) {
  JsonWriter out;
  write_json(out, part);
  return Json::parse(out.text());
}

}  // namespace

std::string_view phase_name(sim::GamePhase phase) {
  switch (phase) {
    case sim::GamePhase::kPreMatch:
      return "pre_match";
    case sim::GamePhase::kHalted:
      return "halted";
    case sim::GamePhase::kStopped:
      return "stopped";
    case sim::GamePhase::kKickoff:
      return "kickoff";
    case sim::GamePhase::kPenalty:
      return "penalty";
    case sim::GamePhase::kRestartReady:
      return "restart_ready";
    case sim::GamePhase::kRunning:
      return "running";
    case sim::GamePhase::kHalfTime:
      return "half_time";
    case sim::GamePhase::kTimeout:
      return "timeout";
    case sim::GamePhase::kEnded:
      return "ended";
  }
  return "unknown";
}

Json to_json(const sim::RefereeEvent& event, sim::wire::TickRate rate) {
  return parsed(TimedEvent{event, rate});
}

MatchLog::MatchLog(LogSink& sink) : sink_(sink) {}

void MatchLog::write_line(const Json& line) {
  const std::string text = line.dump() + "\n";
  hash_.update(text);
  sink_.write(text);
}

Json to_json(const TeamBelief& b) {
  return parsed(b);
}

Json to_json(const stp::RobotReport& r) {
  return parsed(r);
}

void MatchLog::write_header(std::uint64_t seed, std::string_view scenario,
                            const sim::WorldConfig& config, const PerceptionConfig& perception,
                            const TeamSetups& teams, const TeamCalibrations& calibrations) {
  Json header = Json::object();
  header["type"] = "header";
  header["format"] = kLogFormat;
  header["version"] = kLogVersion;
  header["seed"] = seed;
  header["scenario"] = scenario;
  header["teams"] = to_json(teams);
  for (TeamColour team : sim::wire::kBothTeams) {
    if (const auto& model = calibrations[sim::wire::index(team)])
      header["calibration"][std::string(sim::wire::to_string(team))] = to_json(*model);
  }
  header["config"] = to_json(config, perception);
  write_line(header);
}

void MatchLog::add_tick(const sim::TickEvents& events) {
  delivered_.insert(delivered_.end(), events.referee.begin(), events.referee.end());
}

void MatchLog::write_frame(const sim::World& world, const sim::WorldTruth& truth,
                           const std::vector<TeamBelief>& beliefs) {
  const sim::Referee& referee = world.referee();
  JsonWriter out(8192);
  out.begin_object();
  out.member("type", "frame");
  out.member("tick", truth.now.tick);
  out.member("t", round_for_log(world.rate().seconds(truth.now)));
  write_ball(out.key("ball"), truth.ball);
  out.key("robots").begin_array();
  for (const sim::RobotTruth& r : truth.robots) write_robot(out, r);
  out.end_array();
  write_command(out.key("referee"), referee.last_command());
  out.member("phase", phase_name(referee.phase()));
  write_score(out.key("score"), referee.score());
  if (!delivered_.empty()) {
    out.key("delivered").begin_array();
    for (sim::wire::RefereeCommand c : delivered_) write_command(out, c);
    out.end_array();
    delivered_.clear();
  }
  const auto& events = referee.events();
  if (events_logged_ < events.size()) {
    out.key("events").begin_array();
    for (; events_logged_ < events.size(); ++events_logged_) {
      write_json(out, TimedEvent{events[events_logged_], world.rate()});
    }
    out.end_array();
  }
  if (!beliefs.empty()) {
    out.key("teams").begin_object();
    for (const TeamBelief& b : beliefs) write_json(out.key(sim::wire::to_string(b.team)), b);
    out.end_object();
  }
  out.end_object().raw("\n");
  hash_.update(out.text());
  sink_.write(out.text());
  ++frames_;
}

}  // namespace arena
