// A two-state Gilbert-Elliott loss channel (Gilbert 1960, "Capacity of a burst-noise channel";
// Elliott 1963): the link is either good or bad, each state with its own loss rate, and it
// changes state at random with the given mean sojourn times, so that losses come in bursts as
// they did on the 2004 radios (a robot behind a scrum, a nearby transmitter). Used by the radio
// for the radio_bursts faults (fault_config.h).
//
// The state steps once per physics tick, from the start of the window on, in the good state first;
// the draws are made lazily, when a packet asks, stepping every tick since the last one, so the
// channel's stream depends only on the ticks at which packets were sent. Outside its window the
// channel loses nothing and draws nothing.
#pragma once

#include <cstdint>

#include "sim/fault_config.h"
#include "sim/wire/random_stream.h"
#include "sim/wire/time.h"

namespace sim {

class GilbertElliott {
 public:
  GilbertElliott(const RadioBurst& burst, wire::TickRate rate, wire::RandomStream stream);

  // Whether a packet sent at `now` is lost (one draw per packet inside the window).
  bool lose(wire::Time now);
  bool bad() const { return bad_; }

 private:
  void advance_to(wire::Time now);

  RadioBurst burst_;
  wire::RandomStream stream_;
  std::int64_t start_tick_ = 0;
  std::int64_t end_tick_ = 0;
  double p_enter_bad_ = 0.0;  // per tick, from the mean sojourn times
  double p_leave_bad_ = 0.0;
  std::int64_t state_tick_ = 0;  // the tick the state is at
  bool bad_ = false;
};

}  // namespace sim
