// Stop; see stop.h.
#include "stp/skills/stop.h"

namespace stp::skills {

std::optional<Transition> stop_transition(const SkillContext&) {
  return std::nullopt;
}

nav::RobotCommand stop_command(const SkillContext& ctx) {
  nav::RobotCommand c = base_command(ctx);
  c.mode = nav::CommandMode::kStop;
  return c;
}

}  // namespace stp::skills
