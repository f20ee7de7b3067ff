// The two-state burst loss channel; see gilbert_elliott.h.
#include "sim/gilbert_elliott.h"

#include <algorithm>
#include <cmath>

namespace sim {

namespace {

// The chance per tick of leaving a state whose mean sojourn is `mean_s` (a geometric sojourn
// with that mean, in ticks).
double leave_chance(double mean_s, wire::TickRate rate) {
  const double mean_ticks = std::max(1.0, mean_s * rate.hz);
  return 1.0 / mean_ticks;
}

}  // namespace

GilbertElliott::GilbertElliott(const RadioBurst& burst, wire::TickRate rate,
                               wire::RandomStream stream)
    : burst_(burst),
      stream_(stream),
      start_tick_(rate.ticks(burst.start_s)),
      end_tick_(rate.ticks(burst.end_s)),
      p_enter_bad_(leave_chance(burst.mean_good_s, rate)),
      p_leave_bad_(leave_chance(burst.mean_bad_s, rate)),
      state_tick_(start_tick_) {}

void GilbertElliott::advance_to(wire::Time now) {
  for (; state_tick_ < now.tick; ++state_tick_) {
    bad_ = bad_ ? !stream_.bernoulli(p_leave_bad_) : stream_.bernoulli(p_enter_bad_);
  }
}

bool GilbertElliott::lose(wire::Time now) {
  if (now.tick < start_tick_ || now.tick >= end_tick_) return false;
  advance_to(now);
  return stream_.bernoulli(bad_ ? burst_.bad_loss_rate : burst_.good_loss_rate);
}

}  // namespace sim
