// The automatic referee: the 2004 human referee and the RefBox operator in one (paper,
// section 2.1). It watches ground truth once per tick and speaks RefBox characters
// (sim/wire/referee_command.h); the world delivers each character to both teams after the
// configured latency, and applies the referee's ball placements at once, as the human
// referee put the ball on its spot by hand.
//
// What it judges:
// - goals: the ball wholly past the goal line between the posts ('g'/'G' for the scorer,
//   then the kickoff procedure for the team that conceded); an own goal counts for the
//   other team. Goals count only in normal play and while a restart is being taken;
// - time: two halves (default 10 min, paper section 2.1), half time ('h': the handlers carry
//   every robot and the ball to the spot mirrored through the centre, so that each robot stands
//   where it stood relative to its own goal, now on the other side; without it all ten robots
//   would cross the field through each other in the 4 s of the second half's kickoff), side
//   switch and the second half ('2', kicked off by the team that did not kick off the first), the
//   end of the match ('H'). The clock of a half runs except when halted, at half time, in a
//   timeout, before the match and after its end;
// - the kickoff procedure: 'S', ball to the centre, 'k'/'K' after restart_delay_s, then ' '
//   (ready) once the robots are placed (every robot centre in its own half, the defenders'
//   centres outside the centre circle, all robots slower than placed_speed_mps) or after
//   ready_timeout_s, then normal play once the ball is kicked ('s' if nobody kicks within
//   the restart timeout);
// - a stuck ball: it stays within stuck_distance_m of one point for stuck_time_s while it is
//   near a wall (its edge within stuck_wall_margin_m of a wall, or in a goal mouth) or between
//   robots (two robot centres within stuck_robot_distance_m), without a break in that
//   condition. A ball resting in the open with nobody near is not stuck. Then 'S', the ball
//   placed placement_wall_margin_m clear of every wall (edge to wall) and
//   placement_defense_margin_m clear of both defense areas, and a direct free kick ('f'/'F') to the
//   team that did not touch the ball last; when nobody has touched it yet, to the team defending
//   the half the ball is in (a goal kick, the safe choice);
// - a defense-area foul: a robot other than its team's goalie touches the ball while the ball
//   centre is inside the defense area of the goal that robot defends: 'S', the ball on the
//   penalty mark, 'p'/'P' for the attackers, ' ' once placed (the defending goalie in its
//   defense area, every robot but the goalie and the attacker nearest the mark at least
//   penalty_clearance_m behind the mark, all slow) or after ready_timeout_s, then as a kickoff.
// The last touch is the team of the last robot touching the ball in a tick; a tick in which
// both teams touch it is a contest and leaves the last touch as it was.
// Before a restart command and before ' ', a ball moved off its spot during the stop is put
// back on it.
//
// Operator commands (inject) change the state as the RefBox operator's did: 'H' halts, 'S'
// stops (an automatic restart that was waiting resumes restart_delay_s later; with none
// waiting the game stays stopped until the operator's next command), 's' runs,
// 'k'/'K'/'p'/'P' start a kickoff or penalty preparation (ball placed), ' ' makes it ready,
// 'f'/'F'/'i'/'I' wait for the ball to be kicked from where it lies, 't'/'T' time out until
// 'z', 'g'/'G' count a goal, '1' and '2' start a half with its kickoff procedure, 'h' starts
// half time (the second half follows by itself only after the first), 'c' and cards are
// recorded. After the end of the match commands are still delivered but change nothing.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/truth.h"
#include "sim/wire/field_geometry.h"
#include "sim/wire/referee_command.h"
#include "sim/wire/team_colour.h"
#include "sim/wire/time.h"
#include "sim/wire/vec2.h"

namespace sim {

struct RefereeConfig {
  double half_duration_s = 600.0;   // two 10-minute halves (paper, section 2.1)
  double half_time_break_s = 10.0;  // simulated teams need no rest; long enough to see in a log
  double latency_s = 0.1;           // from the referee's decision to the teams' serial ports
  wire::TeamColour first_kickoff = wire::TeamColour::kYellow;  // the coin toss
  int goalie_id_yellow = 0;  // declared before the match (2004 rules)
  int goalie_id_blue = 0;
  double restart_delay_s = 1.0;     // from 'S' to the restart command (kickoff, free kick, penalty)
  double ready_timeout_s = 3.0;     // ' ' after this even when robots are not yet placed
  double restart_timeout_s = 10.0;  // 's' when a restart is not taken in this time
  double stuck_time_s = 3.0;        // a ball nobody moves for this long is stuck...
  double stuck_distance_m = 0.03;   // ... "not moving" means within this distance
  double stuck_wall_margin_m = 0.1;       // ... near a wall: its edge this close to a wall
  double stuck_robot_distance_m = 0.2;    // ... between robots: two robots this close to it
  double ball_in_play_distance_m = 0.05;  // a restart is taken once the ball moves this far
  double placement_wall_margin_m = 0.1;   // a free kick ball's edge is this far from walls
  // ... and this far from a defense area's line: a robot's diameter and a margin, so that the
  // kicker can stand behind the ball without entering the area (the 2004 rules do not say
  // where such a free kick is taken; a ball just outside the line could only be kicked along
  // it or across the goal).
  double placement_defense_margin_m = 0.2;
  double stop_distance_m = 0.5;      // robots keep this far from the ball while stopped
  double placed_speed_mps = 0.1;     // robots slower than this count as placed
  double penalty_clearance_m = 0.4;  // 2004 rules: other robots 0.4 m behind the penalty mark
  bool operator==(const RefereeConfig&) const = default;
};

enum class GamePhase {
  kPreMatch,      // before start_match()
  kHalted,        // 'H'
  kStopped,       // 'S', the referee may be waiting to issue a restart
  kKickoff,       // kickoff command issued, waiting for ' '
  kPenalty,       // penalty command issued, waiting for ' '
  kRestartReady,  // ' ' or a free kick command issued, waiting for the ball to be kicked
  kRunning,       // normal play
  kHalfTime,      // 'h', the break between the halves
  kTimeout,       // 't'/'T' until 'z'
  kEnded,         // after the second half
};

struct Score {
  int yellow = 0;
  int blue = 0;
  bool operator==(const Score&) const = default;
  int of(wire::TeamColour t) const { return t == wire::TeamColour::kYellow ? yellow : blue; }
};

// What the referee decided during one call: commands in the order issued, and a ball
// placement that the world applies before the next tick (the ball at rest on that spot).
struct RefereeOutput {
  std::vector<wire::RefereeCommand> commands;
  std::optional<wire::Vec2> place_ball_m;
  // Half time: every robot and the ball mirrored through the centre spot, at rest.
  bool mirror_robots = false;
};

// Why the referee made a decision, for the arena's game-quality figures (arena/run/game_quality.h),
// so that they need not read the detail's words. kNone for decisions with one reason only
// (kickoffs, half time, ...) and for operator commands.
enum class RefereeCause {
  kNone,
  kStuckAtWall,         // free_kick: the ball stuck near a wall or in a goal mouth
  kStuckBetweenRobots,  // free_kick: the ball stuck between two robots
  kDefenseAreaTouch,    // penalty: a field robot touched the ball in its own defense area
  kRobotsPlaced,        // ready: every robot placed for the kickoff or penalty
  kReadyTimeout,        // ready: robots not placed after ready_timeout_s
  kRestartNotTaken,     // force_start: the restart not taken within restart_timeout_s
};

// A judged event, for the match log and summary. Kinds: goal, kickoff, free_kick,
// indirect_free_kick, penalty, ready, force_start, first_half, half_time, second_half, end,
// timeout, and operator (any other injected command).
struct RefereeEvent {
  wire::Time time;
  std::string kind;                      // "goal", "free_kick", "penalty", "half_time", "end", ...
  std::optional<wire::TeamColour> team;  // the team the decision favours
  std::string detail;                    // e.g. "blue/2 touched the ball in its defense area"
  RefereeCause cause = RefereeCause::kNone;  // not in the log: the detail says it in words
};

// What the referee restarts the game with once the stop after a decision is over.
enum class RestartKind { kKickoff, kDirectFreeKick, kPenalty };
struct PendingRestart {
  RestartKind kind = RestartKind::kKickoff;
  wire::TeamColour team = wire::TeamColour::kYellow;  // the team that takes it
  wire::Vec2 spot_m;                                  // where the ball waits
  wire::Time at;                                      // when the command is issued
  std::string reason;                                 // for the event detail
  bool operator==(const PendingRestart&) const = default;
};

// Everything the referee keeps from one tick to the next but its record of events and the
// stuck-ball timer: a world started from a moment of a logged match (`arena branch`,
// docs/branch.md) gives it to restore(). Times are ticks of the match clock.
struct RefereeState {
  wire::Time now;  // the tick the state is of (the referee's last update)
  GamePhase phase = GamePhase::kRunning;
  Score score;
  int half = 1;
  bool yellow_defends_negative_x = true;
  std::int64_t half_ticks = 0;  // game time of the current half
  std::optional<wire::RefereeCommand> last_command;
  std::optional<BallTouch> last_toucher;  // its team is the last touch
  std::optional<PendingRestart> pending;
  wire::TeamColour restart_team = wire::TeamColour::kYellow;  // of the restart in progress
  std::optional<wire::Vec2> restart_spot_m;
  wire::Time phase_since;  // start of a preparation, ready wait or break
  wire::Vec2 ball_m;       // the ball now
  bool operator==(const RefereeState&) const = default;
};

class Referee {
 public:
  // `ball_radius_m` is the simulated ball's (BallConfig): a goal needs the whole ball over the
  // line.
  Referee(const RefereeConfig& config, const wire::FieldGeometry& field, wire::TickRate rate,
          double ball_radius_m);

  // '1' and the first-half kickoff procedure.
  RefereeOutput start_match(wire::Time now);
  // Starts with the game running, as after a force start, without issuing a command
  // (scenarios start this way unless their events say otherwise).
  void start_running(wire::Time now);
  // A scripted command (scenario events): issued as if the operator had typed it, and the
  // referee's own state follows it ('S' stops, 's' runs, 'H' halts, 'k' starts a kickoff...).
  RefereeOutput inject(wire::RefereeCommand command, wire::Time now);
  // Once per tick, after the physics step.
  RefereeOutput update(const WorldTruth& truth);
  // Takes up a state given from outside (a logged match's moment), with no events recorded
  // and the stuck-ball timer starting afresh.
  void restore(const RefereeState& state);

  GamePhase phase() const { return phase_; }
  const Score& score() const { return score_; }
  int half() const { return half_; }
  // Yellow defends the -x goal in the first half (DESIGN.md section 5); flips at half time.
  bool yellow_defends_negative_x() const { return yellow_defends_negative_x_; }
  // The x sign of the goal that team `t` defends.
  int defended_goal_sign(wire::TeamColour t) const;
  std::optional<wire::RefereeCommand> last_command() const { return last_command_; }
  std::optional<wire::TeamColour> last_touch() const { return last_touch_; }
  // Game time of the current half, in seconds (stops while halted, at half time and in timeouts).
  double half_elapsed_s() const;
  const std::vector<RefereeEvent>& events() const { return events_; }
  // During a kickoff or penalty preparation: whether the robots of `team` stand where the ready
  // check wants them (its per-team half: ' ' comes once both teams are placed). False in any
  // other phase.
  bool team_placed(const WorldTruth& truth, wire::TeamColour team) const;

 private:
  struct WallSegment {
    wire::Vec2 a, b;
  };

  // Output and log.
  void issue(wire::RefereeCommand command, RefereeOutput& out);
  void record(wire::Time time, std::string kind, std::optional<wire::TeamColour> team,
              std::string detail, RefereeCause cause = RefereeCause::kNone);
  void place_on_spot(wire::Vec2 spot_m, RefereeOutput& out);

  // Per-tick bookkeeping.
  bool clock_runs() const;
  void advance_clock(wire::Time now);
  void track_touches(const std::vector<BallTouch>& touches);

  // Judgements, each returns true when it changed the phase.
  bool judge_time(wire::Time now, RefereeOutput& out);
  bool judge_goal(const WorldTruth& truth, RefereeOutput& out);
  bool judge_defense_foul(const WorldTruth& truth, RefereeOutput& out);
  bool judge_stuck(const WorldTruth& truth, RefereeOutput& out);
  void judge_restart_taken(const WorldTruth& truth, RefereeOutput& out);
  void judge_placement(const WorldTruth& truth, RefereeOutput& out);
  void judge_break(wire::Time now, RefereeOutput& out);
  void issue_due_restart(wire::Time now, RefereeOutput& out);

  // Phase changes.
  void stop_for(PendingRestart restart, RefereeOutput& out);
  void start_kickoff_procedure(wire::TeamColour team, std::string reason, wire::Time now,
                               RefereeOutput& out);
  void start_first_half(wire::Time now, RefereeOutput& out);
  void start_half_time(wire::Time now, RefereeOutput& out);
  void start_second_half(wire::Time now, RefereeOutput& out);
  void end_match(wire::Time now, RefereeOutput& out);
  void prepare(GamePhase phase, wire::TeamColour team, wire::Vec2 spot_m, wire::Time now);
  void enter_restart_ready(std::optional<wire::Vec2> spot_m, wire::Time now);
  void enter_running();
  void apply_operator(wire::RefereeCommand command, wire::Time now, RefereeOutput& out);

  // Geometry and placement checks.
  int goalie_id(wire::TeamColour t) const;
  wire::TeamColour defender_of(int goal_sign) const;
  double wall_distance(wire::Vec2 p) const;
  bool near_wall(wire::Vec2 p) const;
  int robots_near(const WorldTruth& truth, wire::Vec2 p) const;
  wire::Vec2 free_kick_spot(wire::Vec2 p) const;
  wire::Vec2 outside_defense_area(wire::Vec2 p, int sign) const;
  wire::TeamColour free_kick_team(wire::Vec2 ball_m) const;
  bool robots_placed_for_kickoff(const WorldTruth& truth) const;
  bool robots_placed_for_penalty(const WorldTruth& truth) const;
  bool placed_for_kickoff(const RobotTruth& r) const;
  bool placed_for_penalty(const RobotTruth& r, const RobotTruth* kicker) const;
  const RobotTruth* penalty_kicker(const WorldTruth& truth) const;

  RefereeConfig config_;
  wire::FieldGeometry field_;
  wire::TickRate rate_;
  double ball_radius_m_;
  GamePhase phase_ = GamePhase::kPreMatch;
  Score score_;
  int half_ = 1;
  bool yellow_defends_negative_x_ = true;
  std::optional<wire::RefereeCommand> last_command_;
  std::optional<wire::TeamColour> last_touch_;
  std::int64_t half_ticks_ = 0;
  std::vector<RefereeEvent> events_;

  std::vector<WallSegment> walls_;  // inner faces of the walls and goal boxes
  std::optional<PendingRestart> pending_;
  wire::TeamColour restart_team_ = wire::TeamColour::kYellow;  // of the restart in progress
  std::optional<wire::Vec2> restart_spot_m_;  // where the ball waits; unknown until seen
  wire::Time phase_since_;                    // start of a preparation, ready wait or break
  wire::Time last_update_;
  std::optional<wire::Vec2> ball_m_;  // the ball at the last update, or where it was put
  std::optional<BallTouch> last_toucher_;
  std::optional<wire::Vec2> stuck_ref_m_;
  wire::Time stuck_since_;
};

}  // namespace sim
