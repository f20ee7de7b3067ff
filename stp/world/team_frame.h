// The team's own frame (DESIGN.md section 5): every team reasons as if it attacks +x with its
// own goal at x = -length/2, so plays written in the paper's coordinates (Tables 5, 7, 8) hold
// for either colour and either half. The frame is the world frame rotated by half a turn when
// the team defends +x; it flips at half time when the referee says so.
#pragma once

#include "sim/wire/angle.h"
#include "sim/wire/referee_command.h"
#include "sim/wire/team_colour.h"
#include "sim/wire/vec2.h"

namespace stp::world {

class TeamFrame {
 public:
  // `defends_negative_x`: the team's goal is at world x = -length/2.
  explicit TeamFrame(bool defends_negative_x) : flipped_(!defends_negative_x) {}
  // Yellow defends -x in the first half (DESIGN.md section 5).
  static TeamFrame first_half(sim::wire::TeamColour team) {
    return TeamFrame(team == sim::wire::TeamColour::kYellow);
  }

  bool defends_negative_x() const { return !flipped_; }
  sim::wire::Vec2 to_team(sim::wire::Vec2 world) const { return flipped_ ? -world : world; }
  sim::wire::Vec2 to_world(sim::wire::Vec2 team) const { return flipped_ ? -team : team; }
  double angle_to_team(double world_rad) const;
  double angle_to_world(double team_rad) const { return angle_to_team(team_rad); }
  // Follows the RefBox: the teams change ends at the second half ('2').
  void on_referee(sim::wire::RefereeCommand command);

 private:
  bool flipped_;
};

using sim::wire::wrap_angle;

}  // namespace stp::world
