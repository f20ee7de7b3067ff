// What one skill reads and what it returns (paper, section 4.2: "Each skill consists of three
// components: sensory processing, command generation, and transitions"). A skill is two free
// functions over a SkillContext: its transitions (the next skill and why, or none: "If no
// skill is found, it transitions to itself", Table 4) and its command generation. The context
// holds the belief, the robot, the running machine and the tactic's parameters (the skill's
// transitions condition on both, Table 4), the frame's shared sensors (ball_sensors.h), the
// time the skill has been running and what the world looked like when it began.
#pragma once

#include <optional>

#include "sim/wire/time.h"
#include "sim/wire/vec2.h"
#include "stp/nav/robot_command.h"
#include "stp/skills/ball_sensors.h"
#include "stp/skills/cause.h"
#include "stp/skills/skill.h"
#include "stp/skills/skill_config.h"
#include "stp/skills/skill_request.h"
#include "stp/world/belief.h"

namespace stp::skills {

// A skill's request to hand over to another skill of the running machine.
struct Transition {
  Skill to = Skill::kStop;
  Cause cause = Cause::kCommand;
  bool operator==(const Transition&) const = default;
};

// The moment a skill began, kept by the machine while the skill runs.
struct SkillEntry {
  sim::wire::Time since;
  std::optional<Skill> from;      // the skill before it, if any
  Cause cause = Cause::kCommand;  // why it began
  Vec2 ball_m;                    // the ball then (SpinAtBall: has it moved?)
  Vec2 robot_m;
  double robot_theta_rad = 0.0;
  std::optional<Vec2> aim_target_m;  // where the ball was to go then
  bool operator==(const SkillEntry&) const = default;
};

struct SkillContext {
  const world::Belief& belief;
  const world::OwnRobot& robot;
  Machine machine;
  const SkillParams& params;
  const BallSensors& sensors;
  const SkillEntry& entry;
  double time_in_skill_s = 0.0;
  const SkillConfig& config;
};

// A command with the tactic's navigation settings (SkillParams) copied in; skills start from it.
nav::RobotCommand base_command(const SkillContext& ctx);
// Lowers the command's speed cap to `cap_mps` (a zero cap means "the robot's limit").
void cap_speed(nav::RobotCommand& command, double cap_mps);
// The same for the turn rate.
void cap_omega(nav::RobotCommand& command, double cap_radps);
// The target hold of a placing skill's command (nav::RobotCommand::hold_target_m): the configured
// hold while the game is stopped or a restart is being set up, 0 while the ball is in play or
// may be kicked.
double placement_hold_m(const SkillContext& ctx);
// The robot's centre when its front touches a ball at the ball's centre: front + ball radius.
double touch_distance(const SkillContext& ctx);
// The ball has been pinned at the robot (ball_sensors.h) for as long as this skill has pushed
// it, at least pinned_s: spin it free (SpinAtBall). The cause names a wall (Table 11's
// SpinOffWall) or an opponent (a scrum, BallPinned). Not in a corner (a ball at two walls),
// where a spin only sweeps the ball into the other wall.
std::optional<Transition> spin_if_pinned(const SkillContext& ctx);
// The heading the ball should leave along: toward the aim target, else `fallback_rad`.
double aim_heading(const SkillContext& ctx, double fallback_rad);

}  // namespace stp::skills
