// The team's own frame; see team_frame.h.
#include "stp/world/team_frame.h"

#include <cmath>
#include <numbers>

namespace stp::world {

double TeamFrame::angle_to_team(double world_rad) const {
  return wrap_angle(flipped_ ? world_rad + std::numbers::pi : world_rad);
}

void TeamFrame::on_referee(sim::wire::RefereeCommand command) {
  if (command == sim::wire::RefereeCommand::kSecondHalf) flipped_ = !flipped_;
}

}  // namespace stp::world
