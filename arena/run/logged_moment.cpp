// A moment of a logged match read back; see logged_moment.h for what is carried over.
#include "arena/run/logged_moment.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <string_view>

#include <nlohmann/json.hpp>

#include "arena/io/json_spans.h"
#include "arena/log/match_log.h"

namespace arena {

namespace {

using sim::wire::RefereeCommand;
using sim::wire::TeamColour;
using sim::wire::Time;
using sim::wire::Vec2;
using Value = nlohmann::json;

// Every RefBox character (the list scenario events accept).
constexpr std::string_view kRefBoxCharacters = "HSs 1h2kKfFiIpPgGtTzcyYrR";
// The perception window: the frames of the last 20 s warm a team's tracker and world model, long
// enough to reach back to the start of most running plays (a play's default timeout), whose
// belief then binds the play's side-dependent coordinates as it did (stp/team.h, warm_start).
constexpr double kWarmWindowS = 20.0;
// The ball's speeds of the last second tell its friction phase.
constexpr std::size_t kSpeedLines = 30;
// The last touch is looked for in the last 10 s, within this gap between a robot and the ball.
constexpr double kTouchWindowS = 10.0;
constexpr double kTouchGapM = 0.005;

// Where a message points: "LOG:LINE".
std::string where(const std::filesystem::path& log, std::int64_t line) {
  return log.string() + ":" + std::to_string(line);
}

// The members of an object's text as spans (io/json_spans.h); `offset` is that of the text in the
// line, for the column of a message.
void scan(std::string_view text, std::vector<JsonSpan>& spans, const std::string& at,
          std::size_t offset = 0) {
  if (const auto error = object_spans(text, spans))
    throw InputError(at + ":" + std::to_string(offset + error->offset + 1) + ": " + error->what);
}

// One member among `spans`, parsed; nothing when absent.
std::optional<Value> member(const std::vector<JsonSpan>& spans, std::string_view key,
                            const std::string& at) {
  const JsonSpan* span = find_span(spans, key);
  if (span == nullptr) return std::nullopt;
  try {
    return Value::parse(span->value);
  } catch (const Value::exception& e) {
    throw InputError(at + ": key '" + std::string(key) + "': " + e.what());
  }
}

// A value's member as a type, else an InputError naming the line and key.
template <typename T>
T get(const Value& object, const char* key, const std::string& at, const std::string& path) {
  try {
    return object.at(key).get<T>();
  } catch (const Value::exception&) {
    throw InputError(at + ": key '" + path + "." + key + "': missing or of the wrong type");
  }
}

std::optional<TeamColour> colour_of(const Value& v) {
  if (!v.is_string()) return std::nullopt;
  return team_colour_from_string(v.get<std::string>());
}

std::optional<sim::GamePhase> phase_from(std::string_view name) {
  for (int p = 0; p <= static_cast<int>(sim::GamePhase::kEnded); ++p) {
    const auto phase = static_cast<sim::GamePhase>(p);
    if (phase_name(phase) == name) return phase;
  }
  return std::nullopt;
}

bool clock_runs(sim::GamePhase p) {
  return p == sim::GamePhase::kStopped || p == sim::GamePhase::kKickoff ||
         p == sim::GamePhase::kPenalty || p == sim::GamePhase::kRestartReady ||
         p == sim::GamePhase::kRunning;
}

struct LoggedEvent {
  std::int64_t tick = 0;
  std::string kind;
  std::optional<TeamColour> team;
  std::string detail;
};

// The operator's command an event records, from its detail (referee.cpp writes the command's
// description, after "operator: " for a command that is a decision of its own kind).
std::optional<RefereeCommand> operator_command(const LoggedEvent& e) {
  for (char ch : kRefBoxCharacters) {
    const RefereeCommand c = *sim::wire::referee_command_from_char(ch);
    const std::string d(sim::wire::describe(c));
    if (e.detail == d || e.detail == "operator: " + d ||
        e.detail == d + " after the end of the match, ignored")
      return c;
  }
  return std::nullopt;
}

// The referee's decisions replayed from the judged events, by the rules of sim/referee.cpp: the
// characters each decision issued and when, the restart it left waiting, the restart in progress
// and the half and its clock.
class RefereeReplay {
 public:
  explicit RefereeReplay(const sim::WorldConfig& c)
      : config_(c),
        rate_{c.physics.physics_hz},
        delay_(rate_.ticks(c.referee.restart_delay_s)),
        latency_(rate_.ticks(c.referee.latency_s)) {}

  void on_event(const LoggedEvent& e, Vec2 line_ball) {
    issue_pending_until(e.tick);
    const bool by_operator = e.kind == "operator" || e.detail.rfind("operator: ", 0) == 0;
    if (by_operator) {
      if (const auto c = operator_command(e)) apply_operator(*c, e.tick, e.detail);
      return;
    }
    const TeamColour team = e.team.value_or(TeamColour::kYellow);
    const sim::RefereeConfig& r = config_.referee;
    if (e.kind == "goal") {
      issue(e.tick, sim::wire::goal_for(team));
      stop_for({sim::RestartKind::kKickoff,
                sim::wire::opponent(team),
                {},
                Time{e.tick + delay_},
                "kickoff after the goal by " + std::string(sim::wire::to_string(team))},
               e.tick);
    } else if (e.kind == "kickoff") {
      issue(e.tick, sim::wire::kickoff_for(team));
      pending_.reset();
      prepare(team, Vec2{}, e.tick);
    } else if (e.kind == "penalty") {
      const Vec2 mark = config_.field.penalty_mark(defended_goal_sign(sim::wire::opponent(team)));
      stop_for(
          {sim::RestartKind::kPenalty, team, mark, Time{e.tick + delay_}, "penalty: " + e.detail},
          e.tick);
    } else if (e.kind == "free_kick") {
      // The referee put the ball on the free kick's spot at once: the line shows it there.
      stop_for({sim::RestartKind::kDirectFreeKick, team, line_ball, Time{e.tick + delay_},
                "free kick: " + e.detail},
               e.tick);
    } else if (e.kind == "ready") {
      issue(e.tick, RefereeCommand::kReady);
      phase_since_ = Time{e.tick};
    } else if (e.kind == "force_start") {
      issue(e.tick, RefereeCommand::kForceStart);
    } else if (e.kind == "first_half") {
      issue(e.tick, RefereeCommand::kFirstHalf);
      start_half(1, e.tick);
      yellow_defends_negative_x_ = true;
      stop_for({sim::RestartKind::kKickoff,
                r.first_kickoff,
                {},
                Time{e.tick + delay_},
                "first half kickoff"},
               e.tick);
    } else if (e.kind == "half_time") {
      issue(e.tick, RefereeCommand::kHalfTime);
      phase_since_ = Time{e.tick};
      pending_.reset();
    } else if (e.kind == "second_half") {
      issue(e.tick, RefereeCommand::kSecondHalf);
      if (half_ == 1) yellow_defends_negative_x_ = !yellow_defends_negative_x_;
      start_half(2, e.tick);
      stop_for({sim::RestartKind::kKickoff,
                sim::wire::opponent(r.first_kickoff),
                {},
                Time{e.tick + delay_},
                "second half kickoff"},
               e.tick);
    } else if (e.kind == "end") {
      issue(e.tick, RefereeCommand::kHalt);
      pending_.reset();
    }
  }

  // A frame line: a restart due by its tick is issued, and a line whose phase stops the clock
  // stops it for a camera period.
  void on_line(std::int64_t tick, sim::GamePhase phase, std::int64_t period) {
    issue_pending_until(tick);
    if (tick > half_start_ && !clock_runs(phase)) stopped_ticks_ += period;
  }

  sim::RefereeState state(std::int64_t tick) const {
    sim::RefereeState s;
    s.now = Time{tick};
    s.half = half_;
    s.yellow_defends_negative_x = yellow_defends_negative_x_;
    s.half_ticks = std::max<std::int64_t>(0, tick - half_start_ - stopped_ticks_);
    s.pending = pending_;
    s.restart_team = restart_team_;
    s.restart_spot_m = restart_spot_m_;
    s.phase_since = phase_since_;
    return s;
  }

  // When the teams got a character delivered in the frame line of `tick` (after `previous`):
  // its issue tick plus the latency, matched in order against what the decisions issued; the
  // line's tick when it matches nothing (the force start a scenario gives at setup).
  Time delivery_of(RefereeCommand c, std::int64_t previous, std::int64_t tick) {
    while (!deliveries_.empty() && deliveries_.front().first.tick <= previous)
      deliveries_.pop_front();
    if (deliveries_.empty() || deliveries_.front().second != c ||
        deliveries_.front().first.tick > tick)
      return Time{tick};
    const Time at = deliveries_.front().first;
    deliveries_.pop_front();
    return at;
  }

  // Issued at or before `tick` and not delivered by it.
  std::vector<std::pair<Time, RefereeCommand>> in_flight(std::int64_t tick) const {
    std::vector<std::pair<Time, RefereeCommand>> out;
    for (const auto& [at, c] : issued_)
      if (at.tick <= tick && at.tick + latency_ > tick) out.push_back({at, c});
    return out;
  }

 private:
  int defended_goal_sign(TeamColour t) const {
    const int yellow = yellow_defends_negative_x_ ? -1 : 1;
    return t == TeamColour::kYellow ? yellow : -yellow;
  }

  void issue(std::int64_t tick, RefereeCommand c) {
    deliveries_.push_back({Time{tick + latency_}, c});
    issued_.push_back({Time{tick}, c});
    while (!issued_.empty() && issued_.front().first.tick + latency_ < tick) issued_.pop_front();
  }

  void stop_for(sim::PendingRestart restart, std::int64_t tick) {
    issue(tick, RefereeCommand::kStop);
    pending_ = std::move(restart);
  }

  void prepare(TeamColour team, std::optional<Vec2> spot, std::int64_t tick) {
    restart_team_ = team;
    restart_spot_m_ = spot;
    phase_since_ = Time{tick};
  }

  void start_half(int half, std::int64_t tick) {
    half_ = half;
    half_start_ = tick;
    stopped_ticks_ = 0;
  }

  // A penalty or free kick command is issued without an event of its own, restart_delay_s after
  // its decision; a kickoff command has its event.
  void issue_pending_until(std::int64_t tick) {
    if (!pending_ || pending_->at.tick > tick || pending_->kind == sim::RestartKind::kKickoff)
      return;
    const sim::PendingRestart r = *pending_;
    pending_.reset();
    const bool penalty = r.kind == sim::RestartKind::kPenalty;
    issue(r.at.tick,
          penalty ? sim::wire::penalty_for(r.team) : sim::wire::direct_free_kick_for(r.team));
    prepare(r.team, r.spot_m, r.at.tick);
  }

  void apply_operator(RefereeCommand c, std::int64_t tick, const std::string& detail) {
    issue(tick, c);
    if (detail.find("after the end of the match") != std::string::npos) return;
    const std::optional<TeamColour> team = sim::wire::team_of(c);
    switch (c) {
      case RefereeCommand::kStop:
      case RefereeCommand::kTimeoutEnd:
        if (pending_) pending_->at = Time{tick + delay_};
        break;
      case RefereeCommand::kForceStart:
        pending_.reset();
        break;
      case RefereeCommand::kReady:
        phase_since_ = Time{tick};
        break;
      case RefereeCommand::kKickoffYellow:
      case RefereeCommand::kKickoffBlue:
        pending_.reset();
        prepare(*team, Vec2{}, tick);
        break;
      case RefereeCommand::kPenaltyYellow:
      case RefereeCommand::kPenaltyBlue:
        pending_.reset();
        prepare(*team, config_.field.penalty_mark(defended_goal_sign(sim::wire::opponent(*team))),
                tick);
        break;
      case RefereeCommand::kDirectFreeYellow:
      case RefereeCommand::kDirectFreeBlue:
      case RefereeCommand::kIndirectFreeYellow:
      case RefereeCommand::kIndirectFreeBlue:
        pending_.reset();
        prepare(*team, std::nullopt, tick);
        break;
      default:
        break;
    }
  }

  sim::WorldConfig config_;
  sim::wire::TickRate rate_;
  std::int64_t delay_;
  std::int64_t latency_;
  int half_ = 1;
  bool yellow_defends_negative_x_ = true;
  std::int64_t half_start_ = 0;
  std::int64_t stopped_ticks_ = 0;
  std::optional<sim::PendingRestart> pending_;
  TeamColour restart_team_ = TeamColour::kYellow;
  std::optional<Vec2> restart_spot_m_;
  Time phase_since_;
  std::deque<std::pair<Time, RefereeCommand>> issued_;
  std::deque<std::pair<Time, RefereeCommand>> deliveries_;  // not yet seen delivered
};

std::vector<LoggedEvent> events_of(const Value& list, const std::string& at) {
  std::vector<LoggedEvent> out;
  if (!list.is_array()) throw InputError(at + ": key 'events': expected a list");
  for (const Value& e : list) {
    LoggedEvent event;
    event.tick = get<std::int64_t>(e, "tick", at, "events[]");
    event.kind = get<std::string>(e, "kind", at, "events[]");
    event.team = e.contains("team") ? colour_of(e["team"]) : std::nullopt;
    event.detail = get<std::string>(e, "detail", at, "events[]");
    out.push_back(std::move(event));
  }
  return out;
}

sim::RobotTruth robot_truth(const Value& r, const std::string& at) {
  sim::RobotTruth t;
  const auto colour = colour_of(r.value("team", Value()));
  if (!colour) throw InputError(at + ": key 'robots[].team': expected \"yellow\" or \"blue\"");
  t.team = *colour;
  t.id = get<int>(r, "id", at, "robots[]");
  t.pos_m = {get<double>(r, "x", at, "robots[]"), get<double>(r, "y", at, "robots[]")};
  t.theta_rad = get<double>(r, "theta", at, "robots[]");
  t.vel_mps = {r.value("vx", 0.0), r.value("vy", 0.0)};
  t.omega_radps = r.value("omega", 0.0);
  return t;
}

std::vector<sim::wire::RadioPacket> packets_of(const Value& robots, const std::string& at) {
  std::vector<sim::wire::RadioPacket> out;
  if (!robots.is_array()) return out;
  for (const Value& r : robots) {
    if (!r.contains("packet")) continue;
    const Value& p = r["packet"];
    sim::wire::RadioPacket packet;
    packet.robot_id = get<int>(r, "id", at, "robots[]");
    packet.vx_mps = get<double>(p, "vx", at, "robots[].packet");
    packet.vy_mps = get<double>(p, "vy", at, "robots[].packet");
    packet.omega_radps = get<double>(p, "omega", at, "robots[].packet");
    packet.kick_speed_mps = get<double>(p, "kick", at, "robots[].packet");
    packet.dribble = get<bool>(p, "dribble", at, "robots[].packet");
    out.push_back(packet);
  }
  return out;
}

// A team's "plays" in a frame line: the rule's updates in the engine's order (late credits come
// before the end of the running play within a frame), the last start, the running play.
struct PlaysReader {
  LoggedTeam& team;
  std::optional<stp::plays::ResumedPlay> last_started;

  void name_entry(const Value& record, const std::string& at) {
    const auto entry = get<std::size_t>(record, "entry", at, "plays");
    if (team.entry_names.size() <= entry) team.entry_names.resize(entry + 1);
    team.entry_names[entry] = get<std::string>(record, "play", at, "plays");
  }

  void credit(const Value& record, const char* result_key, const std::string& at) {
    const auto result =
        stp::plays::play_result_from(get<std::string>(record, result_key, at, "plays"));
    if (!result) throw InputError(at + ": key 'plays': not a play result");
    team.warm.credits.push_back({get<std::size_t>(record, "entry", at, "plays"), *result,
                                 get<double>(record, "probability", at, "plays")});
  }

  void read(const Value& plays, const std::string& at) {
    for (const Value& r : plays.value("late_credits", Value::array())) credit(r, "late_result", at);
    for (const Value& r : plays.value("ended", Value::array())) {
      name_entry(r, at);
      if (r.value("credited", false)) credit(r, "result", at);
    }
    for (const Value& r : plays.value("started", Value::array())) {
      name_entry(r, at);
      stp::plays::ResumedPlay p;
      p.entry = get<std::size_t>(r, "entry", at, "plays");
      p.start_s = get<double>(r, "start_t", at, "plays");
      p.probability = get<double>(r, "probability", at, "plays");
      last_started = p;
    }
    if (plays.contains("weights")) team.weights = plays["weights"].get<std::vector<double>>();
    team.running_play.reset();
    team.warm.play.reset();
    const Value& running = plays.value("running", Value());
    if (!running.is_object() || !last_started) return;
    stp::plays::ResumedPlay p = *last_started;
    p.step = get<std::size_t>(running, "step", at, "plays.running");
    for (const Value& role : running.value("roles", Value::array()))
      p.roles.push_back(role.is_number_integer() ? std::optional<int>(role.get<int>())
                                                 : std::nullopt);
    team.running_play = get<std::string>(running, "play", at, "plays.running");
    team.warm.play = p;
  }
};

// The ball's friction phase at the last of `speeds` (one a frame line, `dt_s` apart; sliding
// decelerates at slide_decel_mps2, rolling at roll_decel_mps2).
sim::BallState ball_state(const sim::BallTruth& ball, const std::deque<double>& speeds, double dt_s,
                          const sim::BallConfig& config) {
  sim::BallState s{ball, sim::BallPhase::kStopped, 0.0};
  const double speed = ball.vel_mps.norm();
  if (speed == 0.0) return s;
  const double middle = 0.5 * (config.slide_decel_mps2 + config.roll_decel_mps2);
  const auto sliding_between = [&](std::size_t i) {
    return (speeds[i - 1] - speeds[i]) / dt_s > middle &&
           (speeds[i - 1] - speeds[i]) / dt_s < 2 * config.slide_decel_mps2;
  };
  const std::size_t n = speeds.size();
  if (n >= 2 && !sliding_between(n - 1)) {
    s.phase = sim::BallPhase::kRolling;
    s.slide_start_speed_mps = speed / config.roll_ratio;
    return s;
  }
  std::size_t first = n - 1;
  while (first >= 1 && sliding_between(first)) --first;
  s.phase = sim::BallPhase::kSliding;
  s.slide_start_speed_mps = std::max(speed, n > 0 ? speeds[first] : speed);
  return s;
}

// The robot of one team alone within touching distance of the ball, if any.
std::optional<sim::BallTouch> lone_toucher(const LogFrameLine& line, const sim::WorldConfig& c) {
  std::optional<sim::BallTouch> nearest;
  double best = 0.0;
  std::array<bool, 2> touching{};
  const double reach = c.robot.radius_m + c.ball.radius_m + kTouchGapM;
  for (const LoggedRobot& r : line.robots) {
    const double d = (r.pos_m - line.ball_m).norm();
    if (d > reach) continue;
    touching[sim::wire::index(r.team)] = true;
    if (!nearest || d < best) nearest = sim::BallTouch{r.team, r.id}, best = d;
  }
  if (touching[0] == touching[1]) return std::nullopt;
  return nearest;
}

class MomentReader {
 public:
  MomentReader(const std::filesystem::path& log, std::int64_t frame)
      : log_(log), frame_(frame), stream_(log), replay_(stream_.header().config) {
    const sim::WorldConfig& c = stream_.header().config;
    rate_ = sim::wire::TickRate{c.physics.physics_hz};
    period_ = std::max<std::int64_t>(1, c.physics.physics_hz / c.camera.frame_hz);
    vision_latency_ = rate_.ticks(c.camera.latency_s);
    const double frame_s = rate_.seconds(period_);
    warm_lines_ = static_cast<std::int64_t>(std::ceil(kWarmWindowS / frame_s));
    touch_lines_ = static_cast<std::int64_t>(std::ceil(kTouchWindowS / frame_s));
    moment_.header = stream_.header();
    moment_.frame = frame;
  }

  LoggedMoment read() {
    LogFrameLine line;
    std::int64_t index = 0;
    for (; index <= frame_; ++index) {
      LogParts parts;
      parts.robots = index >= frame_ - touch_lines_;
      for (TeamColour t : sim::wire::kBothTeams)
        parts.detections[sim::wire::index(t)] = index > frame_ - warm_lines_;
      if (!stream_.next(line, parts)) break;
      take(line, index);
    }
    if (index <= frame_) {
      std::int64_t frames = index;
      while (stream_.next(line, LogParts{false, {false, false}})) ++frames;
      throw InputError(log_.string() + ": --frame " + std::to_string(frame_) +
                       " is out of range: the log has " + std::to_string(frames) + " frame lines" +
                       (frames > 0 ? ", 0 to " + std::to_string(frames - 1) : std::string()));
    }
    return std::move(moment_);
  }

 private:
  void take(const LogFrameLine& line, std::int64_t index) {
    const std::string at = where(log_, line.line);
    scan(stream_.text(), spans_, at);
    const auto phase = phase_from(line.phase);
    if (!phase) throw InputError(at + ": key 'phase': not a game phase: \"" + line.phase + "\"");
    if (const auto events = member(spans_, "events", at)) {
      for (const LoggedEvent& e : events_of(*events, at)) replay_.on_event(e, line.ball_m);
    }
    replay_.on_line(line.tick, *phase, period_);
    for (char c : line.delivered) {
      const RefereeCommand command = *sim::wire::referee_command_from_char(c);
      const Time at = replay_.delivery_of(command, previous_tick_, line.tick);
      for (LoggedTeam& team : moment_.teams) team.warm.referee.push_back({at, command});
    }
    previous_tick_ = line.tick;
    if (!line.robots.empty()) {
      if (const auto touch = lone_toucher(line, stream_.header().config)) last_toucher_ = touch;
    }
    const bool warm = index > frame_ - warm_lines_;
    if (warm) {
      const auto ball = member(spans_, "ball", at);
      speeds_.push_back(std::hypot(ball->value("vx", 0.0), ball->value("vy", 0.0)));
      if (speeds_.size() > kSpeedLines) speeds_.pop_front();
    }
    if (const JsonSpan* teams = find_span(spans_, "teams")) read_teams(*teams, line, warm, at);
    if (index == frame_) finish(line, *phase, at);
  }

  // Of each team's entry only its plays, and in the warm window its robots' packets, are parsed.
  void read_teams(const JsonSpan& teams, const LogFrameLine& line, bool warm,
                  const std::string& at) {
    scan(teams.value, team_spans_, at, teams.offset);
    for (TeamColour t : sim::wire::kBothTeams) {
      const JsonSpan* entry = find_span(team_spans_, sim::wire::to_string(t));
      if (entry == nullptr) continue;
      scan(entry->value, part_spans_, at, teams.offset + entry->offset);
      const std::size_t i = sim::wire::index(t);
      if (const auto plays = member(part_spans_, "plays", at)) plays_[i].read(*plays, at);
      if (!warm) continue;
      const auto robots = member(part_spans_, "robots", at);
      last_packets_[i] = robots ? packets_of(*robots, at) : std::vector<sim::wire::RadioPacket>{};
      const std::vector<sim::wire::DetectionFrame>& frames = line.detections[i];
      for (std::size_t f = 0; f < frames.size(); ++f) {
        stp::WarmFrame w;
        w.detections = frames[f];
        w.detections.capture_time = Time{frames[f].sequence * period_};
        w.delivered = w.detections.capture_time + vision_latency_;
        // The robots of a line are what the team did on the newest frame it processed.
        if (f + 1 == frames.size()) w.packets = last_packets_[i];
        moment_.teams[i].warm.frames.push_back(std::move(w));
      }
    }
  }

  void finish(const LogFrameLine& line, sim::GamePhase phase, const std::string& at) {
    const sim::WorldConfig& c = stream_.header().config;
    moment_.line = line.line;
    moment_.phase = line.phase;
    sim::WorldState& w = moment_.world;
    w.now = Time{line.tick};
    const Value ball = *member(spans_, "ball", at);
    const sim::BallTruth truth{
        {get<double>(ball, "x", at, "ball"), get<double>(ball, "y", at, "ball")},
        {ball.value("vx", 0.0), ball.value("vy", 0.0)}};
    w.ball = ball_state(truth, speeds_, rate_.seconds(period_), c.ball);
    const auto robots = member(spans_, "robots", at);
    for (const Value& r : robots ? *robots : Value::array()) {
      sim::RobotState state{robot_truth(r, at), {}, false};
      for (const sim::wire::RadioPacket& p : last_packets_[sim::wire::index(state.truth.team)]) {
        if (p.robot_id != state.truth.id) continue;
        state.command = p;
        state.has_command = true;
      }
      w.robots.push_back(state);
    }
    w.referee = replay_.state(line.tick);
    w.referee.phase = phase;
    w.referee.score = line.score;
    if (line.referee) w.referee.last_command = sim::wire::referee_command_from_char(*line.referee);
    w.referee.last_toucher = last_toucher_;
    w.referee.ball_m = truth.pos_m;
    w.referee_in_flight = replay_.in_flight(line.tick);
  }

  std::filesystem::path log_;
  std::int64_t frame_;
  LogStream stream_;
  RefereeReplay replay_;
  sim::wire::TickRate rate_{240};
  std::int64_t period_ = 8;
  std::int64_t vision_latency_ = 0;
  std::int64_t warm_lines_ = 30;
  std::int64_t touch_lines_ = 300;
  std::int64_t previous_tick_ = -1;  // of the frame line before
  LoggedMoment moment_;
  std::vector<JsonSpan> spans_;  // of the line, of its "teams", of one team's entry
  std::vector<JsonSpan> team_spans_;
  std::vector<JsonSpan> part_spans_;
  std::deque<double> speeds_;
  std::optional<sim::BallTouch> last_toucher_;
  std::array<PlaysReader, 2> plays_{PlaysReader{moment_.teams[0], {}},
                                    PlaysReader{moment_.teams[1], {}}};
  std::array<std::vector<sim::wire::RadioPacket>, 2> last_packets_;
};

}  // namespace

Result<LoggedMoment> read_logged_moment(const std::filesystem::path& log, std::int64_t frame) {
  try {
    if (frame < 0)
      throw InputError(log.string() + ": --frame must be at least 0, got " + std::to_string(frame));
    MomentReader reader(log, frame);
    return reader.read();
  } catch (const InputError& e) {
    return e;
  }
}

}  // namespace arena
