// Game-quality figures from ground truth (game_quality.h; definitions in docs/log-format.md).
#include "arena/run/game_quality.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

#include "arena/io/number_format.h"
#include "stp/team.h"

namespace arena {

namespace {

using sim::wire::TeamColour;
using sim::wire::Vec2;

bool same_robot(const sim::BallTouch& a, const sim::BallTouch& b) {
  return a.team == b.team && a.id == b.id;
}

// How far a ball kicked at `speed_mps` runs on a free path: the two-phase model (slides until
// roll_ratio of its speed, then rolls).
double ball_reach_m(double speed_mps, const sim::BallConfig& ball) {
  const double roll_mps = ball.roll_ratio * speed_mps;
  const double slide = (speed_mps * speed_mps - roll_mps * roll_mps) / (2 * ball.slide_decel_mps2);
  return slide + roll_mps * roll_mps / (2 * ball.roll_decel_mps2);
}

// The angle between two directions, 0 to pi.
double angle_between(Vec2 a, Vec2 b) {
  return std::abs(std::atan2(a.cross(b), a.dot(b)));
}

bool in_play(sim::GamePhase p) {
  return p == sim::GamePhase::kRunning || p == sim::GamePhase::kRestartReady;
}

bool clock_runs(sim::GamePhase p) {
  return in_play(p) || p == sim::GamePhase::kStopped || p == sim::GamePhase::kKickoff ||
         p == sim::GamePhase::kPenalty;
}

bool is_free_kick(std::optional<sim::wire::RefereeCommand> c) {
  using sim::wire::RefereeCommand;
  return c == RefereeCommand::kDirectFreeYellow || c == RefereeCommand::kDirectFreeBlue ||
         c == RefereeCommand::kIndirectFreeYellow || c == RefereeCommand::kIndirectFreeBlue;
}

}  // namespace

std::vector<RobotTactic> robot_tactics(const stp::TeamReport& report) {
  std::vector<RobotTactic> out;
  for (const stp::RobotReport& r : report.robots) {
    RobotTactic t{r.id, false, std::nullopt};
    const std::string_view line = r.tactic;
    if (line == "pass" || line.starts_with("pass ")) {
      t.pass = true;
      int role = 0;
      const std::string_view arg = line.substr(std::min<std::size_t>(line.size(), 5));
      const auto [end, ec] = std::from_chars(arg.data(), arg.data() + arg.size(), role);
      if (ec == std::errc() && report.play && role >= 1 &&
          static_cast<std::size_t>(role) <= report.play->roles.size())
        t.receiver = report.play->roles[static_cast<std::size_t>(role - 1)];
    }
    out.push_back(t);
  }
  return out;
}

GameQualityTracker::GameQualityTracker(const GameQualityConfig& config,
                                       const sim::WorldConfig& world)
    : config_(config), world_(world) {}

void GameQualityTracker::set_tactics(TeamColour team, std::vector<RobotTactic> tactics) {
  tactics_[sim::wire::index(team)] = std::move(tactics);
}

int GameQualityTracker::goalie_id(TeamColour team) const {
  return team == TeamColour::kYellow ? world_.referee.goalie_id_yellow
                                     : world_.referee.goalie_id_blue;
}

const RobotTactic* GameQualityTracker::tactic_of(const sim::BallTouch& robot) const {
  for (const RobotTactic& t : tactics_[sim::wire::index(robot.team)])
    if (t.id == robot.id) return &t;
  return nullptr;
}

// The order within a tick: contacts (and what a touch resolves), kicks, the referee's
// decisions, phase changes, then possession.
void GameQualityTracker::observe(const sim::WorldTruth& truth, const QualityContext& ctx) {
  if (!have_previous_) {
    previous_ball_vel_mps_ = truth.ball.vel_mps;
    previous_phase_ = ctx.phase;
    have_previous_ = true;
  }
  track_contacts(truth);
  if (in_play(ctx.phase) || in_play(previous_phase_)) detect_kick(truth, ctx);
  for (const sim::RefereeEvent& e : ctx.events) on_event(e, truth);
  on_phase(truth, ctx);
  if (clock_runs(ctx.phase)) ++game_ticks_;
  if (ctx.phase == sim::GamePhase::kRunning) count_possession(truth);
  previous_ball_vel_mps_ = truth.ball.vel_mps;
  previous_phase_ = ctx.phase;
}

// Contacts open and close; the last touch follows the referee's rule (one team alone); each
// touch by a robot new to the ball resolves a pending shot, save or pass.
void GameQualityTracker::track_contacts(const sim::WorldTruth& truth) {
  const std::int64_t now = truth.now.tick;
  bool yellow = false, blue = false;
  for (const sim::BallTouch& t : truth.touches)
    (t.team == TeamColour::kYellow ? yellow : blue) = true;
  const bool contest = yellow && blue;
  std::vector<Contact> still;
  for (const sim::BallTouch& t : truth.touches) {
    if (std::any_of(still.begin(), still.end(),
                    [&](const Contact& c) { return same_robot(c.robot, t); }))
      continue;  // a robot listed twice in a tick
    auto open = std::find_if(open_.begin(), open_.end(),
                             [&](const Contact& c) { return same_robot(c.robot, t); });
    const bool fresh = open == open_.end();
    Contact c = fresh ? Contact{t, now, now, previous_ball_vel_mps_, std::nullopt, false} : *open;
    c.last_tick = now;
    still.push_back(c);
    resolve_pending(t, fresh, contest);
    if (fresh) events_.push_back({QualityEventKind::kTouch, now, t, ""});
    if (fresh && restart_ && t.team != restart_->team) restart_.reset();
  }
  for (const Contact& c : open_) {
    if (std::any_of(still.begin(), still.end(),
                    [&](const Contact& s) { return same_robot(s.robot, c.robot); }))
      continue;
    Contact closed = c;
    closed.outgoing_mps = truth.ball.vel_mps;
    auto& last = last_contact_[sim::wire::index(c.robot.team)];
    if (!last || last->last_tick <= closed.last_tick) last = closed;
  }
  for (const Contact& c : still) last_contact_[sim::wire::index(c.robot.team)] = c;
  open_ = std::move(still);
  if (yellow != blue) last_touch_ = yellow ? TeamColour::kYellow : TeamColour::kBlue;
}

void GameQualityTracker::resolve_pending(const sim::BallTouch& t, bool fresh, bool contest) {
  if (save_by_ && !same_robot(*save_by_, t)) {
    ++q_.of(save_by_->team).saves;  // another robot has the ball: the goalie kept it out
    save_by_.reset();
  }
  if (shot_ && (!same_robot(shot_->shooter, t) || fresh)) {
    const TeamColour defenders = sim::wire::opponent(shot_->shooter.team);
    if (shot_->on_target && t.team == defenders && !contest) {
      if (t.id == goalie_id(defenders)) {
        save_by_ = t;
      } else {
        ++q_.of(shot_->shooter.team).shots_blocked;
      }
    }
    shot_.reset();
  }
  if (pass_ && (!same_robot(pass_->passer, t) || fresh)) {
    PassCounts& p = q_.of(pass_->passer.team).passes;
    if (contest || t.team != pass_->passer.team) {
      ++p.intercepted;
    } else if (t.id != pass_->passer.id) {
      ++p.completed;
      if (pass_->receiver == t.id) ++p.to_receiver;
    }  // the passer itself first: the pass went nowhere
    pass_.reset();
  }
}

// The kicker: the touching robot nearest the ball, of the one team touching.
void GameQualityTracker::detect_kick(const sim::WorldTruth& truth, const QualityContext& ctx) {
  if (open_.empty()) return;
  const TeamColour team = open_.front().robot.team;
  for (const Contact& c : open_)
    if (c.robot.team != team) return;  // both teams: nobody can say who kicked
  const double speed = truth.ball.vel_mps.norm();
  if (speed < config_.kick_min_speed_mps ||
      speed - previous_ball_vel_mps_.norm() < config_.kick_speed_gain_mps)
    return;
  Contact* kicker = nullptr;
  double best = std::numeric_limits<double>::infinity();
  for (Contact& c : open_) {
    for (const sim::RobotTruth& r : truth.robots) {
      if (r.team != c.robot.team || r.id != c.robot.id) continue;
      const double d = (r.pos_m - truth.ball.pos_m).norm();
      if (d < best) {
        best = d;
        kicker = &c;
      }
    }
  }
  if (kicker == nullptr) kicker = &open_.front();
  if (kicker->kicked) return;
  kicker->kicked = true;
  last_contact_[sim::wire::index(team)] = *kicker;
  on_kick(kicker->robot, *kicker, truth, ctx);
}

void GameQualityTracker::on_kick(const sim::BallTouch& kicker, const Contact& contact,
                                 const sim::WorldTruth& truth, const QualityContext& ctx) {
  TeamQuality& team = q_.of(kicker.team);
  ++team.kicks;
  events_.push_back({QualityEventKind::kKick, truth.now.tick, kicker, ""});
  const Vec2 p = truth.ball.pos_m;
  const Vec2 v = truth.ball.vel_mps;
  const int goal = -ctx.defended_goal_sign[sim::wire::index(kicker.team)];
  const double line_x = goal * world_.field.half_length();
  if (v.x * goal > 0 && (line_x - p.x) * goal > 0) {
    const double s = (line_x - p.x) / v.x;  // seconds at constant speed: only the point matters
    const Vec2 cross = p + v * s;
    const double half_mouth = world_.field.goal_width_m / 2;
    const bool reaches = (cross - p).norm() <= ball_reach_m(v.norm(), world_.ball);
    if (reaches && std::abs(cross.y) <= half_mouth + config_.shot_post_margin_m) {
      ++team.shots;
      const bool on_target = std::abs(cross.y) < half_mouth;
      if (on_target) ++team.shots_on_target;
      events_.push_back({QualityEventKind::kShot, truth.now.tick, kicker,
                         on_target ? "on_target" : "off_target"});
      shot_ = PendingShot{kicker, contact.first_tick, on_target};
    }
  }
  const RobotTactic* tactic = tactic_of(kicker);
  if (tactic != nullptr && tactic->pass) {
    ++team.passes.tried;
    pass_ = PendingPass{kicker, contact.first_tick, tactic->receiver};
  }
}

void GameQualityTracker::on_event(const sim::RefereeEvent& e, const sim::WorldTruth& truth) {
  using sim::RefereeCause;
  if (e.kind == "goal" && e.team) {
    on_goal(*e.team, truth);
  } else if (e.cause == RefereeCause::kStuckAtWall) {
    ++q_.stuck_at_wall;
  } else if (e.cause == RefereeCause::kStuckBetweenRobots) {
    ++q_.stuck_between_robots;
  } else if (e.cause == RefereeCause::kDefenseAreaTouch && e.team) {
    ++q_.of(sim::wire::opponent(*e.team)).defense_area_fouls;
  } else if (e.kind == "ready") {
    // The tick that makes the referee say ready also ends the preparation, so team_placed no
    // longer answers for it: "robots placed" says both teams were.
    const bool all = e.cause == RefereeCause::kRobotsPlaced;
    ++q_.ready_restarts;
    if (all) ++q_.ready_placed;
    for (TeamColour t : sim::wire::kBothTeams) {
      RestartCounts& r = q_.of(t).restarts;
      ++r.prepared;
      if (all || placed_seen_[sim::wire::index(t)]) ++r.placed;
    }
    placed_seen_ = {};
    if (e.team) restart_team_ = *e.team;
  }
}

bool GameQualityTracker::deflected(const Contact& c, Vec2 ball_vel_mps) const {
  const Vec2 out = c.outgoing_mps.value_or(ball_vel_mps);
  const std::int64_t ticks = c.last_tick - c.first_tick + 1;
  return c.incoming_mps.norm() >= config_.deflection_min_speed_mps && out.norm() > 0 &&
         ticks <= rate().ticks(config_.deflection_max_contact_s) &&
         angle_between(c.incoming_mps, out) >= config_.deflection_min_angle_rad;
}

void GameQualityTracker::on_goal(TeamColour scorer, const sim::WorldTruth& truth) {
  GoalKinds& goals = q_.of(scorer).goals;
  const TeamColour conceded = sim::wire::opponent(scorer);
  const std::int64_t window = rate().ticks(config_.restart_goal_window_s);
  const std::optional<Contact>& last = last_contact_[sim::wire::index(scorer)];
  // A shot the goalie touched but did not keep out is the shooter's goal, not an own goal.
  const bool parried = save_by_ && save_by_->team == conceded;
  const char* kind = "open_play";
  if (last_touch_ == conceded && !parried) {
    ++goals.own_goal;
    kind = "own_goal";
  } else if (restart_ && restart_->team == scorer &&
             truth.now.tick - restart_->taken_tick <= window) {
    ++goals.restart;
    kind = "restart";
  } else if (last && deflected(*last, truth.ball.vel_mps)) {
    ++goals.deflection;
    kind = "deflection";
  } else {
    ++goals.open_play;
  }
  events_.push_back(
      {QualityEventKind::kGoal, truth.now.tick, {scorer, last ? last->robot.id : -1}, kind});
  if (save_by_ && save_by_->team == conceded) {
    save_by_.reset();  // the goalie's touch did not keep it out
  } else if (save_by_) {
    ++q_.of(save_by_->team).saves;  // its clearance went all the way in at the other end
    save_by_.reset();
  }
}

// Preparations, free kicks and restarts taken, from the phase the referee is in.
void GameQualityTracker::on_phase(const sim::WorldTruth& truth, const QualityContext& ctx) {
  using sim::GamePhase;
  const GamePhase was = previous_phase_, now = ctx.phase;
  if (now == GamePhase::kKickoff || now == GamePhase::kPenalty) {
    if (now != was) placed_seen_ = {};  // a preparation cut short (half time) counts nothing
    for (std::size_t i = 0; i < 2; ++i) placed_seen_[i] = placed_seen_[i] || ctx.placed[i];
  }
  if (now == was) return;
  if (now == GamePhase::kRestartReady && was != GamePhase::kKickoff && was != GamePhase::kPenalty &&
      is_free_kick(ctx.last_command)) {
    free_kick_ = sim::wire::team_of(*ctx.last_command);
    restart_team_ = free_kick_;
  }
  if (was == GamePhase::kRestartReady && now == GamePhase::kRunning) {
    const bool forced = std::any_of(ctx.events.begin(), ctx.events.end(), [](const auto& e) {
      return e.cause == sim::RefereeCause::kRestartNotTaken;
    });
    if (free_kick_) {
      RestartCounts& r = q_.of(*free_kick_).restarts;
      ++r.free_kicks;
      if (!forced) ++r.free_kicks_taken;
    }
    if (!forced && restart_team_) restart_ = ActiveRestart{*restart_team_, truth.now.tick};
    free_kick_.reset();
    restart_team_.reset();
  }
  if (!in_play(now)) stop_play();
}

// Play stopped: what was under way ends (a pass that nobody received is not completed).
void GameQualityTracker::stop_play() {
  if (save_by_) ++q_.of(save_by_->team).saves;
  save_by_.reset();
  shot_.reset();
  pass_.reset();
  restart_.reset();
  free_kick_.reset();
  open_.clear();
}

void GameQualityTracker::count_possession(const sim::WorldTruth& truth) {
  ++play_ticks_;
  std::array<bool, 2> touching{};
  for (const sim::BallTouch& t : truth.touches) touching[sim::wire::index(t.team)] = true;
  std::array<double, 2> nearest{std::numeric_limits<double>::infinity(),
                                std::numeric_limits<double>::infinity()};
  for (const sim::RobotTruth& r : truth.robots) {
    double& d = nearest[sim::wire::index(r.team)];
    d = std::min(d, (r.pos_m - truth.ball.pos_m).norm());
  }
  if (touching[0] && touching[1]) {
    ++contested_ticks_;
    return;
  }
  for (std::size_t i = 0; i < 2; ++i) {
    if (touching[i]) {
      ++possession_ticks_[i];
      return;
    }
  }
  for (std::size_t i = 0; i < 2; ++i) {
    if (nearest[i] <= config_.possession_distance_m &&
        nearest[1 - i] >= nearest[i] + config_.possession_margin_m) {
      ++possession_ticks_[i];
      return;
    }
  }
  if (nearest[0] <= config_.possession_distance_m || nearest[1] <= config_.possession_distance_m) {
    ++contested_ticks_;
  } else {
    ++loose_ticks_;
  }
}

GameQuality GameQualityTracker::result() const {
  GameQuality q = q_;
  const sim::wire::TickRate rate = this->rate();
  if (save_by_) ++q.of(save_by_->team).saves;
  q.game_time_s = rate.seconds(game_ticks_);
  q.in_play_s = rate.seconds(play_ticks_);
  q.contested_s = rate.seconds(contested_ticks_);
  q.loose_s = rate.seconds(loose_ticks_);
  for (std::size_t i = 0; i < 2; ++i) q.teams[i].possession_s = rate.seconds(possession_ticks_[i]);
  return q;
}

// ---- JSON ----------------------------------------------------------------------------------

Json to_json(const TeamQuality& t, double in_play_s) {
  return {
      {"possession_s", round_for_log(t.possession_s)},
      {"possession_share", round_for_log(in_play_s > 0 ? t.possession_s / in_play_s : 0.0)},
      {"kicks", t.kicks},
      {"shots", t.shots},
      {"shots_on_target", t.shots_on_target},
      {"shots_blocked", t.shots_blocked},
      {"saves", t.saves},
      {"goals",
       {{"open_play", t.goals.open_play},
        {"restart", t.goals.restart},
        {"deflection", t.goals.deflection},
        {"own_goal", t.goals.own_goal}}},
      {"passes",
       {{"tried", t.passes.tried},
        {"completed", t.passes.completed},
        {"to_receiver", t.passes.to_receiver},
        {"intercepted", t.passes.intercepted}}},
      {"restarts",
       {{"prepared", t.restarts.prepared},
        {"placed", t.restarts.placed},
        {"free_kicks", t.restarts.free_kicks},
        {"free_kicks_taken", t.restarts.free_kicks_taken}}},
      {"defense_area_fouls", t.defense_area_fouls},
  };
}

Json to_json(const GameQuality& q) {
  Json teams = Json::object();
  for (TeamColour t : sim::wire::kBothTeams)
    teams[std::string(sim::wire::to_string(t))] = to_json(q.of(t), q.in_play_s);
  return {{"game_time_s", round_for_log(q.game_time_s)},
          {"in_play_s", round_for_log(q.in_play_s)},
          {"contested_s", round_for_log(q.contested_s)},
          {"loose_s", round_for_log(q.loose_s)},
          {"stuck_free_kicks",
           {{"at_wall", q.stuck_at_wall}, {"between_robots", q.stuck_between_robots}}},
          {"ready", {{"restarts", q.ready_restarts}, {"placed", q.ready_placed}}},
          {"teams", std::move(teams)}};
}

}  // namespace arena
