// The skill state machine executor; see skill_machine.h.
#include "stp/skills/skill_machine.h"

#include <algorithm>
#include <array>

#include "stp/skills/block.h"
#include "stp/skills/bump_to_goal.h"
#include "stp/skills/dribble_to_position.h"
#include "stp/skills/drive_to_goal.h"
#include "stp/skills/goto_ball.h"
#include "stp/skills/kick.h"
#include "stp/skills/position.h"
#include "stp/skills/pull_off_wall.h"
#include "stp/skills/receive_ball.h"
#include "stp/skills/skill_geometry.h"
#include "stp/skills/spin_at_ball.h"
#include "stp/skills/steal_ball.h"
#include "stp/skills/stop.h"
#include "stp/skills/velocity.h"

namespace stp::skills {

std::span<const Skill> machine_skills(Machine m) {
  using S = Skill;
  static constexpr std::array<S, 1> kStop{S::kStop};
  static constexpr std::array<S, 1> kVelocity{S::kVelocity};
  static constexpr std::array<S, 1> kPosition{S::kPosition};
  static constexpr std::array<S, 7> kMoveBall{S::kGotoBall,   S::kStealBall, S::kDriveToGoal,
                                              S::kBumpToGoal, S::kKick,      S::kSpinAtBall,
                                              S::kPullOffWall};
  static constexpr std::array<S, 4> kDribbleToPoint{S::kGotoBall, S::kDribbleToPosition,
                                                    S::kPullOffWall, S::kSpinAtBall};
  static constexpr std::array<S, 2> kReceive{S::kReceiveBall, S::kGotoBall};
  static constexpr std::array<S, 3> kGoalie{S::kBlock, S::kGotoBall, S::kKick};
  static constexpr std::array<S, 1> kBlock{S::kBlock};
  switch (m) {
    case Machine::kStop:
      return kStop;
    case Machine::kVelocity:
      return kVelocity;
    case Machine::kPosition:
      return kPosition;
    case Machine::kMoveBall:
      return kMoveBall;
    case Machine::kDribbleToPoint:
      return kDribbleToPoint;
    case Machine::kReceive:
      return kReceive;
    case Machine::kGoalie:
      return kGoalie;
    case Machine::kBlock:
      return kBlock;
  }
  return kStop;
}

Skill first_skill(Machine m) {
  return machine_skills(m).front();
}

bool machine_has(Machine m, Skill s) {
  const std::span<const Skill> skills = machine_skills(m);
  return std::find(skills.begin(), skills.end(), s) != skills.end();
}

std::optional<Transition> skill_transition(Skill s, const SkillContext& ctx) {
  switch (s) {
    case Skill::kGotoBall:
      return goto_ball_transition(ctx);
    case Skill::kStealBall:
      return steal_ball_transition(ctx);
    case Skill::kDriveToGoal:
      return drive_to_goal_transition(ctx);
    case Skill::kBumpToGoal:
      return bump_to_goal_transition(ctx);
    case Skill::kKick:
      return kick_transition(ctx);
    case Skill::kSpinAtBall:
      return spin_at_ball_transition(ctx);
    case Skill::kPosition:
      return position_transition(ctx);
    case Skill::kPullOffWall:
      return pull_off_wall_transition(ctx);
    case Skill::kDribbleToPosition:
      return dribble_to_position_transition(ctx);
    case Skill::kReceiveBall:
      return receive_ball_transition(ctx);
    case Skill::kBlock:
      return block_transition(ctx);
    case Skill::kStop:
      return stop_transition(ctx);
    case Skill::kVelocity:
      return velocity_transition(ctx);
  }
  return std::nullopt;
}

nav::RobotCommand skill_command(Skill s, const SkillContext& ctx) {
  switch (s) {
    case Skill::kGotoBall:
      return goto_ball_command(ctx);
    case Skill::kStealBall:
      return steal_ball_command(ctx);
    case Skill::kDriveToGoal:
      return drive_to_goal_command(ctx);
    case Skill::kBumpToGoal:
      return bump_to_goal_command(ctx);
    case Skill::kKick:
      return kick_command(ctx);
    case Skill::kSpinAtBall:
      return spin_at_ball_command(ctx);
    case Skill::kPosition:
      return position_command(ctx);
    case Skill::kPullOffWall:
      return pull_off_wall_command(ctx);
    case Skill::kDribbleToPosition:
      return dribble_to_position_command(ctx);
    case Skill::kReceiveBall:
      return receive_ball_command(ctx);
    case Skill::kBlock:
      return block_command(ctx);
    case Skill::kStop:
      return stop_command(ctx);
    case Skill::kVelocity:
      return velocity_command(ctx);
  }
  return stop_command(ctx);
}

SkillMachine::SkillMachine(const SkillConfig& config, const LoopDetectorConfig& loops)
    : config_(config), loops_(loops) {}

void SkillMachine::enter(Skill s, std::optional<Skill> from, Cause cause,
                         const world::Belief& belief, const world::OwnRobot& robot,
                         const BallSensors& sensors) {
  skill_ = s;
  entry_ = SkillEntry{
      belief.time, from, cause, sensors.ball_m, robot.pos_m, robot.theta_rad, sensors.aim_target_m};
}

void SkillMachine::record(Skill from, Cause cause, Skill to, sim::wire::Time time) {
  stats_.add(from, cause, to);
  loops_.on_transition(from, to, frame_, time);
  frame_transitions_.push_back({from, cause, to, time});
}

// The team cannot see the kicker fire; a ball that was on the front when a kick was commanded
// and now leaves it fast along the heading was kicked (the kicker then needs its recharge).
bool SkillMachine::saw_kick(const world::OwnRobot& robot, const BallSensors& now) const {
  if (last_command_.kick_speed_mps <= 0.0 || !sensors_ || !sensors_->ball_on_front) return false;
  if (now.ball_on_front || !now.ball_valid) return false;
  return now.ball_vel_mps.dot(unit_vector(robot.theta_rad)) >= config_.kick_seen_speed_mps;
}

nav::RobotCommand SkillMachine::execute(const SkillRequest& request, const world::Belief& belief,
                                        int robot_id) {
  frame_transitions_.clear();
  const world::OwnRobot* robot = belief.robot(robot_id);
  if (robot == nullptr) {
    ++diagnostics_.robot_missing;
    last_command_ = nav::RobotCommand{};
    return last_command_;
  }
  ++diagnostics_.frames;
  ++frame_;

  // Sensory processing, once for the frame (section 4.2).
  BallSensors sensors = compute_ball_sensors(belief, *robot, request.machine, request.params,
                                             config_, sensors_ ? &*sensors_ : nullptr, last_kick_);
  if (saw_kick(*robot, sensors)) {
    last_kick_ = belief.time;
    sensors.kicker_ready = false;
    sensors.can_kick = false;
  }

  // Table 1: a new machine (or a new tactic) starts at its first skill.
  const Skill first = first_skill(request.machine);
  if (!machine_) {
    enter(first, std::nullopt, Cause::kCommand, belief, *robot, sensors);
  } else if (*machine_ != request.machine || restart_pending_) {
    const Skill from = skill_;
    record(from, Cause::kCommand, first, belief.time);
    enter(first, from, Cause::kCommand, belief, *robot, sensors);
  }
  machine_ = request.machine;
  restart_pending_ = false;

  // The skill's transitions, chained within the frame up to the bound.
  int chained = 0;
  for (;;) {
    const SkillContext ctx{belief,  *robot, request.machine,         request.params,
                           sensors, entry_, time_in_skill_s(belief), config_};
    const std::optional<Transition> t = skill_transition(skill_, ctx);
    if (!t || t->to == skill_) break;
    if (!machine_has(request.machine, t->to)) {
      ++diagnostics_.rejected_transitions;
      break;
    }
    if (chained >= config_.max_transitions_per_frame) {
      ++diagnostics_.chain_limit_hits;
      break;
    }
    const Skill from = skill_;
    record(from, t->cause, t->to, belief.time);
    enter(t->to, from, t->cause, belief, *robot, sensors);
    ++chained;
  }

  // Command generation by the skill the frame ended in.
  const SkillContext ctx{belief,  *robot, request.machine,         request.params,
                         sensors, entry_, time_in_skill_s(belief), config_};
  last_command_ = skill_command(skill_, ctx);
  sensors_ = sensors;
  return last_command_;
}

}  // namespace stp::skills
