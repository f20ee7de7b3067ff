// The automatic referee; the rules it applies and the choices it makes are listed in
// referee.h. One update per tick: the clock, the last touch, then the judgement that belongs
// to the current phase.
#include "sim/referee.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

namespace sim {

namespace {

using wire::RefereeCommand;
using wire::TeamColour;
using wire::Time;
using wire::Vec2;

// A ball this close to its spot is left alone when the referee checks it before a restart.
constexpr double kSpotToleranceM = 0.001;

double distance_to_segment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squared_norm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + ab * t)).norm();
}

std::string format(const char* pattern, double a, double b = 0.0) {
  char buf[96];
  std::snprintf(buf, sizeof buf, pattern, a, b);
  return buf;
}

std::string point_text(Vec2 p) {
  return format("(%.3f, %.3f)", p.x, p.y);
}

std::string team_text(TeamColour t) {
  return std::string(wire::to_string(t));
}

std::string robot_text(const BallTouch& t) {
  return team_text(t.team) + "/" + std::to_string(t.id);
}

int sign_of(double x) {
  return x >= 0 ? 1 : -1;
}

// The event kind of an operator command that is itself a decision, else "operator".
std::string operator_event_kind(RefereeCommand c) {
  switch (c) {
    case RefereeCommand::kKickoffYellow:
    case RefereeCommand::kKickoffBlue:
      return "kickoff";
    case RefereeCommand::kPenaltyYellow:
    case RefereeCommand::kPenaltyBlue:
      return "penalty";
    case RefereeCommand::kDirectFreeYellow:
    case RefereeCommand::kDirectFreeBlue:
      return "free_kick";
    case RefereeCommand::kIndirectFreeYellow:
    case RefereeCommand::kIndirectFreeBlue:
      return "indirect_free_kick";
    case RefereeCommand::kGoalYellow:
    case RefereeCommand::kGoalBlue:
      return "goal";
    case RefereeCommand::kForceStart:
      return "force_start";
    case RefereeCommand::kTimeoutYellow:
    case RefereeCommand::kTimeoutBlue:
      return "timeout";
    default:
      return "operator";
  }
}

}  // namespace

Referee::Referee(const RefereeConfig& config, const wire::FieldGeometry& field, wire::TickRate rate,
                 double ball_radius_m)
    : config_(config), field_(field), rate_(rate), ball_radius_m_(ball_radius_m) {
  // The inner faces of the walls that physics.cpp builds, as segments.
  const double hl = field_.half_length(), hw = field_.half_width();
  const double gw = field_.goal_width_m / 2, back = hl + field_.goal_depth_m;
  for (double s : {-1.0, 1.0}) {
    walls_.push_back({{-hl, s * hw}, {hl, s * hw}});  // side wall
    for (double side : {-1.0, 1.0}) {
      walls_.push_back({{s * hl, side * gw}, {s * hl, side * hw}});    // end wall by the goal
      walls_.push_back({{s * hl, side * gw}, {s * back, side * gw}});  // goal side wall
    }
    walls_.push_back({{s * back, -gw}, {s * back, gw}});  // goal back wall
  }
}

int Referee::defended_goal_sign(TeamColour t) const {
  const int yellow = yellow_defends_negative_x_ ? -1 : 1;
  return t == TeamColour::kYellow ? yellow : -yellow;
}

double Referee::half_elapsed_s() const {
  return rate_.seconds(half_ticks_);
}

// ---------------------------------------------------------------------------------------
// Entry points.

RefereeOutput Referee::start_match(Time now) {
  RefereeOutput out;
  advance_clock(now);
  start_first_half(now, out);
  return out;
}

void Referee::start_running(Time now) {
  advance_clock(now);
  half_ = 1;
  half_ticks_ = 0;
  pending_.reset();
  enter_running();
}

RefereeOutput Referee::inject(RefereeCommand command, Time now) {
  RefereeOutput out;
  advance_clock(now);  // the time before the command counts under the old phase
  if (phase_ == GamePhase::kEnded) {
    issue(command, out);
    record(now, "operator", wire::team_of(command),
           std::string(wire::describe(command)) + " after the end of the match, ignored");
    return out;
  }
  apply_operator(command, now, out);
  return out;
}

RefereeOutput Referee::update(const WorldTruth& truth) {
  RefereeOutput out;
  advance_clock(truth.now);
  ball_m_ = truth.ball.pos_m;
  track_touches(truth.touches);
  if (judge_time(truth.now, out)) return out;
  switch (phase_) {
    case GamePhase::kRunning:
      if (!judge_goal(truth, out) && !judge_defense_foul(truth, out)) judge_stuck(truth, out);
      break;
    case GamePhase::kRestartReady:
      if (!judge_goal(truth, out) && !judge_defense_foul(truth, out)) {
        judge_restart_taken(truth, out);
      }
      break;
    case GamePhase::kStopped:
      issue_due_restart(truth.now, out);
      break;
    case GamePhase::kKickoff:
    case GamePhase::kPenalty:
      judge_placement(truth, out);
      break;
    case GamePhase::kHalfTime:
      judge_break(truth.now, out);
      break;
    case GamePhase::kPreMatch:
    case GamePhase::kHalted:
    case GamePhase::kTimeout:
    case GamePhase::kEnded:
      break;  // nothing to judge: the operator (or start_match) resumes the game
  }
  return out;
}

void Referee::restore(const RefereeState& s) {
  phase_ = s.phase;
  score_ = s.score;
  half_ = s.half;
  yellow_defends_negative_x_ = s.yellow_defends_negative_x;
  half_ticks_ = s.half_ticks;
  last_command_ = s.last_command;
  last_toucher_ = s.last_toucher;
  last_touch_.reset();
  if (s.last_toucher) last_touch_ = s.last_toucher->team;
  pending_ = s.pending;
  restart_team_ = s.restart_team;
  restart_spot_m_ = s.restart_spot_m;
  phase_since_ = s.phase_since;
  last_update_ = s.now;
  ball_m_ = s.ball_m;
  stuck_ref_m_.reset();
  stuck_since_ = s.now;
  events_.clear();
}

// ---------------------------------------------------------------------------------------
// Output and log.

void Referee::issue(RefereeCommand command, RefereeOutput& out) {
  out.commands.push_back(command);
  last_command_ = command;
}

void Referee::record(Time time, std::string kind, std::optional<TeamColour> team,
                     std::string detail, RefereeCause cause) {
  events_.push_back({time, std::move(kind), team, std::move(detail), cause});
}

// The referee's hand puts the ball at rest on its spot (the world applies it before the next
// tick); a ball seen already there is left alone.
void Referee::place_on_spot(Vec2 spot_m, RefereeOutput& out) {
  if (ball_m_ && (*ball_m_ - spot_m).norm() <= kSpotToleranceM) return;
  out.place_ball_m = spot_m;
  ball_m_ = spot_m;
}

// ---------------------------------------------------------------------------------------
// Per-tick bookkeeping.

bool Referee::clock_runs() const {
  switch (phase_) {
    case GamePhase::kStopped:
    case GamePhase::kKickoff:
    case GamePhase::kPenalty:
    case GamePhase::kRestartReady:
    case GamePhase::kRunning:
      return true;
    default:
      return false;
  }
}

void Referee::advance_clock(Time now) {
  const std::int64_t dt = now - last_update_;
  if (dt <= 0) return;
  if (clock_runs()) half_ticks_ += dt;
  last_update_ = now;
}

// Only a tick in which one team alone touches the ball changes the last touch: when both do,
// nobody can tell who touched it last, so the earlier answer stands.
void Referee::track_touches(const std::vector<BallTouch>& touches) {
  bool yellow = false, blue = false;
  for (const BallTouch& t : touches) (t.team == TeamColour::kYellow ? yellow : blue) = true;
  if (yellow == blue) return;
  last_toucher_ = touches.back();
  last_touch_ = touches.back().team;
}

// ---------------------------------------------------------------------------------------
// Judgements.

bool Referee::judge_time(Time now, RefereeOutput& out) {
  if (!clock_runs() || half_ticks_ < rate_.ticks(config_.half_duration_s)) return false;
  if (half_ == 1) {
    start_half_time(now, out);
  } else {
    end_match(now, out);
  }
  return true;
}

bool Referee::judge_goal(const WorldTruth& truth, RefereeOutput& out) {
  const Vec2 b = truth.ball.pos_m;
  const bool past_line = std::abs(b.x) > field_.half_length() + ball_radius_m_;
  if (!past_line || std::abs(b.y) >= field_.goal_width_m / 2) return false;
  const int goal = sign_of(b.x);
  const TeamColour conceded = defender_of(goal);
  const TeamColour scorer = wire::opponent(conceded);
  ++(scorer == TeamColour::kYellow ? score_.yellow : score_.blue);
  issue(wire::goal_for(scorer), out);
  std::string detail =
      team_text(scorer) + (goal > 0 ? " scores in the +x goal" : " scores in the -x goal");
  if (last_toucher_) detail += ", last touched by " + robot_text(*last_toucher_);
  if (last_touch_ == conceded) detail += " (own goal)";
  detail += ", score " + std::to_string(score_.yellow) + "-" + std::to_string(score_.blue);
  record(truth.now, "goal", scorer, detail);
  start_kickoff_procedure(conceded, "kickoff after the goal by " + team_text(scorer), truth.now,
                          out);
  return true;
}

bool Referee::judge_defense_foul(const WorldTruth& truth, RefereeOutput& out) {
  const Vec2 b = truth.ball.pos_m;
  for (const BallTouch& t : truth.touches) {
    const int goal = defended_goal_sign(t.team);
    if (t.id == goalie_id(t.team) || !field_.in_defense_area(b, goal)) continue;
    const TeamColour attackers = wire::opponent(t.team);
    const std::string why =
        robot_text(t) + " touched the ball in its defense area at " + point_text(b);
    record(truth.now, "penalty", attackers, why, RefereeCause::kDefenseAreaTouch);
    stop_for({RestartKind::kPenalty, attackers, field_.penalty_mark(goal),
              truth.now + rate_.ticks(config_.restart_delay_s), "penalty: " + why},
             out);
    return true;
  }
  return false;
}

// The stuck timer runs while the ball stays near one point *and* is cornered (at a wall or
// between robots); a ball that moves or is freed starts it again.
bool Referee::judge_stuck(const WorldTruth& truth, RefereeOutput& out) {
  const Vec2 b = truth.ball.pos_m;
  const bool at_wall = near_wall(b);
  const bool cornered = at_wall || robots_near(truth, b) >= 2;
  if (!cornered || !stuck_ref_m_ || (b - *stuck_ref_m_).norm() > config_.stuck_distance_m) {
    stuck_ref_m_ = b;
    stuck_since_ = truth.now;
    return false;
  }
  if (truth.now - stuck_since_ < rate_.ticks(config_.stuck_time_s)) return false;
  const TeamColour team = free_kick_team(b);
  std::string why =
      std::string(at_wall ? "ball stuck at the wall at " : "ball stuck between robots at ") +
      point_text(b) + format(" for %.1f s", rate_.seconds(truth.now - stuck_since_));
  why += last_toucher_ ? ", last touched by " + robot_text(*last_toucher_)
                       : ", untouched, in the half " + team_text(team) + " defends";
  record(truth.now, "free_kick", team, why,
         at_wall ? RefereeCause::kStuckAtWall : RefereeCause::kStuckBetweenRobots);
  stop_for({RestartKind::kDirectFreeKick, team, free_kick_spot(b),
            truth.now + rate_.ticks(config_.restart_delay_s), "free kick: " + why},
           out);
  return true;
}

void Referee::judge_restart_taken(const WorldTruth& truth, RefereeOutput& out) {
  if (!restart_spot_m_) restart_spot_m_ = truth.ball.pos_m;  // an operator's free kick
  if ((truth.ball.pos_m - *restart_spot_m_).norm() >= config_.ball_in_play_distance_m) {
    enter_running();
    return;
  }
  if (truth.now - phase_since_ < rate_.ticks(config_.restart_timeout_s)) return;
  issue(RefereeCommand::kForceStart, out);
  record(truth.now, "force_start", std::nullopt,
         format("restart not taken within %.1f s", config_.restart_timeout_s),
         RefereeCause::kRestartNotTaken);
  enter_running();
}

void Referee::judge_placement(const WorldTruth& truth, RefereeOutput& out) {
  const bool placed = phase_ == GamePhase::kKickoff ? robots_placed_for_kickoff(truth)
                                                    : robots_placed_for_penalty(truth);
  if (!placed && truth.now - phase_since_ < rate_.ticks(config_.ready_timeout_s)) return;
  issue(RefereeCommand::kReady, out);
  if (restart_spot_m_) place_on_spot(*restart_spot_m_, out);
  record(truth.now, "ready", restart_team_,
         placed ? std::string("robots placed")
                : format("robots not placed after %.1f s", config_.ready_timeout_s),
         placed ? RefereeCause::kRobotsPlaced : RefereeCause::kReadyTimeout);
  enter_restart_ready(restart_spot_m_, truth.now);
}

void Referee::judge_break(Time now, RefereeOutput& out) {
  if (half_ == 1 && now - phase_since_ >= rate_.ticks(config_.half_time_break_s)) {
    start_second_half(now, out);
  }
}

void Referee::issue_due_restart(Time now, RefereeOutput& out) {
  if (!pending_ || now < pending_->at) return;
  const PendingRestart r = std::move(*pending_);
  pending_.reset();
  place_on_spot(r.spot_m, out);
  switch (r.kind) {
    case RestartKind::kKickoff:
      issue(wire::kickoff_for(r.team), out);
      record(now, "kickoff", r.team, r.reason);
      prepare(GamePhase::kKickoff, r.team, r.spot_m, now);
      break;
    case RestartKind::kPenalty:
      issue(wire::penalty_for(r.team), out);
      prepare(GamePhase::kPenalty, r.team, r.spot_m, now);
      break;
    case RestartKind::kDirectFreeKick:
      issue(wire::direct_free_kick_for(r.team), out);
      restart_team_ = r.team;
      enter_restart_ready(r.spot_m, now);
      break;
  }
}

// ---------------------------------------------------------------------------------------
// Phase changes.

void Referee::stop_for(PendingRestart restart, RefereeOutput& out) {
  issue(RefereeCommand::kStop, out);
  phase_ = GamePhase::kStopped;
  out.place_ball_m = restart.spot_m;  // always: the decision also stops a moving ball
  ball_m_ = restart.spot_m;
  pending_ = std::move(restart);
}

void Referee::start_kickoff_procedure(TeamColour team, std::string reason, Time now,
                                      RefereeOutput& out) {
  stop_for({RestartKind::kKickoff, team, Vec2{}, now + rate_.ticks(config_.restart_delay_s),
            std::move(reason)},
           out);
}

void Referee::start_first_half(Time now, RefereeOutput& out) {
  issue(RefereeCommand::kFirstHalf, out);
  half_ = 1;
  half_ticks_ = 0;
  yellow_defends_negative_x_ = true;
  record(now, "first_half", std::nullopt, "first half: yellow defends -x");
  start_kickoff_procedure(config_.first_kickoff, "first half kickoff", now, out);
}

void Referee::start_half_time(Time now, RefereeOutput& out) {
  issue(RefereeCommand::kHalfTime, out);
  out.mirror_robots = true;
  phase_ = GamePhase::kHalfTime;
  phase_since_ = now;
  pending_.reset();
  record(now, "half_time", std::nullopt,
         "half time, score " + std::to_string(score_.yellow) + "-" + std::to_string(score_.blue));
}

// The second half is kicked off by the team that did not kick off the first (the coin toss
// of config.first_kickoff decides both).
void Referee::start_second_half(Time now, RefereeOutput& out) {
  issue(RefereeCommand::kSecondHalf, out);
  if (half_ == 1) yellow_defends_negative_x_ = !yellow_defends_negative_x_;
  half_ = 2;
  half_ticks_ = 0;
  record(now, "second_half", std::nullopt,
         std::string("second half: sides switched, yellow defends ") +
             (yellow_defends_negative_x_ ? "-x" : "+x"));
  start_kickoff_procedure(wire::opponent(config_.first_kickoff), "second half kickoff", now, out);
}

void Referee::end_match(Time now, RefereeOutput& out) {
  issue(RefereeCommand::kHalt, out);
  phase_ = GamePhase::kEnded;
  pending_.reset();
  record(now, "end", std::nullopt,
         "end of the match, score " + std::to_string(score_.yellow) + "-" +
             std::to_string(score_.blue));
}

void Referee::prepare(GamePhase phase, TeamColour team, Vec2 spot_m, Time now) {
  phase_ = phase;
  restart_team_ = team;
  restart_spot_m_ = spot_m;
  phase_since_ = now;
}

void Referee::enter_restart_ready(std::optional<Vec2> spot_m, Time now) {
  phase_ = GamePhase::kRestartReady;
  restart_spot_m_ = spot_m;
  phase_since_ = now;
}

void Referee::enter_running() {
  phase_ = GamePhase::kRunning;
  stuck_ref_m_.reset();
}

void Referee::apply_operator(RefereeCommand c, Time now, RefereeOutput& out) {
  switch (c) {  // the halves issue their own characters and run their own procedures
    case RefereeCommand::kFirstHalf:
      start_first_half(now, out);
      return;
    case RefereeCommand::kHalfTime:
      start_half_time(now, out);
      return;
    case RefereeCommand::kSecondHalf:
      start_second_half(now, out);
      return;
    default:
      break;
  }
  issue(c, out);
  // The kind says it was the operator when the command is no decision of its own.
  const std::string kind = operator_event_kind(c);
  record(now, kind, wire::team_of(c),
         kind == "operator" ? std::string(wire::describe(c))
                            : "operator: " + std::string(wire::describe(c)));
  const std::int64_t delay = rate_.ticks(config_.restart_delay_s);
  const std::optional<TeamColour> team = wire::team_of(c);
  switch (c) {
    case RefereeCommand::kHalt:
      phase_ = GamePhase::kHalted;
      break;
    case RefereeCommand::kStop:
      phase_ = GamePhase::kStopped;
      if (pending_) pending_->at = now + delay;  // a waiting restart resumes after a new pause
      break;
    case RefereeCommand::kForceStart:
      pending_.reset();
      enter_running();
      break;
    case RefereeCommand::kReady:
      if (phase_ == GamePhase::kKickoff || phase_ == GamePhase::kPenalty) {
        enter_restart_ready(restart_spot_m_, now);
      }
      break;
    case RefereeCommand::kKickoffYellow:
    case RefereeCommand::kKickoffBlue:
      pending_.reset();
      place_on_spot(Vec2{}, out);
      prepare(GamePhase::kKickoff, *team, Vec2{}, now);
      break;
    case RefereeCommand::kPenaltyYellow:
    case RefereeCommand::kPenaltyBlue: {
      const Vec2 mark = field_.penalty_mark(defended_goal_sign(wire::opponent(*team)));
      pending_.reset();
      place_on_spot(mark, out);
      prepare(GamePhase::kPenalty, *team, mark, now);
      break;
    }
    case RefereeCommand::kDirectFreeYellow:
    case RefereeCommand::kDirectFreeBlue:
    case RefereeCommand::kIndirectFreeYellow:
    case RefereeCommand::kIndirectFreeBlue:
      pending_.reset();
      restart_team_ = *team;
      enter_restart_ready(std::nullopt, now);  // from where the ball lies at the next tick
      break;
    case RefereeCommand::kTimeoutYellow:
    case RefereeCommand::kTimeoutBlue:
      phase_ = GamePhase::kTimeout;
      break;
    case RefereeCommand::kTimeoutEnd:
      if (phase_ != GamePhase::kTimeout) break;
      phase_ = GamePhase::kStopped;
      if (pending_) pending_->at = now + delay;
      break;
    case RefereeCommand::kGoalYellow:
    case RefereeCommand::kGoalBlue:
      ++(*team == TeamColour::kYellow ? score_.yellow : score_.blue);
      break;
    default:
      break;  // cancel and cards: recorded above, the game state does not change
  }
}

// ---------------------------------------------------------------------------------------
// Geometry and placement checks.

int Referee::goalie_id(TeamColour t) const {
  return t == TeamColour::kYellow ? config_.goalie_id_yellow : config_.goalie_id_blue;
}

TeamColour Referee::defender_of(int goal_sign) const {
  return defended_goal_sign(TeamColour::kYellow) == goal_sign ? TeamColour::kYellow
                                                              : TeamColour::kBlue;
}

double Referee::wall_distance(Vec2 p) const {
  double d = std::numeric_limits<double>::infinity();
  for (const WallSegment& w : walls_) d = std::min(d, distance_to_segment(p, w.a, w.b));
  return d;
}

// The ball's edge within the margin of a wall, or the ball straddling a goal line between the
// posts (inside the goal box's walls).
bool Referee::near_wall(Vec2 p) const {
  const bool in_goal_mouth =
      std::abs(p.x) > field_.half_length() && std::abs(p.y) < field_.goal_width_m / 2;
  return in_goal_mouth || wall_distance(p) <= config_.stuck_wall_margin_m + ball_radius_m_;
}

int Referee::robots_near(const WorldTruth& truth, Vec2 p) const {
  return static_cast<int>(std::count_if(
      truth.robots.begin(), truth.robots.end(),
      [&](const RobotTruth& r) { return (r.pos_m - p).norm() <= config_.stuck_robot_distance_m; }));
}

// The stuck position moved inside the field until the ball's edge is the placement margin
// from every wall, then out of the defense areas.
Vec2 Referee::free_kick_spot(Vec2 p) const {
  const double edge = config_.placement_wall_margin_m + ball_radius_m_;
  const double max_x = std::max(0.0, field_.half_length() - edge);
  const double max_y = std::max(0.0, field_.half_width() - edge);
  Vec2 s{std::clamp(p.x, -max_x, max_x), std::clamp(p.y, -max_y, max_y)};
  for (int sign : {-1, 1}) s = outside_defense_area(s, sign);
  return s;
}

// A ball within placement_defense_margin_m of the defense area (its line included) goes out by
// the shorter way: in front of the area or beside it, its edge that margin clear of the line.
Vec2 Referee::outside_defense_area(Vec2 p, int sign) const {
  const double clear = ball_radius_m_ + field_.line_width_m + config_.placement_defense_margin_m;
  const double front = field_.defense_area_depth_m + clear;  // from the goal line
  const double side = field_.defense_area_width_m / 2 + clear;
  const double r = ball_radius_m_;
  const double depth = field_.half_length() - sign * p.x;
  if (depth >= front || std::abs(p.y) >= side) return p;
  const double max_y = field_.half_width() - config_.placement_wall_margin_m - r;
  if (front - depth <= side - std::abs(p.y) || side > max_y) {
    return {sign * (field_.half_length() - front), p.y};
  }
  return {p.x, std::copysign(side, p.y)};
}

// The team that did not touch the ball last; for a ball nobody has touched, the team defending
// the half it is in (as a goal kick would be).
TeamColour Referee::free_kick_team(Vec2 ball_m) const {
  if (last_touch_) return wire::opponent(*last_touch_);
  return defender_of(sign_of(ball_m.x));
}

// Robot centres: each in its own half, the defenders outside the centre circle, all slow.
bool Referee::placed_for_kickoff(const RobotTruth& r) const {
  if (r.vel_mps.norm() >= config_.placed_speed_mps) return false;
  if (defended_goal_sign(r.team) * r.pos_m.x < 0) return false;
  return r.team == restart_team_ || r.pos_m.norm() >= field_.centre_circle_radius_m;
}

bool Referee::robots_placed_for_kickoff(const WorldTruth& truth) const {
  return std::all_of(truth.robots.begin(), truth.robots.end(),
                     [&](const RobotTruth& r) { return placed_for_kickoff(r); });
}

// The kicker: the attacker nearest the mark.
const RobotTruth* Referee::penalty_kicker(const WorldTruth& truth) const {
  const Vec2 mark = field_.penalty_mark(defended_goal_sign(wire::opponent(restart_team_)));
  const RobotTruth* kicker = nullptr;
  for (const RobotTruth& r : truth.robots) {
    if (r.team != restart_team_) continue;
    if (!kicker || (r.pos_m - mark).norm() < (kicker->pos_m - mark).norm()) kicker = &r;
  }
  return kicker;
}

// The defending goalie in its defense area, the kicker anywhere, every other robot
// penalty_clearance_m behind the mark, all slow.
bool Referee::placed_for_penalty(const RobotTruth& r, const RobotTruth* kicker) const {
  const TeamColour defenders = wire::opponent(restart_team_);
  const int goal = defended_goal_sign(defenders);
  const Vec2 mark = field_.penalty_mark(goal);
  if (r.vel_mps.norm() >= config_.placed_speed_mps) return false;
  if (&r == kicker) return true;
  if (r.team == defenders && r.id == goalie_id(defenders))
    return field_.in_defense_area(r.pos_m, goal);
  return goal * (mark.x - r.pos_m.x) >= config_.penalty_clearance_m;
}

bool Referee::robots_placed_for_penalty(const WorldTruth& truth) const {
  const RobotTruth* kicker = penalty_kicker(truth);
  return std::all_of(truth.robots.begin(), truth.robots.end(),
                     [&](const RobotTruth& r) { return placed_for_penalty(r, kicker); });
}

bool Referee::team_placed(const WorldTruth& truth, TeamColour team) const {
  if (phase_ != GamePhase::kKickoff && phase_ != GamePhase::kPenalty) return false;
  const RobotTruth* kicker = phase_ == GamePhase::kPenalty ? penalty_kicker(truth) : nullptr;
  for (const RobotTruth& r : truth.robots) {
    if (r.team != team) continue;
    if (!(phase_ == GamePhase::kKickoff ? placed_for_kickoff(r) : placed_for_penalty(r, kicker)))
      return false;
  }
  return true;
}

}  // namespace sim
