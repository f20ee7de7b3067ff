// The `goalie` tactic (paper, Table 2, non-active; Table 1: the goalie is not one of a play's
// four roles and runs this always). Two modes, both through the Goalie machine:
//  - block: the line defense of our goal mouth (eval::defend_line, section 4.3) on a line
//    `distance_m` in front of the goal line, so a still ball is met where blocking either post
//    takes equal time and a ball kicked fast at the goal pulls the goalie onto its predicted
//    crossing (the interception Gaussian takes over, no mode switch). The target is clamped to
//    the goal mouth's span and to the defense area. Teammates are not obstacles for it: the
//    goalie guards the whole mouth, and the defenders place themselves around it (block.h).
//    Request: target_m the point to hold, face_ball, kick kNoKick.
//  - clear: the ball lies (slower than clear_enter_mps) in our defense area while the game
//    runs: nobody else may touch it there, so the goalie kicks it out. The Goalie machine
//    decides this itself (stp/skills/block.h: Block -> GotoBall -> Kick, with the same
//    thresholds by default as here) and aims along goal->ball; the tactic marks the mode with
//    kick kKickAnywhere and still sends the block point as target_m, since target_m is what
//    the machine's Block skill holds (skill_request.h: "Block: the point to hold"), and an aim
//    point there would walk the goalie up the field whenever the two disagree for a frame.
//    The tactic's own clearing aim, the widest open direction from the ball through the
//    halfway line (eval::aim past every other robot, with the aim's hysteresis), goes to the
//    overlay (debug aim_m) until SkillParams carries a clearing aim for the machine to read.
// Keeps the goalie's placement rules (position.h): the defense area is allowed, the stop
// distance applies except at their penalty, where the goalie stays on its line.
#pragma once

#include <optional>
#include <string_view>

#include "stp/eval/aim.h"
#include "stp/eval/defend_line.h"
#include "stp/tactics/position.h"
#include "stp/tactics/tactic.h"
#include "stp/tactics/tactic_declaration.h"

namespace stp::tactics {

struct GoalieConfig {
  // Robot centre in front of the goal line: the robot's radius and 2 cm, the nearest the
  // navigator's wall bounds let it stand (stp/nav/obstacles.h).
  double distance_m = 0.11;
  // As the Goalie machine's (stp/skills/skill_config.h): the ball is "stopped" in the area
  // below clear_enter_mps, and no longer once faster than clear_leave_mps or further out of
  // the area than clear_area_margin_m (hysteresis).
  double clear_enter_mps = 0.25;
  double clear_leave_mps = 0.6;
  // The area for entering the clear reaches this far beyond the line, as the machine's
  // goalie_clear_enter_margin_m: the field robots keep off a ball that near the area.
  double clear_enter_margin_m = 0.10;
  double clear_area_margin_m = 0.13;
  eval::LineDefenseConfig line;  // radii from the belief
  eval::AimConfig clear_aim;
  PlacementRules rules;
};

class Goalie : public Tactic {
 public:
  // The play language's signature and the factory (tactic_declaration.h).
  static TacticDeclaration declaration();
  explicit Goalie(GoalieConfig config = {});
  std::string_view name() const override { return "goalie"; }
  bool active() const override { return false; }
  TacticOutput run(const TacticContext& ctx) override;
  double estimated_time_s(const TacticContext& ctx) const override;

 private:
  bool wants_clear(const world::Belief& belief) const;
  Vec2 block_target(const world::Belief& belief) const;
  Vec2 clear_aim(const world::Belief& belief, int robot_id) const;

  GoalieConfig config_;
  bool clearing_ = false;
  std::optional<Vec2> last_clear_aim_m_;
};

}  // namespace stp::tactics
