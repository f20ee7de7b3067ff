// The `active_def [(coordinate)]` tactic (paper, Table 2, active): the defender that goes for
// the ball, to get it out of our half. The MoveBall machine with TacticKind::kClear (GotoBall may
// steal it from an attacker first, Table 11's CanSteal) and KickMode::kKickIfWeCan: it kicks
// when the shot toward the target is lined up, and otherwise pushes the ball that way. The target
// is the coordinate when the play gives one, else the clearing aim of clear.h (the widest open
// way to their goal line). The Kick skill's tolerance is the open interval's half-width (less a
// margin), or coordinate_tolerance_rad toward a coordinate. Succeeded once the ball leaves the
// robot fast toward the target. Waits off the ball during stoppages.
#pragma once

#include <optional>
#include <string_view>

#include "stp/tactics/ball_handling.h"
#include "stp/tactics/clear.h"
#include "stp/tactics/tactic.h"
#include "stp/tactics/tactic_params.h"

namespace stp::tactics {

struct ActiveDefConfig {
  // Kick toward a coordinate when aimed within this (about 17 degrees: getting the ball away
  // matters more than where exactly it goes).
  double coordinate_tolerance_rad = 0.3;
  ClearConfig clear;  // the default target, the handling numbers and the kick watch
  bool operator==(const ActiveDefConfig&) const = default;
};

class ActiveDef : public Tactic {
 public:
  explicit ActiveDef(std::optional<Coordinate> target, ActiveDefConfig config = {});
  std::string_view name() const override { return "active_def"; }
  bool active() const override { return true; }
  TacticOutput run(const TacticContext& ctx) override;
  double estimated_time_s(const TacticContext& ctx) const override;

 private:
  std::optional<Coordinate> target_;
  ActiveDefConfig config_;
  std::optional<Vec2> last_aim_;  // the clearing aim's hysteresis (no coordinate given)
  KickWatch watch_;
};

}  // namespace stp::tactics
