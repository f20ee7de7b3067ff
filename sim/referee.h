// The automatic referee: the 2004 human referee and the RefBox operator in one (paper,
// section 2.1). It watches ground truth once per tick and speaks RefBox characters
// (sim/wire/referee_command.h); the world delivers each character to both teams after the
// configured latency, and applies the referee's ball placements at once, as the human
// referee put the ball on its spot by hand.
//
// What it judges:
// - goals: the ball wholly past the goal line between the posts ('g'/'G' for the scorer,
//   then the kickoff procedure for the team that conceded);
// - time: two halves (default 10 min, paper section 2.1), half time ('h'), side switch and
//   the second half ('2'), the end of the match ('H');
// - the kickoff procedure: 'S', ball to the centre, 'k'/'K', then ' ' (ready) once the robots
//   are placed or after a timeout, then normal play once the ball is kicked ('s' if nobody
//   kicks within the restart timeout);
// - a stuck ball: nobody moves it for a while near a wall or between robots: 'S', the ball
//   placed clear of the wall, a direct free kick ('f'/'F') to the team that did not touch
//   the ball last;
// - a defense-area foul: a defender other than the goalie touches the ball inside its own
//   defense area: 'S', the ball on the penalty mark, 'p'/'P' for the attackers, ' ' ready.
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
  double half_duration_s = 600.0;    // two 10-minute halves (paper, section 2.1)
  double half_time_break_s = 10.0;   // simulated teams need no rest; long enough to see in a log
  double latency_s = 0.1;            // from the referee's decision to the teams' serial ports
  wire::TeamColour first_kickoff = wire::TeamColour::kYellow;  // the coin toss
  int goalie_id_yellow = 0;          // declared before the match (2004 rules)
  int goalie_id_blue = 0;
  double restart_delay_s = 1.0;      // from 'S' to the restart command (kickoff, free kick, penalty)
  double ready_timeout_s = 3.0;      // ' ' after this even when robots are not yet placed
  double restart_timeout_s = 10.0;   // 's' when a restart is not taken in this time
  double stuck_time_s = 3.0;         // a ball nobody moves for this long is stuck...
  double stuck_distance_m = 0.03;    // ... "not moving" means within this distance
  double stuck_wall_margin_m = 0.1;  // ... near a wall: its centre this close to a wall
  double stuck_robot_distance_m = 0.2;  // ... between robots: two robots this close to it
  double ball_in_play_distance_m = 0.05;  // a restart is taken once the ball moves this far
  double placement_wall_margin_m = 0.1;   // a free kick ball is placed this far from walls
  double stop_distance_m = 0.5;      // robots keep this far from the ball while stopped
  double placed_speed_mps = 0.1;     // robots slower than this count as placed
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
};

// A judged event, for the match log and summary.
struct RefereeEvent {
  wire::Time time;
  std::string kind;    // "goal", "free_kick", "penalty", "half_time", "end", ...
  std::optional<wire::TeamColour> team;  // the team the decision favours
  std::string detail;  // e.g. "blue/2 touched the ball in its defense area"
};

class Referee {
 public:
  Referee(const RefereeConfig& config, const wire::FieldGeometry& field, wire::TickRate rate);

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

 private:
  // The implementation's own state and helpers live here (referee.cpp).
  RefereeConfig config_;
  wire::FieldGeometry field_;
  wire::TickRate rate_;
  GamePhase phase_ = GamePhase::kPreMatch;
  Score score_;
  int half_ = 1;
  bool yellow_defends_negative_x_ = true;
  std::optional<wire::RefereeCommand> last_command_;
  std::optional<wire::TeamColour> last_touch_;
  std::int64_t half_ticks_ = 0;
  std::vector<RefereeEvent> events_;
};

}  // namespace sim
