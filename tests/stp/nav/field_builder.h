// Seeded obstacle fields shared by the navigation tests and the ERRT benchmark.
#pragma once

#include <cstdint>

#include "sim/wire/field_geometry.h"
#include "sim/wire/random_stream.h"
#include "stp/nav/obstacles.h"

namespace stp::nav::testing {

constexpr double kRobotRadius = 0.09;
constexpr double kMargin = 0.02;

inline ObstacleSet empty_field() {
  return {field_bounds(sim::wire::FieldGeometry{}, kRobotRadius, 0.0), {}, {}};
}

// `robots` robots placed uniformly in the field, inflated for a robot of our size.
inline ObstacleSet random_field(std::uint64_t seed, int robots) {
  sim::wire::RandomStream rng(seed, "nav-test-field");
  ObstacleSet set = empty_field();
  for (int i = 0; i < robots; ++i) {
    const Vec2 c{rng.uniform(-1.3, 1.3), rng.uniform(-1.05, 1.05)};
    set.circles.push_back(inflated_circle(c, kRobotRadius, kRobotRadius, kMargin));
  }
  return set;
}

// The crowded case of the speed target: ten robots in a staggered wall between a start at
// x = -1.2 and a goal at x = +1.2.
inline ObstacleSet crowded_field() {
  ObstacleSet set = empty_field();
  const Vec2 centres[] = {{-0.6, -0.5}, {-0.6, 0.0}, {-0.6, 0.5}, {-0.2, -0.25}, {-0.2, 0.25},
                          {0.2, -0.6},  {0.2, 0.0},  {0.2, 0.6},  {0.6, -0.3},   {0.6, 0.3}};
  for (Vec2 c : centres)
    set.circles.push_back(inflated_circle(c, kRobotRadius, kRobotRadius, kMargin));
  return set;
}

}  // namespace stp::nav::testing
