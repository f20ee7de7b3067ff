// Game-quality figures of a match: possession, shots and saves, goals by kind,
// passes of the pass tactic (paper, Table 2), stuck-ball restarts, restarts ready in time and
// defense-area fouls, per team, judged by the arena from ground truth (DESIGN.md section 1: the
// arena sees both, to judge) once per physics tick. The only thing taken from a team is its
// report of which tactic each robot runs, to know which kicks were passes.
//
// The definitions, with their thresholds (GameQualityConfig) and why, are in
// docs/log-format.md ("quality" in the summary). In short:
//  - a kick: a tick in which one team alone touches the ball and its speed jumps by at least
//    kick_speed_gain_mps to at least kick_min_speed_mps; one per contact (a robot's run of
//    consecutive touching ticks), by the touching robot nearest the ball;
//  - a shot: a kick whose straight path crosses the opponent's goal line within
//    shot_post_margin_m of the posts and reaches it (the two-phase ball model); on target: between
//    the posts; a save: the defending goalie is the next robot to touch an on-target shot and no
//    goal follows before another robot touches the ball or play stops;
//  - a goal is an own goal (last touched by the conceding team, but for its goalie's touch of an
//    on-target shot), else from a restart (the
//    restart's team scores within restart_goal_window_s of taking it, the other team untouched),
//    else from a deflection (the scorer's last contact turned a ball arriving at at least
//    deflection_min_speed_mps by at least deflection_min_angle_rad in at most
//    deflection_max_contact_s), else from open play;
//  - possession, in play only: a team touching the ball alone, or whose nearest robot is within
//    possession_distance_m while the other's is possession_margin_m farther; else contested (both
//    near or both touching) or loose.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "arena/io/json_reader.h"
#include "sim/referee.h"
#include "sim/truth.h"
#include "sim/wire/team_colour.h"
#include "sim/world.h"

namespace stp {
struct TeamReport;
}

namespace arena {

struct GameQualityConfig {
  // A robot this close to the ball (centre to centre) can take it within a few frames: a robot
  // radius (0.09 m) and a ball radius (0.0215 m) make contact at 0.11 m, plus 0.09 m of reach.
  double possession_distance_m = 0.2;
  // ... and holds it when the nearest opponent is this much farther (half a robot diameter):
  // closer than that, the ball is contested.
  double possession_margin_m = 0.09;
  // A kick: the speed jumps by this much in one touching tick (a dribbled ball moves with its
  // robot, at most 2 m/s, and gains nothing in a tick; the softest pass kick is faster than that).
  double kick_speed_gain_mps = 0.8;
  // ... to at least this speed (below it a ball bumped by a robot is no kick).
  double kick_min_speed_mps = 1.0;
  // A shot's path may pass the posts by this much: a ball's width and a bit, a shot that
  // narrowly misses is still a shot.
  double shot_post_margin_m = 0.1;
  // A goal within this long after a restart is taken, with the other team untouched, is the
  // restart's: the referee's own restart timeout (10 s), the time a set piece may take.
  double restart_goal_window_s = 10.0;
  // A deflection: the ball arrived at least this fast (a pass arrives at 1.25 m/s; a ball
  // slower than this is trapped, not redirected) ...
  double deflection_min_speed_mps = 0.5;
  // ... and its direction turned by at least this much (30 degrees: less is a ball that ran on
  // over a robot's edge) ...
  double deflection_min_angle_rad = 0.5235987755982988;
  // ... in one contact at most this long (a quarter of a second on the dribbler is the ball
  // settling there, received; a one-touch deflection lasts a few ticks).
  double deflection_max_contact_s = 0.25;
  bool operator==(const GameQualityConfig&) const = default;
};

struct GoalKinds {
  int open_play = 0;
  int restart = 0;
  int deflection = 0;
  int own_goal = 0;  // the opponent put the ball in its own goal: credited to this team
  int total() const { return open_play + restart + deflection + own_goal; }
  bool operator==(const GoalKinds&) const = default;
};

struct PassCounts {
  int tried = 0;
  int completed = 0;    // the next robot to touch the ball was a teammate
  int to_receiver = 0;  // ... the pass's receiver (the robot holding the role it names)
  int intercepted = 0;  // ... an opponent (or both teams at once)
  bool operator==(const PassCounts&) const = default;
};

struct RestartCounts {
  int prepared = 0;          // kickoff and penalty preparations that ended with ready (' ')
  int placed = 0;            // ... in which this team's robots were placed before the timeout
  int free_kicks = 0;        // free kicks this team was given and the game went on from
  int free_kicks_taken = 0;  // ... taken by this team before the restart timeout forced it on
  bool operator==(const RestartCounts&) const = default;
};

struct TeamQuality {
  double possession_s = 0.0;  // in play, this team possessing
  int kicks = 0;
  int shots = 0;
  int shots_on_target = 0;
  int shots_blocked = 0;  // on target, first touched by a defending field robot
  int saves = 0;          // by this team's goalie
  GoalKinds goals;
  PassCounts passes;
  RestartCounts restarts;
  int defense_area_fouls = 0;  // penalties against this team's field robots
  bool operator==(const TeamQuality&) const = default;
};

struct GameQuality {
  double game_time_s = 0.0;  // the referee's clock ran (stopped, restarts and in play)
  double in_play_s = 0.0;    // the game running (normal play)
  double contested_s = 0.0;
  double loose_s = 0.0;
  int stuck_at_wall = 0;  // free kicks for a ball stuck at a wall
  int stuck_between_robots = 0;
  int ready_restarts = 0;              // kickoff and penalty preparations that ended with ready
  int ready_placed = 0;                // ... because every robot was placed (not the timeout)
  std::array<TeamQuality, 2> teams{};  // by wire::index(team)
  const TeamQuality& of(sim::wire::TeamColour t) const { return teams[sim::wire::index(t)]; }
  TeamQuality& of(sim::wire::TeamColour t) { return teams[sim::wire::index(t)]; }
  bool operator==(const GameQuality&) const = default;
};

// What the tracker is told besides the truth of a tick.
struct QualityContext {
  sim::GamePhase phase = sim::GamePhase::kRunning;  // after the tick's referee update
  std::optional<sim::wire::RefereeCommand> last_command;
  std::span<const sim::RefereeEvent> events;     // decided during the tick
  std::array<int, 2> defended_goal_sign{-1, 1};  // by wire::index(team)
  std::array<bool, 2> placed{};                  // Referee::team_placed now
};

// What the tracker saw, in the order it saw it, for a scenario's expectations (expect.h): a
// robot's new contact with the ball, a kick, a shot (detail "on_target" or "off_target") and a
// goal (robot: the scorer's last toucher, id -1 when none; detail: its kind, as in GoalKinds).
enum class QualityEventKind { kTouch, kKick, kShot, kGoal };
struct QualityEvent {
  QualityEventKind kind = QualityEventKind::kTouch;
  std::int64_t tick = 0;
  sim::BallTouch robot;
  std::string detail;
};

// One robot's tactic as its team reported it: whether it runs `pass`, and its receiver.
struct RobotTactic {
  int id = 0;
  bool pass = false;
  std::optional<int> receiver;  // robot id of the role the pass names, when bound
};

// The robots running which tactic, from a team's report (the tactic line "pass N" names role N;
// the play's roles are numbered from 1 in priority order, PlayReport::roles).
std::vector<RobotTactic> robot_tactics(const stp::TeamReport& report);

class GameQualityTracker {
 public:
  // `world`: the field, the ball model (a shot's reach), the goalie ids and the tick rate.
  GameQualityTracker(const GameQualityConfig& config, const sim::WorldConfig& world);

  // A team's tactics from now on (when it reports a new frame).
  void set_tactics(sim::wire::TeamColour team, std::vector<RobotTactic> tactics);
  // One tick: `truth` after the physics step (its touches are the tick's).
  void observe(const sim::WorldTruth& truth, const QualityContext& context);
  // The figures so far; pending saves count (the match ended with the ball held off).
  GameQuality result() const;
  // Everything seen so far, oldest first.
  const std::vector<QualityEvent>& events() const { return events_; }

 private:
  struct Contact {
    sim::BallTouch robot;
    std::int64_t first_tick = 0;
    std::int64_t last_tick = 0;
    sim::wire::Vec2 incoming_mps;                 // the ball's velocity before the contact
    std::optional<sim::wire::Vec2> outgoing_mps;  // after it, once it ended
    bool kicked = false;
  };
  struct PendingShot {
    sim::BallTouch shooter;
    std::int64_t contact_tick = 0;  // first tick of the kicking contact
    bool on_target = false;
  };
  struct PendingPass {
    sim::BallTouch passer;
    std::int64_t contact_tick = 0;
    std::optional<int> receiver;
  };
  struct ActiveRestart {
    sim::wire::TeamColour team = sim::wire::TeamColour::kYellow;
    std::int64_t taken_tick = 0;
  };

  void track_contacts(const sim::WorldTruth& truth);
  void resolve_pending(const sim::BallTouch& toucher, bool new_contact, bool contest);
  void detect_kick(const sim::WorldTruth& truth, const QualityContext& context);
  void on_kick(const sim::BallTouch& kicker, const Contact& contact, const sim::WorldTruth& truth,
               const QualityContext& context);
  void on_event(const sim::RefereeEvent& event, const sim::WorldTruth& truth);
  void on_goal(sim::wire::TeamColour scorer, const sim::WorldTruth& truth);
  void on_phase(const sim::WorldTruth& truth, const QualityContext& context);
  void count_possession(const sim::WorldTruth& truth);
  void stop_play();
  bool deflected(const Contact& c, sim::wire::Vec2 ball_vel_mps) const;
  int goalie_id(sim::wire::TeamColour team) const;
  sim::wire::TickRate rate() const { return {world_.physics.physics_hz}; }
  const RobotTactic* tactic_of(const sim::BallTouch& robot) const;

  GameQualityConfig config_;
  sim::WorldConfig world_;
  GameQuality q_;
  std::array<std::vector<RobotTactic>, 2> tactics_;
  std::array<std::int64_t, 2> possession_ticks_{};
  std::int64_t game_ticks_ = 0, play_ticks_ = 0, contested_ticks_ = 0, loose_ticks_ = 0;

  bool have_previous_ = false;
  sim::wire::Vec2 previous_ball_vel_mps_;
  sim::GamePhase previous_phase_ = sim::GamePhase::kPreMatch;
  std::vector<Contact> open_;                           // contacts of the previous tick
  std::array<std::optional<Contact>, 2> last_contact_;  // each team's latest
  std::optional<sim::wire::TeamColour> last_touch_;     // the referee's rule: one team alone
  std::optional<PendingShot> shot_;
  std::optional<sim::BallTouch> save_by_;  // a goalie touched an on-target shot
  std::optional<PendingPass> pass_;
  std::optional<ActiveRestart> restart_;
  std::optional<sim::wire::TeamColour> restart_team_;  // of the restart being prepared
  std::optional<sim::wire::TeamColour> free_kick_;     // a free kick waiting to be taken
  std::array<bool, 2> placed_seen_{};                  // in the preparation under way
  std::vector<QualityEvent> events_;
};

// "quality" of summary.json and of the journal line (docs/log-format.md).
Json to_json(const GameQuality& quality);
Json to_json(const TeamQuality& team, double in_play_s);

}  // namespace arena
