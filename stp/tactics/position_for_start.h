// The `position_for_start <coordinate> <theta>` tactic (paper, Table 2, active): the setup of a
// kickoff or restart taker: go to the coordinate and face theta, going around the ball without
// touching it (avoid_ball). The 500 mm circle is kept only when the game says so (a stop, their
// restart; position.h's rules, which also keep the robot in our half at a kickoff and out of the
// defense areas); at our own restart the robot may stand as near the ball as the play asks.
// Succeeded when it is in its pose and the restart is ours to take (ball_handling.h's
// restart_ready), or once the game runs: the play then steps on to the kick.
#pragma once

#include <string_view>

#include "stp/tactics/ball_handling.h"
#include "stp/tactics/tactic.h"
#include "stp/tactics/tactic_declaration.h"
#include "stp/tactics/tactic_params.h"

namespace stp::tactics {

struct PositionForStartConfig {
  double arrived_m = 0.06;
  double arrived_rad = 0.15;
  PlacementRules placement;
  bool operator==(const PositionForStartConfig&) const = default;
};

class PositionForStart : public Tactic {
 public:
  // The play language's signature and the factory (tactic_declaration.h).
  static TacticDeclaration declaration();
  PositionForStart(Coordinate c, double theta_rad, PositionForStartConfig config = {});
  std::string_view name() const override { return "position_for_start"; }
  bool active() const override { return true; }
  TacticOutput run(const TacticContext& ctx) override;
  double estimated_time_s(const TacticContext& ctx) const override;

 private:
  KickerPose pose(const world::Belief& belief) const;

  Coordinate c_;
  double theta_rad_;
  PositionForStartConfig config_;
};

}  // namespace stp::tactics
