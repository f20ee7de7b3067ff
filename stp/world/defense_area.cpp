// The defense area with a margin; see defense_area.h.
#include "stp/world/defense_area.h"

#include <cmath>

namespace stp::world {

bool in_defense_area(const sim::wire::FieldGeometry& field, sim::wire::Vec2 p, int sign,
                     double margin_m) {
  const double depth = field.half_length() - sign * p.x;  // in front of the goal line
  return depth >= -field.goal_depth_m && depth <= field.defense_area_depth_m + margin_m &&
         std::abs(p.y) <= field.defense_area_width_m / 2 + margin_m;
}

}  // namespace stp::world
