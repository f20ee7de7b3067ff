// Match log lines and the summary as JSON; see log.h and docs/log-format.md.
#include "arena/log.h"

#include <cmath>
#include <numbers>

#include "arena/config_json.h"
#include "sim/wire/angle.h"

namespace arena {

namespace {

using sim::wire::TeamColour;

// Box2D keeps turning angles without bound; the log gives headings in (-pi, pi].
using sim::wire::wrap_angle;

void put_vec(Json& into, const char* x_key, const char* y_key, sim::wire::Vec2 v) {
  into[x_key] = round_for_log(v.x);
  into[y_key] = round_for_log(v.y);
}

Json ball_json(const sim::BallTruth& ball) {
  Json j = Json::object();
  put_vec(j, "x", "y", ball.pos_m);
  put_vec(j, "vx", "vy", ball.vel_mps);
  return j;
}

Json robot_json(const sim::RobotTruth& robot) {
  Json j = Json::object();
  j["team"] = std::string(sim::wire::to_string(robot.team));
  j["id"] = robot.id;
  put_vec(j, "x", "y", robot.pos_m);
  j["theta"] = round_for_log(wrap_angle(robot.theta_rad));
  put_vec(j, "vx", "vy", robot.vel_mps);
  j["omega"] = round_for_log(robot.omega_radps);
  return j;
}

Json score_json(const sim::Score& score) {
  return Json{{"yellow", score.yellow}, {"blue", score.blue}};
}

Json command_json(std::optional<sim::wire::RefereeCommand> command) {
  if (!command) return nullptr;
  return std::string(1, sim::wire::to_char(*command));
}

Json belief_ball_json(const stp::tracking::BallBelief& ball) {
  if (!ball.valid) return nullptr;
  Json j = Json::object();
  put_vec(j, "x", "y", ball.pos_m);
  put_vec(j, "vx", "vy", ball.vel_mps);
  j["seen"] = ball.seen;
  if (ball.on_dribbler_of) {
    const bool own = ball.on_dribbler_of->side == stp::tracking::Side::kOwn;
    j["on_dribbler_of"] = Json{{"side", own ? "own" : "opponent"}, {"id", ball.on_dribbler_of->id}};
  }
  return j;
}

Json belief_own_json(const stp::tracking::OwnRobotBelief& robot) {
  Json j = Json::object();
  j["id"] = robot.id;
  put_vec(j, "x", "y", robot.pos_m);
  j["theta"] = round_for_log(wrap_angle(robot.theta_rad));
  put_vec(j, "vx", "vy", robot.vel_mps);
  return j;
}

Json belief_opponent_json(const stp::tracking::OpponentBelief& robot) {
  Json j = Json::object();
  j["track"] = robot.track_id;
  put_vec(j, "x", "y", robot.pos_m);
  put_vec(j, "vx", "vy", robot.vel_mps);
  return j;
}

Json counts_json(const stp::vision::VisionCounts& c) {
  return Json{
      {"regions", c.regions}, {"balls", c.balls}, {"own", c.own}, {"opponents", c.opponents}};
}

// [x, y], rounded like every float of a frame line.
Json point_json(sim::wire::Vec2 p) {
  return Json::array({round_for_log(p.x), round_for_log(p.y)});
}

Json packet_json(const sim::wire::RadioPacket& p) {
  Json j = Json::object();
  j["vx"] = round_for_log(p.vx_mps);
  j["vy"] = round_for_log(p.vy_mps);
  j["omega"] = round_for_log(p.omega_radps);
  j["kick"] = round_for_log(p.kick_speed_mps);
  j["dribble"] = p.dribble;
  return j;
}

Json teams_json(const TeamSetups& teams) {
  Json j = Json::object();
  for (TeamColour team : sim::wire::kBothTeams) {
    j[std::string(sim::wire::to_string(team))] = to_json(teams[sim::wire::index(team)]);
  }
  return j;
}

Json radio_json(const sim::RadioStats& stats) {
  return Json{{"sent", stats.sent}, {"lost", stats.lost}, {"delivered", stats.delivered}};
}

}  // namespace

FileLogSink::FileLogSink(const std::filesystem::path& path)
    : out_(path, std::ios::binary | std::ios::trunc) {}

void FileLogSink::write(std::string_view bytes) {
  if (out_) out_.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

bool FileLogSink::close() {
  if (!out_.is_open()) return false;
  out_.flush();
  const bool good = static_cast<bool>(out_);
  out_.close();
  return good && !out_.fail();
}

double round_for_log(double v) {
  const double r = std::round(v * 1e6) / 1e6;
  return r == 0.0 ? 0.0 : r;  // no "-0.0" in the log
}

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
  Json j = Json::object();
  j["tick"] = event.time.tick;
  j["t"] = round_for_log(rate.seconds(event.time));
  j["kind"] = event.kind;
  j["team"] = event.team ? Json(std::string(sim::wire::to_string(*event.team))) : Json(nullptr);
  j["detail"] = event.detail;
  return j;
}

MatchLog::MatchLog(LogSink& sink) : sink_(sink) {}

void MatchLog::write_line(const Json& line) {
  const std::string text = line.dump() + "\n";
  hash_.update(text);
  sink_.write(text);
}

Json to_json(const sim::WorldConfig& config, const PerceptionConfig& perception) {
  Json j = to_json(config);
  j["perception"] = to_json(perception);
  return j;
}

Json to_json(const TeamBelief& b) {
  Json belief = Json::object();
  belief["ball"] = belief_ball_json(b.belief.ball);
  belief["own"] = Json::array();
  for (const auto& r : b.belief.own) belief["own"].push_back(belief_own_json(r));
  belief["opponents"] = Json::array();
  for (const auto& r : b.belief.opponents) belief["opponents"].push_back(belief_opponent_json(r));
  Json j = Json::object();
  j["belief"] = std::move(belief);
  j["vision"] = counts_json(b.counts);
  if (!b.robots.empty()) {
    j["robots"] = Json::array();
    for (const stp::RobotReport& r : b.robots) j["robots"].push_back(to_json(r));
  }
  if (b.plays) j["plays"] = to_json(*b.plays);
  return j;
}

Json to_json(const stp::RobotReport& r) {
  Json j = Json::object();
  j["id"] = r.id;
  j["tactic"] = r.tactic;
  j["machine"] = r.machine;
  j["skill"] = r.skill;
  j["status"] = stp::tactics::to_string(r.status);
  if (r.aim_m) j["aim"] = point_json(*r.aim_m);
  if (r.target_m) j["target"] = point_json(*r.target_m);
  j["note"] = r.note;
  if (!r.path_m.empty()) {
    Json path = Json::array();
    for (const sim::wire::Vec2& p : r.path_m) path.push_back(point_json(p));
    j["path"] = std::move(path);
  }
  if (!r.plan_status.empty()) j["plan"] = r.plan_status;
  j["packet"] = packet_json(r.packet);
  return j;
}

void MatchLog::write_header(std::uint64_t seed, std::string_view scenario,
                            const sim::WorldConfig& config, const PerceptionConfig& perception,
                            const TeamSetups& teams) {
  Json header = Json::object();
  header["type"] = "header";
  header["format"] = kLogFormat;
  header["version"] = kLogVersion;
  header["seed"] = seed;
  header["scenario"] = scenario;
  header["teams"] = teams_json(teams);
  header["config"] = to_json(config, perception);
  write_line(header);
}

void MatchLog::add_tick(const sim::TickEvents& events) {
  delivered_.insert(delivered_.end(), events.referee.begin(), events.referee.end());
}

void MatchLog::write_frame(const sim::World& world, const sim::WorldTruth& truth,
                           const std::vector<TeamBelief>& beliefs) {
  const sim::Referee& referee = world.referee();
  Json frame = Json::object();
  frame["type"] = "frame";
  frame["tick"] = truth.now.tick;
  frame["t"] = round_for_log(world.rate().seconds(truth.now));
  frame["ball"] = ball_json(truth.ball);
  frame["robots"] = Json::array();
  for (const sim::RobotTruth& r : truth.robots) frame["robots"].push_back(robot_json(r));
  frame["referee"] = command_json(referee.last_command());
  frame["phase"] = phase_name(referee.phase());
  frame["score"] = score_json(referee.score());
  if (!delivered_.empty()) {
    frame["delivered"] = Json::array();
    for (sim::wire::RefereeCommand c : delivered_) frame["delivered"].push_back(command_json(c));
    delivered_.clear();
  }
  const auto& events = referee.events();
  if (events_logged_ < events.size()) {
    frame["events"] = Json::array();
    for (; events_logged_ < events.size(); ++events_logged_) {
      frame["events"].push_back(to_json(events[events_logged_], world.rate()));
    }
  }
  if (!beliefs.empty()) {
    Json teams = Json::object();
    for (const TeamBelief& b : beliefs)
      teams[std::string(sim::wire::to_string(b.team))] = to_json(b);
    frame["teams"] = std::move(teams);
  }
  write_line(frame);
  ++frames_;
}

namespace {

Json transition_rows_json(const stp::skills::TransitionStats& stats) {
  Json rows = Json::array();
  for (const stp::skills::TransitionRow& r : stats.rows()) {
    rows.push_back({{"skill", stp::skills::to_string(r.skill)},
                    {"cause", stp::skills::to_string(r.cause)},
                    {"transition", stp::skills::to_string(r.to)},
                    {"count", r.count},
                    {"percent", round_for_log(r.percent)}});
  }
  return rows;
}

// Table 11 per robot and summed over the team, with the loops each robot's monitor reported.
Json skills_json(const TeamSkillSummary& t, sim::wire::TickRate rate) {
  stp::skills::TransitionStats team;
  Json robots = Json::array();
  for (const stp::RobotSkillStats& r : t.robots) {
    team.merge(r.transitions);
    Json loops = Json::array();
    for (const stp::skills::LoopReport& l : r.loops) {
      loops.push_back({{"kind", stp::skills::to_string(l.kind)},
                       {"skills", {stp::skills::to_string(l.a), stp::skills::to_string(l.b)}},
                       {"count", l.count},
                       {"first_t", round_for_log(rate.seconds(l.first_detected))},
                       {"last_t", round_for_log(rate.seconds(l.last_detected))}});
    }
    robots.push_back({{"id", r.id},
                      {"transitions", transition_rows_json(r.transitions)},
                      {"loops", std::move(loops)}});
  }
  return {
      {"team", transition_rows_json(team)}, {"table", team.table()}, {"robots", std::move(robots)}};
}

}  // namespace

Json to_json(const MatchSummary& s) {
  Json j = Json::object();
  j["format"] = kSummaryFormat;
  j["version"] = kSummaryVersion;
  j["scenario"] = s.scenario;
  j["description"] = s.description;
  j["seed"] = s.seed;
  j["duration_s"] = s.duration_s;
  j["ticks"] = s.ticks;
  j["frames"] = s.frames;
  j["score"] = score_json(s.score);
  j["referee_events"] = Json::array();
  for (const sim::RefereeEvent& e : s.referee_events)
    j["referee_events"].push_back(to_json(e, s.rate));
  j["radio"] = Json{{"yellow", radio_json(s.radio[sim::wire::index(TeamColour::kYellow)])},
                    {"blue", radio_json(s.radio[sim::wire::index(TeamColour::kBlue)])}};
  j["teams"] = teams_json(s.teams);
  if (!s.perception.empty()) {
    Json perception = Json::object();
    for (const PerceptionReport& r : s.perception) {
      perception[std::string(sim::wire::to_string(r.team))] = to_json(r);
    }
    j["perception"] = std::move(perception);
  }
  if (!s.skills.empty()) {
    Json skills = Json::object();
    for (const TeamSkillSummary& t : s.skills)
      skills[std::string(sim::wire::to_string(t.team))] = skills_json(t, s.rate);
    j["skills"] = std::move(skills);
  }
  if (!s.plays.empty()) {
    Json plays = Json::object();
    for (const TeamPlaySummary& t : s.plays)
      plays[std::string(sim::wire::to_string(t.team))] = to_json(t);
    j["plays"] = std::move(plays);
  }
  j["log"] = "log.jsonl";
  j["log_digest"] = s.log_digest;
  j["wall_time_s"] = round_for_log(s.wall_time_s);
  j["speed_factor"] = round_for_log(s.speed_factor());
  j["profile"] = to_json(s.profile);
  return j;
}

double MatchSummary::speed_factor() const {
  return wall_time_s > 0 ? rate.seconds(ticks) / wall_time_s : 0.0;
}

Json to_json(const RunProfile& p) {
  Json j = Json::object();
  j["setup_s"] = round_for_log(p.setup_s);
  j["physics_s"] = round_for_log(p.physics_s);
  j["render_s"] = round_for_log(p.render_s);
  j["vision_s"] = round_for_log(p.vision_s);
  j["tracking_s"] = round_for_log(p.tracking_s);
  j["log_s"] = round_for_log(p.log_s);
  j["total_s"] = round_for_log(p.total_s);
  return j;
}

}  // namespace arena
