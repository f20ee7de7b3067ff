// Radio delay and loss; see radio.h.
#include "sim/radio.h"

namespace sim {

Radio::Radio(const RadioConfig& config, wire::TickRate rate, wire::RandomStream stream)
    : config_(config), stream_(stream), in_flight_(rate.ticks(config.latency_s)) {}

void Radio::send(const std::vector<wire::RadioPacket>& packets, wire::Time now) {
  for (const wire::RadioPacket& p : packets) {
    ++stats_.sent;
    bool lost = stream_.bernoulli(config_.loss_rate);
    for (GilbertElliott& channel : channels_) lost = channel.lose(now) || lost;
    if (lost) {
      ++stats_.lost;
      continue;
    }
    in_flight_.send(p, now);
  }
}

std::vector<wire::RadioPacket> Radio::deliver(wire::Time now) {
  std::vector<wire::RadioPacket> out = in_flight_.take_all_arrived(now);
  stats_.delivered += static_cast<std::int64_t>(out.size());
  return out;
}

}  // namespace sim
