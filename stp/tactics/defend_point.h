// The `defend_point <coordinate> <min-dist> <max-dist>` tactic (paper, Table 2, non-active;
// section 5.2.3: "The tactic will then position itself between the point and the ball, within
// the specified range"): eval::defend_point on the line from the guarded point to the ball, as
// far out as max allows while keeping a stand-off from the ball (a robot and a ball radius and
// a little room, so that it guards rather than runs into the ball). When the ball is nearer
// the point than min plus the stand-off there is no room in front; the defender then holds
// min on the same line (it cannot guard from behind the ball). Faces the ball, keeps the
// placement rules (position.h), through the Block machine.
//
//     point *-----------x-------- o ball
//               min <= r <= max   stand-off
#pragma once

#include <string_view>

#include "stp/tactics/position.h"
#include "stp/tactics/tactic.h"
#include "stp/tactics/tactic_declaration.h"
#include "stp/tactics/tactic_params.h"

namespace stp::tactics {

struct DefendPointConfig {
  // Beyond the robot's and the ball's radii, between the defender's edge and the ball.
  double ball_gap_m = 0.05;
  PlacementRules rules;
};

class DefendPoint : public Tactic {
 public:
  // The play language's signature and the factory (tactic_declaration.h).
  static TacticDeclaration declaration();
  DefendPoint(Coordinate c, double min_m, double max_m, DefendPointConfig config = {});
  std::string_view name() const override { return "defend_point"; }
  bool active() const override { return false; }
  TacticOutput run(const TacticContext& ctx) override;
  double estimated_time_s(const TacticContext& ctx) const override;

 private:
  struct Choice {
    Vec2 target_m;  // legal
    double radius_m = 0.0;
  };
  Choice choose(const world::Belief& belief) const;

  Coordinate c_;
  double min_m_;
  double max_m_;
  DefendPointConfig config_;
};

}  // namespace stp::tactics
