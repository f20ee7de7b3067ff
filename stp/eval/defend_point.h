// Point defense (paper, section 4.3 and Table 2's `defend_point <coordinate> <min> <max>`):
// guard a point (our goal's centre, a post) by standing on the line from it to the threat (the
// ball, or the point an opponent aims at), as far out as the range allows but keeping
// `stand_off_m` from the threat so that the defender does not run into the ball. As CMDragons'
// defend_point_static: the radius is |threat - point| - stand_off, capped at max.
//
//     point *------------o------------ o threat
//               min <= r <= max   stand_off
#pragma once

#include <optional>

#include "stp/eval/shapes.h"

namespace stp::eval {

struct PointDefense {
  Vec2 target_m;
  double radius_m = 0.0;  // distance from the guarded point
  bool operator==(const PointDefense&) const = default;
};

// nullopt when the threat is at the guarded point (no direction to guard) or closer to it
// than min + stand_off (there is no room in front; the caller decides, e.g. to clear).
std::optional<PointDefense> defend_point(Vec2 guarded_m, Vec2 threat_m, double min_m, double max_m,
                                         double stand_off_m = 0.0);

}  // namespace stp::eval
