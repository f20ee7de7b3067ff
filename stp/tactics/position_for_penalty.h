// The `position_for_penalty` tactic (paper, Table 2, active): the kicker's setup for our
// penalty: behind the ball on their penalty mark, facing their goal, without touching the ball
// (position_for_kick's pose, position_for_kick.h). The ball is where tracking sees it (the
// referee places it on the mark), the mark itself before the ball is seen. The aim is eval::aim
// from the ball through the goal mouth past their goalie (with hysteresis), so the kicker already
// faces the open side. Succeeded when in its pose once the penalty is ready to take (' '), or
// once the game runs.
#pragma once

#include <optional>
#include <string_view>

#include "stp/tactics/position_for_kick.h"
#include "stp/tactics/tactic.h"

namespace stp::tactics {

class PositionForPenalty : public Tactic {
 public:
  explicit PositionForPenalty(KickSetupConfig config = {});
  std::string_view name() const override { return "position_for_penalty"; }
  bool active() const override { return true; }
  TacticOutput run(const TacticContext& ctx) override;
  double estimated_time_s(const TacticContext& ctx) const override;

 private:
  Vec2 ball(const world::Belief& belief) const;

  KickSetupConfig config_;
  std::optional<Vec2> last_aim_;
};

}  // namespace stp::tactics
