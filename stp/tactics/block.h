// The `block <min-dist> <max-dist> <side-pref>` tactic (paper, Table 2, non-active; Tables 7
// and 8: `block 320 900 -1`): a defender in front of our goal, beside the goalie, on the
// ball's line to the goal. As CMDragons' block: the line defense of our goal mouth
// (eval::defense_distance and eval::defend_line, section 4.3) at a distance in [min, max] from
// the goal line, shifted along the defense line by about a robot radius to the side_pref side
// (-1: -y, +1: +y, 0: none), so that it and the goalie behind it cover the goal side by side
// instead of standing on the same shot line and colliding. Only opponents shadow the goal for
// it: the goalie moves with this defender's shadow, and guarding only what the goalie leaves
// open would make the two chase each other; the side offset already splits the work.
//
//     goal |  G          o ball
//          |    B
//          |              (B beside the shot line G..ball, on side_pref's side)
#pragma once

#include <string_view>

#include "stp/eval/defend_line.h"
#include "stp/tactics/position.h"
#include "stp/tactics/tactic.h"
#include "stp/tactics/tactic_declaration.h"

namespace stp::tactics {

struct BlockConfig {
  eval::LineDefenseConfig line;  // radii from the belief
  // The sideways shift toward side_pref, as a multiple of the robot's radius.
  double side_offset_radii = 1.0;
  PlacementRules rules;
};

class Block : public Tactic {
 public:
  // The play language's signature and the factory (tactic_declaration.h).
  static TacticDeclaration declaration();
  Block(double min_m, double max_m, int side_pref, BlockConfig config = {});
  std::string_view name() const override { return "block"; }
  bool active() const override { return false; }
  TacticOutput run(const TacticContext& ctx) override;
  double estimated_time_s(const TacticContext& ctx) const override;

 private:
  struct Choice {
    Vec2 target_m;   // legal
    Vec2 on_line_m;  // the line defense's point, before the side shift and the rules
    double distance_m = 0.0;
  };
  Choice choose(const world::Belief& belief) const;

  double min_m_;
  double max_m_;
  int side_pref_;
  BlockConfig config_;
};

}  // namespace stp::tactics
