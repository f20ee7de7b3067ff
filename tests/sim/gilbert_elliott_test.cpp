// The burst loss channel of the radio faults (sim/gilbert_elliott.h): it loses at the rate its
// two states and their mean sojourn times give, in bursts rather than one packet at a time, only
// inside its window, and the same seed gives the same losses.
#include "sim/gilbert_elliott.h"

#include <gtest/gtest.h>

#include <vector>

#include "sim/delay_line.h"

namespace sim {
namespace {

std::vector<bool> losses(const RadioBurst& burst, std::uint64_t seed, std::int64_t ticks) {
  GilbertElliott channel(burst, wire::TickRate{240}, wire::RandomStream(seed, "test"));
  std::vector<bool> out;
  for (std::int64_t t = 0; t < ticks; ++t) out.push_back(channel.lose(wire::Time{t}));
  return out;
}

TEST(GilbertElliottTest, LosesInBurstsAtTheRateOfItsStates) {
  RadioBurst b;
  b.start_s = 0;
  b.end_s = 1000;
  b.good_loss_rate = 0.0;
  b.bad_loss_rate = 1.0;
  b.mean_good_s = 1.0;
  b.mean_bad_s = 0.25;
  const std::vector<bool> lost = losses(b, 1, 240 * 1000);
  int n = 0, runs = 0;
  for (std::size_t i = 0; i < lost.size(); ++i) {
    n += lost[i];
    runs += lost[i] && (i == 0 || !lost[i - 1]);
  }
  // A fifth of the time bad (0.25 / 1.25), in bursts of about 0.25 s (60 ticks).
  EXPECT_NEAR(static_cast<double>(n) / lost.size(), 0.2, 0.02);
  EXPECT_NEAR(static_cast<double>(n) / runs, 60.0, 8.0);
  EXPECT_EQ(lost, losses(b, 1, 240 * 1000));
  EXPECT_NE(lost, losses(b, 2, 240 * 1000));
}

TEST(GilbertElliottTest, LosesNothingOutsideItsWindow) {
  RadioBurst b;
  b.start_s = 1.0;
  b.end_s = 2.0;
  b.good_loss_rate = 1.0;
  const std::vector<bool> lost = losses(b, 1, 240 * 3);
  for (std::size_t t = 0; t < lost.size(); ++t) EXPECT_EQ(lost[t], t >= 240 && t < 480) << t;
}

TEST(DelayLineTest, ALateValueIsNeverOvertaken) {
  DelayLine<int> line(2);
  line.send_late(1, wire::Time{0}, 10);  // due at 12
  line.send(2, wire::Time{1});           // due at 3, but behind 1
  EXPECT_FALSE(line.take_arrived(wire::Time{11}));
  EXPECT_EQ(line.take_all_arrived(wire::Time{12}), (std::vector<int>{1, 2}));
}

}  // namespace
}  // namespace sim
