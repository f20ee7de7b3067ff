// The `position_for_kick` tactic (paper, Table 2, active): the kicker's setup for our restart
// (free kick, kickoff): stand back_m behind the ball on the line from the aim through the ball,
// facing the aim, without touching the ball. The aim is eval::aim from the ball through their
// goal mouth past every other robot (with its hysteresis), the goal's centre when it is shut.
// When that line is shut to a one-touch kick (the ball at a wall or in a corner, a defense area
// or a robot behind it: ball_handling.h's restart_kick), the aim turns to the open direction
// whose course (a bank off the wall included) is nearest, so the pose is always reachable and
// the kick can follow from it. The Position machine with avoid_ball. While the 500 mm rule is in
// force (a stop, their restart) the pose is moved out of the circle (position.h's rules). Succeeded
// when the robot is in its pose and the restart is ours to take (ball_handling.h's restart_ready),
// or once the game runs: the play steps on to the kick.
// While the restart is set up (the stop, a kickoff or penalty called and not yet ready) the first
// aim is kept (SetupAim): re-aiming each frame chases the goalie, who moves to cover the aim, so
// the kicker would never be still when the referee judges the placement. The kick aims afresh.
#pragma once

#include <optional>
#include <string_view>

#include "stp/eval/aim.h"
#include "stp/tactics/ball_handling.h"
#include "stp/tactics/tactic.h"
#include "stp/tactics/tactic_declaration.h"

namespace stp::tactics {

struct KickSetupConfig {
  double back_m = 0.15;  // robot centre to ball centre: 5 cm of air in front of the kicker
  double arrived_m = 0.06;
  double arrived_rad = 0.15;
  BallHandlingConfig handling;
  eval::AimConfig aim;
  bool operator==(const KickSetupConfig&) const = default;
};

// The aim kept through a restart's setup, for the ball it was chosen at.
class SetupAim {
 public:
  // The kept aim while the game is set up and the ball lies where it was chosen (within
  // moved_m), else `fresh`, which is then kept.
  Vec2 hold(const world::GameState& game, Vec2 ball_m, Vec2 fresh);
  std::optional<Vec2> kept() const { return aim_; }

 private:
  static constexpr double kMoved_m = 0.05;  // the referee's replacement of the ball is more
  std::optional<Vec2> aim_;
  Vec2 ball_m_;
};

class PositionForKick : public Tactic {
 public:
  // The play language's signature and the factory (tactic_declaration.h).
  static TacticDeclaration declaration();
  explicit PositionForKick(KickSetupConfig config = {});
  std::string_view name() const override { return "position_for_kick"; }
  bool active() const override { return true; }
  TacticOutput run(const TacticContext& ctx) override;
  double estimated_time_s(const TacticContext& ctx) const override;

 private:
  KickSetupConfig config_;
  std::optional<Vec2> last_aim_;
  SetupAim setup_aim_;
};

// The shared run of the kicker setups (position_for_kick, position_for_penalty): the pose behind
// `ball` facing `aim`, its request, and the success rule.
TacticOutput run_kick_setup(const TacticContext& ctx, Vec2 ball, Vec2 aim,
                            const KickSetupConfig& config, const char* note);

}  // namespace stp::tactics
