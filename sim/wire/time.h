// Simulated time as an integer count of physics ticks (DESIGN.md section 4).
// Seconds are derived only for arithmetic; comparisons and schedules use ticks so that a
// match is reproducible to the tick whatever the floating-point rounding.
#pragma once

#include <cmath>
#include <compare>
#include <cstdint>

namespace sim::wire {

struct Time {
  std::int64_t tick = 0;  // physics ticks since the start of the match

  auto operator<=>(const Time&) const = default;
  Time operator+(std::int64_t ticks) const { return Time{tick + ticks}; }
  Time operator-(std::int64_t ticks) const { return Time{tick - ticks}; }
  std::int64_t operator-(Time other) const { return tick - other.tick; }
};

// The tick rate of a match; every conversion between seconds and ticks goes through it.
struct TickRate {
  int hz = 240;

  auto operator<=>(const TickRate&) const = default;
  double seconds(Time t) const { return static_cast<double>(t.tick) / hz; }
  double seconds(std::int64_t ticks) const { return static_cast<double>(ticks) / hz; }
  double dt_s() const { return 1.0 / hz; }
  // Rounded to the nearest tick: a configured latency of 50 ms at 240 Hz is 12 ticks.
  std::int64_t ticks(double seconds) const {
    return static_cast<std::int64_t>(std::llround(seconds * hz));
  }
};

}  // namespace sim::wire
