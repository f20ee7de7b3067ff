// Where the robots stand when a match begins: each team in its own half (yellow defends -x in the
// first half, DESIGN.md section 5), its goalie on its goal line and the others spread over two
// lines in front of it, clear of the centre circle, so the first kickoff can be taken at once
// (the 2004 rules ask only that robots be in their own half, defenders outside the circle). The
// teams move from there by themselves: these are just sensible, legal spots to put them down.
#pragma once

#include <vector>

#include "arena/run/scenario.h"
#include "sim/world.h"

namespace arena {

// Both teams, yellow first, ids in order. The slots are fractions of the half length and width,
// so any field the config allows gets a legal formation.
std::vector<RobotStart> kickoff_formation(const sim::WorldConfig& config);

}  // namespace arena
