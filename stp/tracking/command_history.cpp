// The ring of recent commands; see command_history.h.
#include "stp/tracking/command_history.h"

namespace stp::tracking {

const TimedCommand& CommandHistory::at(int age) const {
  return ring_[static_cast<std::size_t>((newest_ - age + kCapacity) % kCapacity)];
}

bool CommandHistory::record(const TimedCommand& command) {
  if (count_ > 0) {
    const TimedCommand& newest = at(0);
    if (command.acts_at < newest.acts_at) return false;
    if (command.acts_at == newest.acts_at) {
      ring_[static_cast<std::size_t>(newest_)] = command;
      return true;
    }
  }
  newest_ = (newest_ + 1) % kCapacity;
  ring_[static_cast<std::size_t>(newest_)] = command;
  if (count_ < kCapacity) ++count_;
  return true;
}

std::optional<TimedCommand> CommandHistory::active_at(sim::wire::Time t) const {
  for (int age = 0; age < count_; ++age) {
    if (at(age).acts_at <= t) return at(age);
  }
  return std::nullopt;
}

std::optional<sim::wire::Time> CommandHistory::next_change_after(sim::wire::Time t) const {
  std::optional<sim::wire::Time> next;
  for (int age = 0; age < count_; ++age) {
    if (at(age).acts_at <= t) break;
    next = at(age).acts_at;
  }
  return next;
}

}  // namespace stp::tracking
