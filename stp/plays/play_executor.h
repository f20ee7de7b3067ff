// Play execution (paper, section 5.3): one running play. Every frame it
//   1. checks the play's DONE conditions (in file order) and its timeout;
//   2. binds the opponent roles (OROLE, in file order, each from the opponents not yet taken);
//   3. assigns the roles to the field robots in priority order by each role's tactic cost, with
//      a bias toward the current holders (role_assignment.h); while a kickoff or penalty is set
//      up, for the earliest last arrival instead (placement_assignment.h);
//   4. runs each role's current tactic for its robot; a robot with an opportunity
//      (opportunism.h) runs `shoot A` or `clear` instead while the chance lasts, except a robot
//      whose role's tactic is already that action (a `shoot` role keeps its own shoot, with its
//      hysteresis and its watch for the kick, so that its play can still complete);
//   5. steps every role to its next tactic together when the active role's tactic (the first
//      role whose tactic is active, i.e. handles the ball) succeeds. When that role has no next
//      tactic the sequence is finished and the play ends `completed`; a failed active tactic
//      ends it `aborted`. Roles with shorter sequences keep their last tactic.
// Side-dependent coordinates (`{S ...}`) are bound when a tactic starts (tactic_params.h).
// The referee's stoppages are judged by the play engine, which owns the executor.
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "sim/wire/random_stream.h"
#include "stp/plays/decision_streams.h"
#include "stp/plays/opportunism.h"
#include "stp/plays/play.h"
#include "stp/plays/role_assignment.h"
#include "stp/tactics/tactic.h"
#include "stp/tactics/tactic_tuning.h"
#include "stp/world/belief.h"
#include "stp/world/predicates.h"

namespace stp::plays {

struct PlayExecutorConfig {
  // "a play typically lasts 5-30 s" (section 2.1); the play's TIMEOUT overrides it.
  double default_timeout_s = 20.0;
  RoleAssignmentConfig roles;
  OpportunismConfig opportunism;
  double orole_switch_m = 0.15;  // an opponent role changes hands only for a clearly better one
  // The team's tactic tunables: the roles' tactics and the opportunist's are built with them.
  tactics::TacticTuning tactics;
};

// Why a play ended.
enum class EndCause { kDone, kSequenceFinished, kActiveFailed, kTimeout };
const char* to_string(EndCause c);

struct PlayEnd {
  PlayResult result = PlayResult::kAborted;
  EndCause cause = EndCause::kDone;
  bool operator==(const PlayEnd&) const = default;
};

// One robot's work this frame.
struct RobotTask {
  int robot_id = 0;
  int role = 0;             // the play's role number; 0 for an opportunist
  std::string tactic_line;  // canonical
  tactics::TacticOutput output;
  bool opportunistic = false;
};

struct ExecutionFrame {
  std::optional<PlayEnd> ended;  // set on the frame the play ends (tasks still run that frame)
  std::vector<RobotTask> tasks;
};

class PlayExecutor {
 public:
  PlayExecutor(const Play& play, const world::Belief& start, const PlayExecutorConfig& config);

  // `robots`: the field robots available (the goalie excluded), by id.
  // Each robot's tactic draws from streams.tactic(its id).
  ExecutionFrame step(const world::Belief& belief, const world::Predicates& predicates,
                      std::span<const int> robots, DecisionStreams& streams);

  // Continues the play from `step` with the roles held as given and its start time, as at a
  // moment of a match (a warm start): each role's tactic of that step starts afresh, its sides
  // bound with `belief` (the one the play started with, when known).
  void resume(std::size_t step, const std::vector<std::optional<int>>& roles, double started_s,
              const world::Belief& belief);

  const Play& play() const { return play_; }
  double started_s() const { return started_s_; }
  std::size_t step_index() const { return step_; }
  const std::vector<std::optional<int>>& assignment() const { return assignment_; }
  bool ended() const { return ended_.has_value(); }

 private:
  struct RoleRun {
    std::unique_ptr<tactics::Tactic> tactic;
    std::string line;
  };
  void start_step(const world::Belief& belief);
  std::optional<PlayEnd> check_done(const world::Predicates& predicates,
                                    const world::Belief& belief);
  void bind_opponents(const world::Belief& belief);
  std::optional<std::size_t> active_role() const;
  // Some role has an active tactic at a later step than `step`.
  bool active_tactic_after(std::size_t step) const;

  Play play_;
  PlayExecutorConfig config_;
  double started_s_ = 0.0;
  std::size_t step_ = 0;
  std::vector<RoleRun> roles_;                  // by role index
  std::vector<std::optional<int>> assignment_;  // robot per role index
  tactics::RoleBindings bindings_;
  OpportunityMonitor opportunity_;
  std::unique_ptr<tactics::Tactic> opportunist_;  // the tactic of the chance being taken
  std::optional<OpportunityChance> chance_;
  std::optional<PlayEnd> ended_;
};

// A conjunction's value (all literals, negations applied).
bool holds(const Conjunction& c, const world::Predicates& predicates);
// The play's applicability: any of its APPLICABLE conjunctions holds.
bool applicable(const Play& play, const world::Predicates& predicates);

}  // namespace stp::plays
