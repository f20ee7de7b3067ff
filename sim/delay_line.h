// A fixed delay, in whole physics ticks, between sending something and its arrival (DESIGN.md
// sections 3 and 7; paper, section 2.1: the camera, the radio and the RefBox link each add a
// constant latency). The world's three delays are this one type: the camera's frames
// (sim/camera_link.h), each team's radio packets (sim/radio.h) and the RefBox characters
// (sim/world.h).
//
// The delay is constant (a faulty link may add to it, send_late, never reordering), so arrival
// times never decrease and a FIFO keeps them in order: what
// was sent first arrives first, and things sent in one tick arrive together, in sending order.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <utility>
#include <vector>

#include "sim/wire/time.h"

namespace sim {

template <typename T>
class DelayLine {
 public:
  explicit DelayLine(std::int64_t delay_ticks) : delay_ticks_(delay_ticks) {}

  std::int64_t delay_ticks() const { return delay_ticks_; }
  std::size_t size() const { return in_flight_.size(); }

  // Sent now; arrives delay_ticks() later.
  void send(T value, wire::Time now) {
    in_flight_.push_back({now + delay_ticks_, std::move(value)});
  }

  // Sent now with `extra_ticks` more delay (a faulty link); it still arrives no earlier than
  // what was sent before it, so the line keeps its order.
  void send_late(T value, wire::Time now, std::int64_t extra_ticks) {
    wire::Time arrival = now + (delay_ticks_ + extra_ticks);
    if (!in_flight_.empty() && in_flight_.back().arrival > arrival)
      arrival = in_flight_.back().arrival;
    in_flight_.push_back({arrival, std::move(value)});
  }

  // The oldest value that has arrived by `now`, or nothing; call until nothing to take every
  // arrival of the tick in order.
  std::optional<T> take_arrived(wire::Time now) {
    if (in_flight_.empty() || in_flight_.front().arrival > now) return std::nullopt;
    T value = std::move(in_flight_.front().value);
    in_flight_.pop_front();
    return value;
  }

  // Every value that has arrived by `now`, in the order sent.
  std::vector<T> take_all_arrived(wire::Time now) {
    std::vector<T> out;
    while (std::optional<T> v = take_arrived(now)) out.push_back(std::move(*v));
    return out;
  }

 private:
  struct InFlight {
    wire::Time arrival;
    T value;
  };
  std::int64_t delay_ticks_;
  std::deque<InFlight> in_flight_;
};

}  // namespace sim
