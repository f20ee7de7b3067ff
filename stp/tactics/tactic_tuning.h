// The tunables of the tactics that a team config may set (paper, section 6.1: "use of
// configuration files to specify parameters for tactics and skills"): one config per tuned
// tactic, handed to its factory by make_tactic (tactic_registry.h). A tactic not listed here is
// built with its own defaults. Defaults are each tactic's own, so a default TacticTuning builds
// exactly the tactics a plain make_tactic(spec) does.
#pragma once

#include "stp/tactics/goalie.h"
#include "stp/tactics/shoot.h"

namespace stp::tactics {

struct TacticTuning {
  GoalieConfig goalie;
  ShootConfig shoot;
};

}  // namespace stp::tactics
