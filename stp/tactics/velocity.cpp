// The velocity tactic; see velocity.h.
#include "stp/tactics/velocity.h"

namespace stp::tactics {

Velocity::Velocity(double vx_mps, double vy_mps, double omega_radps)
    : vx_mps_(vx_mps), vy_mps_(vy_mps), omega_radps_(omega_radps) {}

TacticOutput Velocity::run(const TacticContext& ctx) {
  TacticOutput out;
  out.request.machine = skills::Machine::kVelocity;
  out.request.params.vx_mps = vx_mps_;
  out.request.params.vy_mps = vy_mps_;
  out.request.params.omega_radps = omega_radps_;
  if (const world::OwnRobot* me = ctx.belief.robot(ctx.robot_id)) out.debug.target_m = me->pos_m;
  out.debug.note = "velocity";
  return out;
}

double Velocity::estimated_time_s(const TacticContext& ctx) const {
  return ctx.belief.robot(ctx.robot_id) ? 0.0 : kUnreachable_s;
}

TacticDeclaration Velocity::declaration() {
  return {.name = "velocity",
          .kinds = {ParamKind::kSpeed, ParamKind::kSpeed, ParamKind::kAngularSpeed},
          .required = 3,
          .defaults = {},
          .aliases = {},
          .make = [](const TacticArgs& a) -> std::unique_ptr<Tactic> {
            const auto vx = a.get<double>(0);
            const auto vy = a.get<double>(1);
            const auto omega = a.get<double>(2);
            if (!vx || !vy || !omega) return nullptr;
            return std::make_unique<Velocity>(*vx, *vy, *omega);
          }};
}

}  // namespace stp::tactics
