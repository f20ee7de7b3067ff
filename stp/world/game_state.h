// The game state a team keeps from its RefBox characters (paper, section 2.2.2: "the game
// state, as received from the referee"; section 2.1 for the 2003-04 protocol): whether play is
// halted, stopped, being set up for a restart, waiting for the restart kick, or running; which
// restart it is and whose; the score; the half. Everything is seen from the team: "ours" and
// "theirs", never yellow and blue, so plays and predicates read the same for either colour.
//
// A restart ends, and the game runs, when the ball is put in play: after the ready signal
// (' ') the team watches the ball, and once it has moved `kick_detect_m` from where it lay when
// the ready signal came the restart is over (the RefBox of 2004 sent nothing more; robots had to
// see the kick, as the referee's own rule of 50 mm does). A force start ('s') runs the game at
// once.
//
// The sequences the referee (sim/referee.h) actually sends, and the states they give:
//   kickoff:   S (stopped), k/K (setup), ' ' (ready), the kick (running)
//   penalty:   S, p/P (setup), ' ' (ready), the kick (running)
//   free kick: S, f/F (ready at once: no ' ' follows a free kick), the kick (running)
//   not taken: ... 's' after the referee's restart timeout (running)
//   goal:      g/G (counted; stopped), then the kickoff sequence for the other team
//   halves:    1, S, k...; h (halted, half time); 2 (half = 2), S, K...; H at the end
// Other characters: H halts; t/T start a timeout (halted) until z (stopped); c cancels whatever
// was going on (stopped); ' ' with no restart pending runs the game; cards change nothing.
// Halt, stop, cancel and timeouts drop a pending restart: the referee calls it again afterwards.
//
// What follows a stop: the 2004 RefBox sent the restart only restart_delay_s (1 s) after 'S',
// and the referee judges placement 3 s after that, so a team that waits for the restart
// command loses a quarter of its time. The characters often say what comes: after a goal
// ('g'/'G') the kickoff by the team that conceded; after '1' the first half's kickoff (whose,
// the coin toss says: unknown, so taken as theirs, whose rules bind more robots); after '2' the
// kickoff by the team that did not kick off the first half. A stop after a defense-area foul
// comes with the ball on the penalty mark (the referee puts it there at the 'S'): a ball seen
// on a mark while stopped announces that side's penalty. `expected` holds that restart while
// stopped; the placement rules and the restart predicates apply it at once (prepares()).
#pragma once

#include <optional>

#include "sim/wire/referee_command.h"
#include "sim/wire/team_colour.h"
#include "sim/wire/time.h"
#include "sim/wire/vec2.h"

namespace stp::world {

enum class RunState {
  kHalted,        // 'H', half time, timeouts, and before the first command
  kStopped,       // 'S': keep 500 mm from the ball
  kRestartSetup,  // a kickoff or penalty was called (k K p P): take positions
  kRestartReady,  // ' ' after a restart, or a free kick (f F i I): the kicker may kick;
                  // ends when the ball moves
  kRunning,       // the ball is in play
};

enum class Restart { kNone, kKickoff, kDirectFreeKick, kIndirectFreeKick, kPenalty };

const char* to_string(RunState s);
const char* to_string(Restart r);

struct GameState {
  RunState run = RunState::kHalted;
  Restart restart = Restart::kNone;  // kNone unless run is kRestartSetup or kRestartReady
  bool restart_ours = false;         // the restart is awarded to us
  int our_goals = 0;
  int their_goals = 0;
  int half = 1;            // 1 or 2
  bool half_time = false;  // between 'h' and the next half ('1' or '2')
  bool timeout = false;    // either team's timeout, until 'z'
  sim::wire::Time since;   // when `run` last changed
  // Where the ball was when the ready signal came (team frame), for detecting the kick.
  std::optional<sim::wire::Vec2> ready_ball_m;
  // The last character received, for those who react to events (a goal, a card).
  std::optional<sim::wire::RefereeCommand> last_command;
  // While stopped: the restart known to follow (see the header comment), kNone when unknown.
  Restart expected = Restart::kNone;
  bool expected_ours = false;
  bool operator==(const GameState&) const = default;

  bool restart_pending() const {
    return run == RunState::kRestartSetup || run == RunState::kRestartReady;
  }
  bool is(Restart r, bool ours) const {
    return restart_pending() && restart == r && restart_ours == ours;
  }
  // The restart the robots take their places for now: the one called, or while stopped the
  // one expected to follow.
  bool prepares(Restart r) const {
    return (restart_pending() && restart == r) || (run == RunState::kStopped && expected == r);
  }
  bool prepares(Restart r, bool ours) const {
    return is(r, ours) || (run == RunState::kStopped && expected == r && expected_ours == ours);
  }
  // Whose the prepared restart is (the called one's side, else the expected one's).
  bool prepares_ours() const { return restart_pending() ? restart_ours : expected_ours; }
  // A restart is called or expected: open play (offense, defense) is over.
  bool restart_coming() const {
    return restart_pending() || (run == RunState::kStopped && expected != Restart::kNone);
  }
};

struct GameStateConfig {
  double kick_detect_m = 0.05;  // ball displacement that ends a restart (SSL 2004 rule)
  // A stopped ball this near a penalty mark lies on it (the referee's hand puts it within
  // 1 cm; tracking adds a few millimetres). A free kick's ball is placed clear of the defense
  // areas (sim/referee.h: 3 cm nearer the halfway line than the mark at the least), so it
  // does not pass for a penalty's.
  double spot_tolerance_m = 0.02;
  bool operator==(const GameStateConfig&) const = default;
};

// Folds RefBox characters and ball observations into a GameState.
class GameStateTracker {
 public:
  // `penalty_mark_x_m`: the distance of the penalty marks from the centre line (the field's).
  GameStateTracker(sim::wire::TeamColour us, const GameStateConfig& config = {},
                   double penalty_mark_x_m = kDefaultPenaltyMarkX_m);
  static constexpr double kDefaultPenaltyMarkX_m = 1.4 - 0.45;  // FieldGeometry's defaults

  void on_referee(sim::wire::RefereeCommand command, sim::wire::Time now);
  // Called every frame with the team's ball estimate (team frame), when it has one.
  void on_ball(std::optional<sim::wire::Vec2> ball_m, sim::wire::Time now);
  const GameState& state() const { return state_; }

 private:
  void set_run(RunState run, sim::wire::Time now);
  void call_restart(Restart restart, bool ours, RunState run, sim::wire::Time now);

  void expect(Restart restart, bool ours);
  void expect_from_ball(sim::wire::Vec2 ball_m);

  sim::wire::TeamColour us_;
  GameStateConfig config_;
  double penalty_mark_x_m_;
  GameState state_;
  bool ready_pending_ball_ = false;  // ' ' came; ready_ball_m is set by the next on_ball
  // Whose kickoff began the first half, once seen: the second half is the other team's.
  std::optional<bool> first_kickoff_ours_;
  bool expected_from_ball_ = false;  // `expected` came from the ball on a mark, not a command
};

}  // namespace stp::world
