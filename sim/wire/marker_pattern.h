// A team's marker pattern set (paper, section 2.2.1): the centre marker in the team colour
// and identification markers in fixed slots on the robot top. The slots are placed
// asymmetrically so that their geometry gives the orientation and their colours the id. The
// world paints every robot with its team's set; a team's vision knows only its own set, so it
// reads ids and orientations of its own robots and sees opponents by their centre marker only.
#pragma once

#include <vector>

#include "sim/wire/paint.h"
#include "sim/wire/vec2.h"

namespace sim::wire {

struct MarkerSlot {
  Vec2 offset_m;  // in the robot frame: x forward through the kicker, y to the left
  double radius_m = 0.01;
  bool operator==(const MarkerSlot&) const = default;
};

struct PatternSet {
  double centre_radius_m = 0.025;  // the 50 mm team marker
  std::vector<MarkerSlot> slots;
  std::vector<std::vector<Paint>> robots;  // robots[id][slot]: the paint of each slot
  bool operator==(const PatternSet&) const = default;
};

// The default set: three slots in an asymmetric triangle behind and beside the centre marker,
// painted pink or light green, which names eight ids; ids 0-4 are used.
inline PatternSet default_pattern_set() {
  PatternSet set;
  set.slots = {{{-0.045, 0.038}, 0.0125}, {{-0.045, -0.038}, 0.0125}, {{0.032, 0.042}, 0.0125}};
  for (int id = 0; id < 8; ++id) {
    std::vector<Paint> paints;
    for (int bit = 0; bit < 3; ++bit) {
      paints.push_back((id >> bit) & 1 ? Paint::kLightGreen : Paint::kPink);
    }
    set.robots.push_back(paints);
  }
  return set;
}

}  // namespace sim::wire
