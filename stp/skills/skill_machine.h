// The skill state machine (SSM) executor of one robot (paper, section 3.2 and Table 1, lines
// 8-10): each frame it takes the tactic's SkillRequest (which machine, with which parameters)
// and runs the machine's current skill: sensory processing once (ball_sensors.h), then the
// skill's transitions, then its command generation (section 4.2).
//
//   - A machine different from last frame's starts at its first skill ("If the skill state
//     machine differs from that executed previously, then execution begins at the first skill");
//     so does the same machine after restart() (Table 1: NewTactic). Either is counted as a
//     Command transition from the skill that was running (Table 11's "Command" rows).
//   - The same machine continues at the skill last transitioned to.
//   - The tactic's parameters are applied every frame (they are read from the request).
//   - A skill may hand over only to a skill of the running machine (machine_skills()); a
//     request for any other is refused and counted in the diagnostics.
//   - Transitions chain within the frame: the new skill runs its transitions (and, when it stays,
//     its command generation) in the same frame, up to max_transitions_per_frame skill
//     transitions (the Command transition is not counted), so an oscillation can never hang; the
//     skill reached when the bound is hit generates the command.
//   - Time in a skill is belief.time minus the tick it began at, in seconds (no wall clock).
//
// Every transition goes into a TransitionStats (Table 11) and a LoopDetector (section 6.2),
// which the machine owns and exposes.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "sim/wire/time.h"
#include "stp/nav/robot_command.h"
#include "stp/skills/ball_sensors.h"
#include "stp/skills/loop_detector.h"
#include "stp/skills/skill.h"
#include "stp/skills/skill_config.h"
#include "stp/skills/skill_context.h"
#include "stp/skills/skill_request.h"
#include "stp/skills/transition_stats.h"
#include "stp/world/belief.h"

namespace stp::skills {

// The skills of each machine, the first one first:
//   Stop {Stop}; Velocity {Velocity}; Position {Position};
//   MoveBall {GotoBall, StealBall, DriveToGoal, BumpToGoal, Kick, SpinAtBall, PullOffWall};
//   DribbleToPoint {GotoBall, DribbleToPosition, PullOffWall, SpinAtBall};
//   Receive {ReceiveBall, GotoBall} (GotoBall for a pass that stopped short);
//   Goalie {Block, GotoBall, Kick} (clearing a ball that lies in our defense area);
//   Block {Block}.
std::span<const Skill> machine_skills(Machine m);
Skill first_skill(Machine m);
bool machine_has(Machine m, Skill s);

// One skill's transitions and command generation, by skill (the switch of STYLE.md item 5).
std::optional<Transition> skill_transition(Skill s, const SkillContext& ctx);
nav::RobotCommand skill_command(Skill s, const SkillContext& ctx);

struct TransitionRecord {
  Skill from = Skill::kStop;
  Cause cause = Cause::kCommand;
  Skill to = Skill::kStop;
  sim::wire::Time time;
  bool operator==(const TransitionRecord&) const = default;
};

// Things that went wrong, counted, never thrown (STYLE.md item 8).
struct SkillMachineDiagnostics {
  std::int64_t frames = 0;                // executions with the robot in the belief
  std::int64_t robot_missing = 0;         // executions without it (the command is a stop)
  std::int64_t chain_limit_hits = 0;      // frames that stopped at the transition bound
  std::int64_t rejected_transitions = 0;  // requests for a skill outside the machine
  bool operator==(const SkillMachineDiagnostics&) const = default;
};

class SkillMachine {
 public:
  explicit SkillMachine(const SkillConfig& config = {}, const LoopDetectorConfig& loops = {});

  // One frame of Table 1, lines 8-10, for robot `robot_id`.
  nav::RobotCommand execute(const SkillRequest& request, const world::Belief& belief, int robot_id);
  // Table 1's NewTactic: the next execute() starts its machine at the first skill even if the
  // machine is the same (the team calls this when a role gets a new tactic).
  void restart() { restart_pending_ = true; }

  std::optional<Machine> machine() const { return machine_; }  // nullopt before the first frame
  Skill skill() const { return skill_; }
  const SkillEntry& entry() const { return entry_; }
  double time_in_skill_s(const world::Belief& belief) const {
    return belief.seconds_since(entry_.since);
  }
  // The last frame's sensors (nullopt before the first frame with the robot).
  const std::optional<BallSensors>& sensors() const { return sensors_; }
  // The transitions of the last frame, in order (for the log).
  const std::vector<TransitionRecord>& frame_transitions() const { return frame_transitions_; }
  const TransitionStats& stats() const { return stats_; }
  const LoopDetector& loops() const { return loops_; }
  const SkillMachineDiagnostics& diagnostics() const { return diagnostics_; }
  const SkillConfig& config() const { return config_; }

 private:
  void enter(Skill s, std::optional<Skill> from, Cause cause, const world::Belief& belief,
             const world::OwnRobot& robot, const BallSensors& sensors);
  void record(Skill from, Cause cause, Skill to, sim::wire::Time time);
  bool saw_kick(const world::OwnRobot& robot, const BallSensors& now) const;

  SkillConfig config_;
  std::optional<Machine> machine_;
  Skill skill_ = Skill::kStop;
  SkillEntry entry_;
  bool restart_pending_ = false;
  std::optional<BallSensors> sensors_;
  std::optional<sim::wire::Time> last_kick_;
  nav::RobotCommand last_command_;
  std::int64_t frame_ = 0;
  std::vector<TransitionRecord> frame_transitions_;
  TransitionStats stats_;
  LoopDetector loops_;
  SkillMachineDiagnostics diagnostics_;
};

}  // namespace stp::skills
