// Scenes shared by the perception benchmarks: the field as a match shows it, so the camera and
// vision benchmarks measure the same picture.
#pragma once

#include "sim/truth.h"

namespace bench {

// Five robots a side spread over both halves at assorted headings, and a ball rolling at
// 2.2 m/s (smeared by the exposure).
inline sim::WorldTruth full_field() {
  sim::WorldTruth t;
  for (sim::wire::TeamColour team : sim::wire::kBothTeams) {
    const double side = team == sim::wire::TeamColour::kYellow ? -1.0 : 1.0;
    for (int id = 0; id < 5; ++id) {
      t.robots.push_back({team, id, {side * (0.3 + 0.25 * id), -0.8 + 0.4 * id}, 0.3 * id, {}, 0});
    }
  }
  t.ball = {{0.5, 0.3}, {2.0, 1.0}};
  return t;
}

}  // namespace bench
