// The `steal [(coordinate)]` tactic (paper, Table 2, active; Fig. 8 (a)-(b) and Table 11: the
// StealBall skill): take the ball from an opponent who holds it and carry it toward the
// coordinate (their goal's centre by default). The MoveBall machine with TacticKind::kSteal, so
// that GotoBall goes to StealBall when an opponent is on the ball (Table 11's CanSteal), without
// a kick: the ball is carried, and the play's next tactic (usually shoot) decides the kick.
// Succeeded when the ball is at our robot (ball_handling.h) and no opponent is within
// opponent_clear_m of it: the ball has changed hands. Waits off the ball during stoppages.
#pragma once

#include <optional>
#include <string_view>

#include "stp/tactics/ball_handling.h"
#include "stp/tactics/tactic.h"
#include "stp/tactics/tactic_declaration.h"
#include "stp/tactics/tactic_params.h"

namespace stp::tactics {

struct StealConfig {
  // Opponent centre to ball centre: beyond this the opponent no longer has it (its front
  // touches the ball at 0.0965 m; 0.2 m leaves a ball's width of air and tracking noise).
  double opponent_clear_m = 0.2;
  BallHandlingConfig handling;
  bool operator==(const StealConfig&) const = default;
};

class Steal : public Tactic {
 public:
  // The play language's signature and the factory (tactic_declaration.h).
  static TacticDeclaration declaration();
  explicit Steal(std::optional<Coordinate> target, StealConfig config = {});
  std::string_view name() const override { return "steal"; }
  bool active() const override { return true; }
  TacticOutput run(const TacticContext& ctx) override;
  double estimated_time_s(const TacticContext& ctx) const override;

 private:
  Vec2 target(const world::Belief& belief) const;

  std::optional<Coordinate> target_;
  StealConfig config_;
};

}  // namespace stp::tactics
