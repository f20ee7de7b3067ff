// The `position_for_penalty` tactic (paper, Table 2, active): the kicker's setup for our
// penalty. The rules it keeps are the 2004 SSL rules as the referee implements them
// (sim/referee.h, "a defense-area foul"; RefereeConfig::penalty_clearance_m):
//  - the ball lies on their penalty mark (FieldGeometry::penalty_mark, 0.45 m from their goal
//    line); the kicker is our robot nearest the mark and may stand anywhere, so it stands
//    back_m behind the ball, facing the goal, without touching it;
//  - every other robot, of either team, stands at least 0.4 m behind the mark (farther from
//    the goal under attack than the mark, by the robot's centre); position.h's placement
//    rules keep our other robots there, with a margin;
//  - their goalie stays in its defense area, on its goal line, until the kick;
//  - all robots stand still (slower than 0.1 m/s) for the referee to give the ready signal
//    (' '), at the latest 3 s after the penalty command;
//  - after ' ' the kicker may kick, once (it may not touch the ball again before another robot
//    has), within 10 s, or the referee forces play on ('s').
// While the stop before the penalty lasts (the penalty known to come: world::GameState::
// prepares) the kicker already waits on its line, outside the 500 mm stop circle, so that it
// only has to step in when the penalty is called. The ball is where tracking sees it (the
// referee places it on the mark), the mark itself before the ball is seen. The aim is eval::aim
// from the ball through the goal mouth past their goalie (with hysteresis), so the kicker
// already faces the open side. Succeeded when in its pose once the penalty is ready to take
// (' '), or once the game runs: the play steps on to its kick (r_our_penalty: shoot), which the
// kicker then takes at once.
#pragma once

#include <optional>
#include <string_view>

#include "stp/tactics/position_for_kick.h"
#include "stp/tactics/tactic.h"
#include "stp/tactics/tactic_declaration.h"

namespace stp::tactics {

class PositionForPenalty : public Tactic {
 public:
  // The play language's signature and the factory (tactic_declaration.h).
  static TacticDeclaration declaration();
  explicit PositionForPenalty(KickSetupConfig config = {});
  std::string_view name() const override { return "position_for_penalty"; }
  bool active() const override { return true; }
  TacticOutput run(const TacticContext& ctx) override;
  double estimated_time_s(const TacticContext& ctx) const override;

 private:
  Vec2 ball(const world::Belief& belief) const;

  KickSetupConfig config_;
  std::optional<Vec2> last_aim_;
  SetupAim setup_aim_;
};

}  // namespace stp::tactics
