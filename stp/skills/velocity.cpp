// Velocity; see velocity.h.
#include "stp/skills/velocity.h"

namespace stp::skills {

std::optional<Transition> velocity_transition(const SkillContext&) {
  return std::nullopt;
}

nav::RobotCommand velocity_command(const SkillContext& ctx) {
  nav::RobotCommand c = base_command(ctx);
  c.mode = nav::CommandMode::kVelocity;
  c.vx_mps = ctx.params.vx_mps;
  c.vy_mps = ctx.params.vy_mps;
  c.omega_radps = ctx.params.omega_radps;
  return c;
}

}  // namespace stp::skills
