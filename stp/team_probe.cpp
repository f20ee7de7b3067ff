// The harness's read-only window into a team; see team_probe.h.
#include "stp/team_probe.h"

namespace stp {

std::vector<RobotSkillStats> TeamProbe::skill_stats() const {
  std::vector<RobotSkillStats> out;
  for (const Team::RobotControl& robot : team_->controls_)
    out.push_back({robot.id, robot.machine.stats(), robot.machine.loops().reports()});
  return out;
}

}  // namespace stp
