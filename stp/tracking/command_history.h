// The last velocity commands a team sent to one of its robots, kept so that the robot's filter
// can predict through the latency with what the robot was actually told to do (paper, section
// 2.1: prediction compensates for latency; section 2.2.4: the robot servos to a velocity in its
// own frame). A command sent at t acts on the robot from t + radio latency until a newer one
// arrives or the watchdog stops the robot. Fixed capacity: the oldest entry is overwritten.
#pragma once

#include <array>
#include <optional>

#include "sim/wire/time.h"
#include "sim/wire/vec2.h"

namespace stp::tracking {

struct TimedCommand {
  sim::wire::Time acts_at;  // the tick from which the robot follows it
  sim::wire::Vec2 vel_mps;  // robot frame: x forward through the kicker, y to the left
  double omega_radps = 0.0;
  bool operator==(const TimedCommand&) const = default;
};

class CommandHistory {
 public:
  // At 30 commands a second this covers a quarter of a second, more than the longest
  // prediction (from a frame's capture to now plus the radio latency).
  static constexpr int kCapacity = 8;

  // Keeps `command`; one acting at the same tick as the newest replaces it (the robot takes
  // the later packet). Returns false, keeping nothing, for a command older than the newest.
  bool record(const TimedCommand& command);
  // The newest command acting at tick `t`, or nothing when no kept command covers it.
  std::optional<TimedCommand> active_at(sim::wire::Time t) const;
  // The first tick after `t` at which a newer kept command starts, if any.
  std::optional<sim::wire::Time> next_change_after(sim::wire::Time t) const;
  bool empty() const { return count_ == 0; }

 private:
  const TimedCommand& at(int age) const;  // 0: newest

  std::array<TimedCommand, kCapacity> ring_{};
  int count_ = 0;
  int newest_ = -1;
};

}  // namespace stp::tracking
