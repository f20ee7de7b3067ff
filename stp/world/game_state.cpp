// The game state from RefBox characters; see game_state.h for the sequences it follows.
#include "stp/world/game_state.h"

#include <cmath>

namespace stp::world {

using sim::wire::RefereeCommand;
using sim::wire::Time;

const char* to_string(RunState s) {
  switch (s) {
    case RunState::kHalted:
      return "halted";
    case RunState::kStopped:
      return "stopped";
    case RunState::kRestartSetup:
      return "restart_setup";
    case RunState::kRestartReady:
      return "restart_ready";
    case RunState::kRunning:
      return "running";
  }
  return "unknown";
}

const char* to_string(Restart r) {
  switch (r) {
    case Restart::kNone:
      return "none";
    case Restart::kKickoff:
      return "kickoff";
    case Restart::kDirectFreeKick:
      return "direct_free_kick";
    case Restart::kIndirectFreeKick:
      return "indirect_free_kick";
    case Restart::kPenalty:
      return "penalty";
  }
  return "unknown";
}

GameStateTracker::GameStateTracker(sim::wire::TeamColour us, const GameStateConfig& config,
                                   double penalty_mark_x_m)
    : us_(us), config_(config), penalty_mark_x_m_(penalty_mark_x_m) {}

void GameStateTracker::expect(Restart restart, bool ours) {
  state_.expected = restart;
  state_.expected_ours = ours;
  expected_from_ball_ = false;
}

// Only a stop whose restart the characters did not announce is read from the ball, and the
// reading follows the ball: a ball taken off the mark takes the expectation with it.
void GameStateTracker::expect_from_ball(sim::wire::Vec2 ball_m) {
  if (state_.expected != Restart::kNone && !expected_from_ball_) return;
  const bool on_mark = std::abs(ball_m.y) <= config_.spot_tolerance_m &&
                       std::abs(std::abs(ball_m.x) - penalty_mark_x_m_) <= config_.spot_tolerance_m;
  if (on_mark) {
    expect(Restart::kPenalty, ball_m.x > 0.0);  // their mark (+x) is our penalty
    expected_from_ball_ = true;
  } else if (expected_from_ball_) {
    expect(Restart::kNone, false);
  }
}

void GameStateTracker::set_run(RunState run, Time now) {
  if (run != state_.run) state_.since = now;
  state_.run = run;
  if (run != RunState::kStopped) expect(Restart::kNone, false);
  if (!state_.restart_pending()) {
    state_.restart = Restart::kNone;
    state_.restart_ours = false;
  }
  if (run != RunState::kRestartReady) {
    state_.ready_ball_m.reset();
    ready_pending_ball_ = false;
  }
}

void GameStateTracker::call_restart(Restart restart, bool ours, RunState run, Time now) {
  // A new call replaces any restart in progress, even one of the same kind: `since` restarts.
  state_.since = now;
  state_.run = run;
  state_.restart = restart;
  state_.restart_ours = ours;
  state_.ready_ball_m.reset();
  ready_pending_ball_ = run == RunState::kRestartReady;
  expect(Restart::kNone, false);
}

void GameStateTracker::on_referee(RefereeCommand command, Time now) {
  state_.last_command = command;
  const std::optional<sim::wire::TeamColour> team = sim::wire::team_of(command);
  const bool ours = team && *team == us_;
  switch (command) {
    case RefereeCommand::kHalt:
      set_run(RunState::kHalted, now);
      break;
    case RefereeCommand::kStop:
      set_run(RunState::kStopped, now);
      break;
    case RefereeCommand::kForceStart:
      set_run(RunState::kRunning, now);
      break;
    case RefereeCommand::kReady:
      if (state_.restart_pending()) {
        // Setup -> ready; a second ' ' while ready looks at the ball afresh.
        if (state_.run != RunState::kRestartReady) state_.since = now;
        state_.run = RunState::kRestartReady;
        state_.ready_ball_m.reset();
        ready_pending_ball_ = true;
      } else {
        set_run(RunState::kRunning, now);
      }
      break;
    case RefereeCommand::kKickoffYellow:
    case RefereeCommand::kKickoffBlue:
      if (state_.half == 1 && !first_kickoff_ours_) first_kickoff_ours_ = ours;
      call_restart(Restart::kKickoff, ours, RunState::kRestartSetup, now);
      break;
    case RefereeCommand::kPenaltyYellow:
    case RefereeCommand::kPenaltyBlue:
      call_restart(Restart::kPenalty, ours, RunState::kRestartSetup, now);
      break;
    // The referee sends no ' ' after a free kick: the kicker may kick as soon as it is called.
    case RefereeCommand::kDirectFreeYellow:
    case RefereeCommand::kDirectFreeBlue:
      call_restart(Restart::kDirectFreeKick, ours, RunState::kRestartReady, now);
      break;
    case RefereeCommand::kIndirectFreeYellow:
    case RefereeCommand::kIndirectFreeBlue:
      call_restart(Restart::kIndirectFreeKick, ours, RunState::kRestartReady, now);
      break;
    case RefereeCommand::kGoalYellow:
    case RefereeCommand::kGoalBlue:
      ++(ours ? state_.our_goals : state_.their_goals);
      // Play stops at a goal; the referee's 'S' and the kickoff by the team that conceded follow.
      set_run(RunState::kStopped, now);
      expect(Restart::kKickoff, !ours);
      break;
    case RefereeCommand::kFirstHalf:
      state_.half = 1;
      state_.half_time = false;
      first_kickoff_ours_.reset();
      expect(Restart::kKickoff, false);  // the coin toss is not sent: taken as theirs
      break;
    case RefereeCommand::kHalfTime:
      state_.half_time = true;
      set_run(RunState::kHalted, now);
      break;
    case RefereeCommand::kSecondHalf:
      state_.half = 2;
      state_.half_time = false;
      expect(Restart::kKickoff, first_kickoff_ours_ && !*first_kickoff_ours_);
      break;
    case RefereeCommand::kTimeoutYellow:
    case RefereeCommand::kTimeoutBlue:
      state_.timeout = true;
      set_run(RunState::kHalted, now);
      break;
    case RefereeCommand::kTimeoutEnd:
      if (!state_.timeout) break;  // as the referee: 'z' outside a timeout changes nothing
      state_.timeout = false;
      set_run(RunState::kStopped, now);
      break;
    case RefereeCommand::kCancel:
      state_.timeout = false;
      set_run(RunState::kStopped, now);
      expect(Restart::kNone, false);  // whatever was coming is called off
      break;
    case RefereeCommand::kYellowCardYellow:
    case RefereeCommand::kYellowCardBlue:
    case RefereeCommand::kRedCardYellow:
    case RefereeCommand::kRedCardBlue:
      break;  // the robot is taken off by hand; the game state does not change
  }
}

void GameStateTracker::on_ball(std::optional<sim::wire::Vec2> ball_m, Time now) {
  if (state_.run == RunState::kStopped && ball_m) expect_from_ball(*ball_m);
  if (state_.run != RunState::kRestartReady || !ball_m) return;
  if (ready_pending_ball_ || !state_.ready_ball_m) {
    state_.ready_ball_m = *ball_m;
    ready_pending_ball_ = false;
    return;
  }
  if ((*ball_m - *state_.ready_ball_m).norm() >= config_.kick_detect_m) {
    set_run(RunState::kRunning, now);
  }
}

}  // namespace stp::world
