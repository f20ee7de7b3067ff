// The `clear` tactic (paper, Table 2, active): get the ball away, far up the field, now. The
// MoveBall machine with KickMode::kKickAnywhere (the Kick skill fires as soon as the ball is on
// the front and roughly toward the target) and TacticKind::kClear, at full kick speed. The
// target is the widest open way to the far end: eval::aim from the ball through a segment along
// their goal line, wall to wall less line_margin_m, past every other robot; their goal's centre
// when nothing is open. Succeeded once the ball leaves the robot fast with its velocity within
// success_tolerance_rad of that target. Waits off the ball during stoppages.
#pragma once

#include <optional>
#include <string_view>

#include "stp/eval/aim.h"
#include "stp/eval/shapes.h"
#include "stp/tactics/ball_handling.h"
#include "stp/tactics/tactic.h"
#include "stp/tactics/tactic_declaration.h"

namespace stp::tactics {

struct ClearConfig {
  double line_margin_m = 0.1;          // the far segment stops this short of the side walls
  double success_tolerance_rad = 1.0;  // a clear is any fast ball roughly up the field
  BallHandlingConfig handling;
  eval::AimConfig aim;
  KickWatchConfig kick_watch;
  bool operator==(const ClearConfig&) const = default;
};

// The segment a clear aims through: their goal line, from the -y side to the +y side.
eval::Segment clear_line(const world::Belief& belief, const ClearConfig& config);

// The clearing aim of robot `robot_id` (its own disc is no obstacle); nullopt when every way to
// the far line is shut.
std::optional<eval::AimResult> clear_aim(const world::Belief& belief, int robot_id,
                                         const ClearConfig& config,
                                         std::optional<Vec2> previous_target_m);

class Clear : public Tactic {
 public:
  // The play language's signature and the factory (tactic_declaration.h).
  static TacticDeclaration declaration();
  explicit Clear(ClearConfig config = {});
  std::string_view name() const override { return "clear"; }
  bool active() const override { return true; }
  TacticOutput run(const TacticContext& ctx) override;
  double estimated_time_s(const TacticContext& ctx) const override;

 private:
  ClearConfig config_;
  std::optional<Vec2> last_aim_;
  KickWatch watch_;
};

}  // namespace stp::tactics
