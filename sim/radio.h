// One team's radio link (paper, sections 2.1 and 2.2.4): every packet is delayed by the radio
// latency, a whole number of ticks, and a configured fraction is lost. Losses are drawn from the
// team's own random stream, one draw per packet in the order sent, so they depend only on the
// match seed and on what that team sent.
#pragma once

#include <vector>

#include "sim/delay_line.h"
#include "sim/wire/radio_packet.h"
#include "sim/wire/random_stream.h"
#include "sim/wire/time.h"

namespace sim {

struct RadioConfig {
  double latency_s = 0.015;  // DESIGN.md section 7; rounded to whole ticks
  double loss_rate = 0.03;   // fraction of packets lost (ER-Force realism settings)
  bool operator==(const RadioConfig&) const = default;
};

struct RadioStats {
  std::int64_t sent = 0;
  std::int64_t lost = 0;
  std::int64_t delivered = 0;
};

class Radio {
 public:
  Radio(const RadioConfig& config, wire::TickRate rate, wire::RandomStream stream);

  std::int64_t latency_ticks() const { return in_flight_.delay_ticks(); }
  const RadioStats& stats() const { return stats_; }

  void send(const std::vector<wire::RadioPacket>& packets, wire::Time now);
  // Packets whose delivery time has come, in the order they were sent.
  std::vector<wire::RadioPacket> deliver(wire::Time now);

 private:
  RadioConfig config_;
  wire::RandomStream stream_;
  DelayLine<wire::RadioPacket> in_flight_;
  RadioStats stats_;
};

}  // namespace sim
