// The `defend_line <coordinate-1> <coordinate-2> <min-dist> <max-dist>` tactic (paper, Table 2,
// non-active; section 4.3, "Defensive Evaluations"): guard the segment c1-c2 (usually our goal
// line, Tables 7 and 8) from a defense line between min and max in front of it. Each frame:
//  - how far out: eval::defense_distance (max with the ball straight in front of the segment,
//    toward min as it goes to the side, never past the ball);
//  - where on that line: eval::defend_line, the product of the static-kick Gaussian (equal
//    time to block either end, open part only when other robots shadow some of it) and the
//    interception Gaussian of the ball's predicted crossing, so the defender slides from
//    guarding to intercepting as the ball comes faster;
//  - face the ball, keep the placement rules (position.h), through the Block machine.
// While the ball is out of play (a stop, a restart set up or waiting for its kick) it lies
// still, and the point is chosen once and kept while the ball stays where it was: with the
// ball on the centre spot the goalie shadows the middle of the goal, the two open sides are
// equal, and re-choosing as teammates walk to their places sent the defender from one side to
// the other, never placed when the referee judged the kickoff.
//
//        c1 +            o ball
//           |  \       /
//           |   x-----+    <- defense line at distance d in [min, max], target x on it
//           |  /       \ .
//        c2 +
#pragma once

#include <optional>
#include <string_view>

#include "stp/eval/defend_line.h"
#include "stp/tactics/position.h"
#include "stp/tactics/tactic.h"
#include "stp/tactics/tactic_declaration.h"
#include "stp/tactics/tactic_params.h"

namespace stp::tactics {

struct DefendLineConfig {
  // The robot's and the ball's radii are taken from the belief; the rest is the evaluation's.
  eval::LineDefenseConfig line;
  PlacementRules rules;
  double hold_ball_m = 0.05;  // the ball moved less than this: the held point stands
};

class DefendLine : public Tactic {
 public:
  // The play language's signature and the factory (tactic_declaration.h).
  static TacticDeclaration declaration();
  DefendLine(Coordinate c1, Coordinate c2, double min_m, double max_m,
             DefendLineConfig config = {});
  std::string_view name() const override { return "defend_line"; }
  bool active() const override { return false; }
  TacticOutput run(const TacticContext& ctx) override;
  double estimated_time_s(const TacticContext& ctx) const override;

 private:
  struct Choice {
    Vec2 target_m;   // legal
    Vec2 defense_m;  // the evaluation's point, before the placement rules
    double distance_m = 0.0;
    double intercept_weight = 0.0;
  };
  Choice choose(const world::Belief& belief, int robot_id) const;
  // The held point's choice, while the ball is out of play and has not moved.
  std::optional<Choice> held_choice(const world::Belief& belief) const;

  struct Held {
    Choice choice;
    Vec2 ball_m;
  };

  Coordinate c1_;
  Coordinate c2_;
  double min_m_;
  double max_m_;
  DefendLineConfig config_;
  std::optional<Held> held_;
};

}  // namespace stp::tactics
