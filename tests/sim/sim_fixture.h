// Small builders shared by the sim tests and benchmarks: a world without radio loss, and a
// driver that keeps re-sending one robot's command every camera period (as a team would).
#pragma once

#include <functional>

#include "sim/world.h"

namespace sim::testing {

inline WorldConfig lossless_config() {
  WorldConfig c;
  c.radio.loss_rate = 0.0;
  return c;
}

// Steps the world for `seconds`, re-sending `packet` to (team, id) every camera period;
// `observe` runs after every tick.
inline void drive_for(World& world, wire::TeamColour team, const wire::RadioPacket& packet,
                      double seconds, const std::function<void(const World&)>& observe = {}) {
  const std::int64_t ticks = world.rate().ticks(seconds);
  for (std::int64_t i = 0; i < ticks; ++i) {
    if (world.now().tick % world.camera_period_ticks() == 0) world.send_radio(team, {packet});
    world.step();
    if (observe) observe(world);
  }
}

inline void run_for(World& world, double seconds) {
  const std::int64_t ticks = world.rate().ticks(seconds);
  for (std::int64_t i = 0; i < ticks; ++i) world.step();
}

// Where a ball rests against the front of a robot at `pos` facing `theta`.
inline wire::Vec2 ball_on_front(const WorldConfig& c, wire::Vec2 pos, double theta) {
  const double d = c.robot.front_distance_m + c.ball.radius_m + 0.001;
  return pos + wire::Vec2{d, 0.0}.rotated(theta);
}

}  // namespace sim::testing
