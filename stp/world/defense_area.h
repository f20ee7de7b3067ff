// The defense area with a margin (SSL 2004 rules; paper, section 2.1): which points the rules'
// keep-out zone in front of a goal covers once it is grown by a clearance. A fact about the
// field that skills, navigation and tactics all ask, so it sits with the belief they share.
// Team frame, SI units.
#pragma once

#include "sim/wire/field_geometry.h"
#include "sim/wire/vec2.h"

namespace stp::world {

// Inside the defense area in front of the goal at x = sign * length/2, grown by `margin_m` on its
// field sides (and including the goal behind it).
bool in_defense_area(const sim::wire::FieldGeometry& field, sim::wire::Vec2 p, int sign,
                     double margin_m);

}  // namespace stp::world
