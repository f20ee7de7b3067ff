// The `receive_deflection` tactic (paper, Table 2, active; section 6.1 and Fig. 5: the one-shot
// deflection on goal): receive_pass, with the Receive machine told where the ball goes next
// (params.deflect_to_m), so that ReceiveBall redirects the pass into their goal with one touch
// instead of stopping it. The point is eval::aim from where the robot meets the ball through
// their goal mouth past every other robot (with the aim's hysteresis); the goal's centre when
// nothing is open. Before the pass the robot faces half-way between the ball and that point,
// ready for the turn.
// Succeeded when the ball is at the robot (as receive_pass), or when it leaves the robot fast
// toward their goal (the deflection itself, which may pass between two frames); failed as
// receive_pass when the ball has passed it.
// Failed when an opponent takes the ball (possession_loss.h).
#pragma once

#include <optional>
#include <string_view>

#include "stp/eval/aim.h"
#include "stp/tactics/ball_handling.h"
#include "stp/tactics/possession_loss.h"
#include "stp/tactics/receive_pass.h"
#include "stp/tactics/tactic.h"
#include "stp/tactics/tactic_declaration.h"

namespace stp::tactics {

struct ReceiveDeflectionConfig {
  ReceiveConfig receive;
  eval::AimConfig aim;
  KickWatchConfig kick_watch;
  bool operator==(const ReceiveDeflectionConfig&) const = default;
};

class ReceiveDeflection : public Tactic {
 public:
  // The play language's signature and the factory (tactic_declaration.h).
  static TacticDeclaration declaration();
  explicit ReceiveDeflection(ReceiveDeflectionConfig config = {});
  std::string_view name() const override { return "receive_deflection"; }
  bool active() const override { return true; }
  TacticOutput run(const TacticContext& ctx) override;
  double estimated_time_s(const TacticContext& ctx) const override;

 private:
  // run() without the possession-loss failure (possession_loss.h).
  TacticOutput decide(const TacticContext& ctx);
  ReceiveDeflectionConfig config_;
  ReceivePass receive_;
  std::optional<Vec2> last_aim_;
  KickWatch watch_;
  PossessionLoss loss_;
};

}  // namespace stp::tactics
