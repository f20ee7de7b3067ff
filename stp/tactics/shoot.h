// The `shoot (Aim | Noaim | Deflect <role>)` tactic (paper, Table 2, active), the algorithm of
// Table 3: kick at their goal, or at a teammate for a one-shot deflection on goal, or, when no
// kick is good enough, dribble to where one will be.
//
//   bestscore <- 0
//   (score, target) <- aim at goal (eval::aim from the ball through their goal mouth past every
//                      robot but the shooter, discs grown by the ball's radius)
//   if it was kicking at goal: score += HYSTERESIS
//   MoveBall(target, KICK_IF_WE_CAN); bestscore <- score
//   for each teammate j (Aim: every one but the shooter and the goalie; Deflect: the role's):
//     if eval::deflection(j) > THRESHOLD:
//       (score, target) <- its score and aim point on j; +HYSTERESIS if it was kicking at j
//       if score > bestscore: MoveBall(target, KICK_IF_WE_CAN); bestscore <- score
//   if no target or bestscore < THRESHOLD:
//     MoveBall(eval::dribble_target around the ball, NO_KICK)
//
// Noaim kicks straight at the goal's centre without evaluating anything. Scores are
// probabilities that the kick stays in its open interval (eval::aim's score; a deflection's is
// the product of its pass, its shot and its turn, eval/deflection.h), so one THRESHOLD serves
// both. The previous choice is the tactic's state (section 4.1: "each tactic may store any
// local state information it requires"); each evaluation also gets its previous target for its
// own hysteresis. The Kick skill's tolerance is the chosen interval's half-width less a margin.
// Succeeded once the ball has left the robot fast toward the chosen target (KickWatch).
// While the laws keep robots off the ball it waits behind the ball outside the 500 mm circle.
// Failed when an opponent takes the ball (possession_loss.h).
#pragma once

#include <optional>
#include <string_view>

#include "stp/eval/aim.h"
#include "stp/eval/deflection.h"
#include "stp/eval/dribble_target.h"
#include "stp/tactics/ball_handling.h"
#include "stp/tactics/pass.h"
#include "stp/tactics/possession_loss.h"
#include "stp/tactics/tactic.h"
#include "stp/tactics/tactic_declaration.h"
#include "stp/tactics/tactic_params.h"

namespace stp::tactics {

enum class ShootMode { kAim, kNoAim, kDeflect };

struct ShootConfig {
  // Table 3's THRESHOLD: the least score worth a kick. 0.5 is an open interval of about
  // 0.04 rad under the aim's 0.03 rad kick spread (4 cm at 1 m).
  double threshold = 0.5;
  // Table 3's HYSTERESIS, added to the score of last frame's choice.
  double hysteresis = 0.1;
  // findBestDribbleTarget searches a disc this big around the ball.
  double dribble_radius_m = 0.5;
  // A deflection wants a fast pass (the teammate redirects it; it does not stop it).
  double deflect_arrival_mps = 2.5;
  BallHandlingConfig handling;
  BallModel ball;
  eval::AimConfig aim;
  eval::DeflectionConfig deflection;
  eval::DribbleTargetConfig dribble;
  KickWatchConfig kick_watch;
  bool operator==(const ShootConfig&) const = default;
};

class Shoot : public Tactic {
 public:
  // The play language's signature and the factory (tactic_declaration.h).
  static TacticDeclaration declaration();
  Shoot(ShootMode mode, std::optional<RoleRef> deflect_to, ShootConfig config = {});
  std::string_view name() const override { return "shoot"; }
  bool active() const override { return true; }
  TacticOutput run(const TacticContext& ctx) override;
  double estimated_time_s(const TacticContext& ctx) const override;

  // Last frame's decision, for hysteresis (and tests).
  struct Choice {
    enum class Kind { kGoal, kTeammate, kDribble };
    Kind kind = Kind::kGoal;
    int teammate_id = -1;  // kTeammate
    Vec2 target_m;         // the aim point (or the dribble target)
    double tolerance_rad = 0.0;
    double score = 0.0;  // with hysteresis
  };
  const std::optional<Choice>& last_choice() const { return last_; }

 private:
  // run() without the possession-loss failure (possession_loss.h).
  TacticOutput decide(const TacticContext& ctx);
  ShootMode mode_;
  std::optional<RoleRef> deflect_to_;
  ShootConfig config_;
  std::optional<Choice> last_;
  std::optional<Choice> last_kick_;  // the last kick choice, for the kick watch
  KickWatch watch_;
  PossessionLoss loss_;
};

}  // namespace stp::tactics
