// The `defend_lane <coordinate-1> <coordinate-2>` tactic (paper, Table 2, non-active; section
// 4.3, "defending along a given line"): stay on the lane c1-c2 (Table 5: `defend_lane
// {B 0 -200} {B 1175 -200}`, a lane beside the ball) and block the ball through it:
// eval::defend_lane blends the lane's point nearest the ball with the ball's predicted crossing
// of the lane. Obstacles are the other robots (other_robots, position.h). Faces the
// ball, keeps the placement rules (position.h), through the Block machine.
#pragma once

#include <string_view>

#include "stp/eval/defend_lane.h"
#include "stp/tactics/position.h"
#include "stp/tactics/tactic.h"
#include "stp/tactics/tactic_declaration.h"
#include "stp/tactics/tactic_params.h"

namespace stp::tactics {

struct DefendLaneConfig {
  eval::LaneDefenseConfig lane;
  PlacementRules rules;
};

class DefendLane : public Tactic {
 public:
  // The play language's signature and the factory (tactic_declaration.h).
  static TacticDeclaration declaration();
  DefendLane(Coordinate c1, Coordinate c2, DefendLaneConfig config = {});
  std::string_view name() const override { return "defend_lane"; }
  bool active() const override { return false; }
  TacticOutput run(const TacticContext& ctx) override;
  double estimated_time_s(const TacticContext& ctx) const override;

 private:
  Vec2 choose(const world::Belief& belief, int robot_id) const;

  Coordinate c1_;
  Coordinate c2_;
  DefendLaneConfig config_;
};

}  // namespace stp::tactics
