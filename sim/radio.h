// One team's radio link (paper, sections 2.1 and 2.2.4): every packet is delayed by the radio
// latency, a whole number of ticks, and a configured fraction is lost. Losses are drawn from the
// team's own random stream, one draw per packet in the order sent, so they depend only on the
// match seed and on what that team sent. A team's radio_bursts faults (fault_config.h) add
// Gilbert-Elliott burst losses, each channel with its own stream: a packet is lost when the base
// draw or any channel loses it.
#pragma once

#include <vector>

#include "sim/delay_line.h"
#include "sim/gilbert_elliott.h"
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
  // A burst channel on this radio from now on.
  void add_burst_channel(GilbertElliott channel) { channels_.push_back(std::move(channel)); }

  std::int64_t latency_ticks() const { return in_flight_.delay_ticks(); }
  const RadioStats& stats() const { return stats_; }

  void send(const std::vector<wire::RadioPacket>& packets, wire::Time now);
  // Packets whose delivery time has come, in the order they were sent.
  std::vector<wire::RadioPacket> deliver(wire::Time now);

 private:
  RadioConfig config_;
  wire::RandomStream stream_;
  DelayLine<wire::RadioPacket> in_flight_;
  std::vector<GilbertElliott> channels_;
  RadioStats stats_;
};

}  // namespace sim
