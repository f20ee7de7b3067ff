// The steal tactic; see steal.h.
#include "stp/tactics/steal.h"

namespace stp::tactics {

Steal::Steal(std::optional<Coordinate> target, StealConfig config)
    : target_(target), config_(config) {}

Vec2 Steal::target(const world::Belief& belief) const {
  return target_ ? target_->resolve(belief) : belief.their_goal();
}

TacticOutput Steal::run(const TacticContext& ctx) {
  const world::Belief& b = ctx.belief;
  // MoveBall, so that GotoBall goes to StealBall when an opponent is on the ball.
  const CarryRequest carry{.machine = skills::Machine::kMoveBall,
                           .tactic = skills::TacticKind::kSteal,
                           .theta_rad = 0.0,
                           .to_is_aim = true,
                           .note = "steal"};
  Carry c = carry_ball(b, ctx.robot_id, target(b), carry, config_.handling);
  if (c.robot == nullptr) return c.output;

  bool opponent_on_ball = false;
  for (const world::Opponent& o : b.opponents) {
    if ((o.pos_m - b.ball.pos_m).norm() <= config_.opponent_clear_m) opponent_on_ball = true;
  }
  if (!opponent_on_ball && ball_at_robot(b, *c.robot, config_.handling)) {
    c.output.status = TacticStatus::kSucceeded;
    c.output.debug.note = "stolen";
  }
  return c.output;
}

double Steal::estimated_time_s(const TacticContext& ctx) const {
  return time_to_approach(ctx.belief, ctx.robot_id, target(ctx.belief), config_.handling);
}

TacticDeclaration Steal::declaration() {
  return {.name = "steal",
          .kinds = {ParamKind::kCoordinate},
          .required = 0,
          .defaults = {},
          .aliases = {},
          .make = [](const TacticArgs& a) -> std::unique_ptr<Tactic> {
            return std::make_unique<Steal>(a.get<Coordinate>(0));
          }};
}

}  // namespace stp::tactics
