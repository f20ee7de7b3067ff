// Radio delay and loss; see radio.h.
#include "sim/radio.h"

namespace sim {

Radio::Radio(const RadioConfig& config, wire::TickRate rate, wire::RandomStream stream)
    : config_(config), latency_ticks_(rate.ticks(config.latency_s)), stream_(stream) {}

void Radio::send(const std::vector<wire::RadioPacket>& packets, wire::Time now) {
  for (const wire::RadioPacket& p : packets) {
    ++stats_.sent;
    if (stream_.bernoulli(config_.loss_rate)) {
      ++stats_.lost;
      continue;
    }
    in_flight_.push_back({now + latency_ticks_, p});
  }
}

std::vector<wire::RadioPacket> Radio::deliver(wire::Time now) {
  std::vector<wire::RadioPacket> out;
  while (!in_flight_.empty() && in_flight_.front().arrival <= now) {
    out.push_back(in_flight_.front().packet);
    in_flight_.pop_front();
  }
  stats_.delivered += static_cast<std::int64_t>(out.size());
  return out;
}

}  // namespace sim
