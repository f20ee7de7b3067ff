// The play engine (paper, sections 5.3 and 5.4): the team's playbook in action. Every frame it
//   - ends the running play when the referee awards something (section 5.3, "Play termination"):
//     a goal for us `succeeded`, against us `failed`; a penalty for us `succeeded`, against us
//     `failed`; a free kick for us `completed`, for them `aborted`;
//   - otherwise steps the running play (play_executor.h), which may end it by its DONE
//     conditions, its timeout or its finished sequence;
//   - when no play runs, selects one among the applicable plays with the adaptation rule's
//     probabilities (adaptation_rule.h) from the team's decision stream.
//
// Credit (which play an outcome is blamed on, and so whose weight adapts), after CMDragons:
//   - a play is credited with its result only if it ran at least `min_run_s` (1 s): a play cut
//     short at once did not cause what happened;
//   - a referee outcome that comes within `blame_window_s` (2 s; `goal_window_s`, 4 s, for goals
//     and penalties, which take a shot's flight or a foul's call to happen) after the previous
//     play ended, while the current play has not yet run `min_run_s`, is credited to that
//     previous play instead (a shot completed by one play and scored just after it).
// A break in the game (halted, half time, a timeout, the end) ends the running play without a
// result anyone is credited with (it is recorded `aborted` with cause `break`, uncredited), and no
// play runs until the game resumes: nobody's plan survives a change of ends.
// Every play start and end is recorded (name, times, result, cause, whether and to whom it was
// credited, the selection probability) for the log and the summary; selection counts and the
// weights give the paper's Tables 9 and 10.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "sim/wire/random_stream.h"
#include "stp/plays/adaptation_rule.h"
#include "stp/plays/decision_streams.h"
#include "stp/plays/play_executor.h"
#include "stp/plays/play_resume.h"
#include "stp/plays/playbook.h"
#include "stp/world/belief.h"
#include "stp/world/predicates.h"

namespace stp::plays {

struct CreditConfig {
  double min_run_s = 1.0;
  double blame_window_s = 2.0;
  double goal_window_s = 4.0;
  bool operator==(const CreditConfig&) const = default;
};

struct PlayEngineConfig {
  PlayExecutorConfig executor;
  AdaptationConfig adaptation;
  CreditConfig credit;
};

// Why a play ended, as the log writes it: the executor's causes and the referee's awards.
enum class PlayEndCause {
  kDone,
  kSequenceFinished,
  kActiveFailed,
  kTimeout,
  kGoalFor,
  kGoalAgainst,
  kPenaltyFor,
  kPenaltyAgainst,
  kFreeKickFor,
  kFreeKickAgainst,
  kBreak,  // halt, half time, a timeout or the match's end: no result, never credited
};
const char* to_string(PlayEndCause c);

struct PlayRecord {
  std::size_t play = 0;  // index into the playbook
  std::string name;
  double start_s = 0.0;
  double probability = 1.0;  // of its selection
  std::optional<double> end_s;
  std::optional<PlayResult> result;
  std::optional<PlayEndCause> cause;
  bool credited = false;  // its weight was updated with its own result
  // A later referee outcome credited to this play (the blame window).
  std::optional<PlayResult> late_result;
  // The playbook entries that were applicable when it was selected, in playbook order: the
  // choice the rule had (the contextual regret of arena/batch/regret.h compares against the best of
  // them). Not written to the log's frame lines, only to the tournament journal.
  std::vector<std::size_t> applicable;
  bool operator==(const PlayRecord&) const = default;
};

// One row of Tables 9 and 10.
struct PlayUsage {
  std::string name;
  double weight = 0.0;
  int selections = 0;
  double selection_fraction = 0.0;
  bool operator==(const PlayUsage&) const = default;
};

struct PlayEngineDiagnostics {
  std::int64_t frames_without_play = 0;  // no play applicable
  std::int64_t rejected_updates = 0;
  bool operator==(const PlayEngineDiagnostics&) const = default;
};

struct EngineFrame {
  std::vector<RobotTask> tasks;
  std::optional<std::size_t> started;  // a play started this frame (record index)
  std::optional<std::size_t> ended;    // a play ended this frame (record index)
};

class PlayEngine {
 public:
  PlayEngine(const Playbook& playbook, const PlayEngineConfig& config);

  // Selection draws from streams.selection(), each robot's tactic from streams.tactic(id).
  EngineFrame step(const world::Belief& belief, const world::Predicates& predicates,
                   std::span<const int> robots, DecisionStreams& streams);

  // A warm start (play_resume.h): the rule takes the credits in order, and the play, when
  // given, runs from its step with its roles as if selected at its start time (its record opens
  // the history; the selection is not counted again), its side-dependent coordinates bound with
  // `at_start` (the belief when it started, or the nearest known). Entries out of range are
  // ignored.
  void resume(const std::vector<PlayCredit>& credits, const std::optional<ResumedPlay>& play,
              const world::Belief& belief, const world::Belief& at_start);

  const Playbook& playbook() const { return playbook_; }
  const std::vector<PlayRecord>& history() const { return history_; }
  std::vector<PlayUsage> usage() const;
  std::vector<double> weights() const { return rule_.weights(); }
  const PlayExecutor* running() const { return running_ ? &*running_ : nullptr; }
  const PlayEngineDiagnostics& diagnostics() const { return diagnostics_; }

 private:
  std::optional<std::pair<PlayResult, PlayEndCause>> referee_outcome(const world::GameState& g);
  void finish(PlayResult result, PlayEndCause cause, double now_s);
  void credit_late(PlayResult result, PlayEndCause cause, double now_s);
  void update_rule(PlayRecord& record, PlayResult result);
  bool start(const world::Belief& belief, const world::Predicates& predicates,
             sim::wire::RandomStream& selection);

  Playbook playbook_;
  PlayEngineConfig config_;
  AdaptationRule rule_;
  std::optional<PlayExecutor> running_;
  std::vector<PlayRecord> history_;
  std::vector<int> selections_;
  std::optional<world::GameState> last_game_;
  PlayEngineDiagnostics diagnostics_;
};

}  // namespace stp::plays
