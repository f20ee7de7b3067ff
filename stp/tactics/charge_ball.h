// The `charge_ball` tactic (paper, Table 2, active): drive straight through the ball toward
// their goal at full speed, kicking if the kick is lined up: no aim evaluation, no dribbling,
// for the scramble in front of their goal where speed beats precision. The MoveBall machine with
// TacticKind::kCharge (the skills drive through the ball instead of settling it) and
// KickMode::kKickIfWeCan at their goal's centre, with the whole mouth (seen from the ball, less
// the margin) as the Kick skill's tolerance. Succeeded once the ball leaves the robot fast
// toward the goal. Waits off the ball during stoppages.
#pragma once

#include <string_view>

#include "stp/tactics/ball_handling.h"
#include "stp/tactics/tactic.h"
#include "stp/tactics/tactic_declaration.h"

namespace stp::tactics {

struct ChargeBallConfig {
  BallHandlingConfig handling;
  KickWatchConfig kick_watch;
  bool operator==(const ChargeBallConfig&) const = default;
};

class ChargeBall : public Tactic {
 public:
  // The play language's signature and the factory (tactic_declaration.h).
  static TacticDeclaration declaration();
  explicit ChargeBall(ChargeBallConfig config = {});
  std::string_view name() const override { return "charge_ball"; }
  bool active() const override { return true; }
  TacticOutput run(const TacticContext& ctx) override;
  double estimated_time_s(const TacticContext& ctx) const override;

 private:
  ChargeBallConfig config_;
  KickWatch watch_;
};

}  // namespace stp::tactics
