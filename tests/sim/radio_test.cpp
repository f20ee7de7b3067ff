// The radio link (sim/radio.cpp): latency exact in ticks, loss rate within binomial bounds,
// and losses that depend only on the seed of the team's own stream.
#include "sim/radio.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sim {
namespace {

wire::RadioPacket packet(int id) {
  return {.robot_id = id, .vx_mps = 0.1 * id};
}

TEST(RadioTest, DeliversEachPacketExactlyLatencyTicksAfterSending) {
  RadioConfig config{.latency_s = 0.015, .loss_rate = 0.0};
  Radio radio(config, wire::TickRate{240}, wire::RandomStream(1, "yellow/radio"));
  ASSERT_EQ(radio.latency_ticks(), 4);  // 15 ms at 240 Hz is 3.6 ticks, rounded
  radio.send({packet(1), packet(2)}, wire::Time{10});
  for (int t = 10; t < 14; ++t) EXPECT_TRUE(radio.deliver(wire::Time{t}).empty()) << t;
  const auto delivered = radio.deliver(wire::Time{14});
  ASSERT_EQ(delivered.size(), 2u);
  EXPECT_EQ(delivered[0], packet(1));
  EXPECT_EQ(delivered[1], packet(2));
  EXPECT_TRUE(radio.deliver(wire::Time{15}).empty());
}

TEST(RadioTest, LossRateIsWithinBinomialBounds) {
  for (double rate : {0.03, 0.2}) {
    RadioConfig config{.latency_s = 0.0, .loss_rate = rate};
    Radio radio(config, wire::TickRate{240}, wire::RandomStream(42, "blue/radio"));
    const int n = 20000;
    for (int i = 0; i < n; ++i) radio.send({packet(i % 5)}, wire::Time{i});
    const double mean = n * rate, sigma = std::sqrt(n * rate * (1 - rate));
    EXPECT_NEAR(static_cast<double>(radio.stats().lost), mean, 4 * sigma) << rate;
    EXPECT_EQ(radio.deliver(wire::Time{n}).size(), static_cast<size_t>(n - radio.stats().lost));
  }
}

TEST(RadioTest, LossesFollowTheSeedOfTheTeamsStream) {
  auto lost_pattern = [](std::uint64_t seed) {
    Radio radio(RadioConfig{.latency_s = 0.0, .loss_rate = 0.3}, wire::TickRate{240},
                wire::RandomStream(seed, "yellow/radio"));
    std::vector<int> ids;
    for (int i = 0; i < 200; ++i) radio.send({packet(i)}, wire::Time{0});
    for (const auto& p : radio.deliver(wire::Time{0})) ids.push_back(p.robot_id);
    return ids;
  };
  EXPECT_EQ(lost_pattern(5), lost_pattern(5));
  EXPECT_NE(lost_pattern(5), lost_pattern(6));
}

}  // namespace
}  // namespace sim
