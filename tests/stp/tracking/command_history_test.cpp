// The ring of recent commands (stp/tracking/command_history.cpp).
#include "stp/tracking/command_history.h"

#include <gtest/gtest.h>

namespace stp::tracking {
namespace {

using sim::wire::Time;

TimedCommand command(std::int64_t tick, double vx) {
  return {Time{tick}, {vx, 0.0}, 0.0};
}

TEST(CommandHistoryTest, TheNewestCommandActingAtATickIsInForce) {
  CommandHistory h;
  EXPECT_TRUE(h.empty());
  EXPECT_FALSE(h.active_at(Time{100}));
  EXPECT_TRUE(h.record(command(10, 1.0)));
  EXPECT_TRUE(h.record(command(18, 2.0)));
  EXPECT_FALSE(h.active_at(Time{9}));
  EXPECT_EQ(h.active_at(Time{10})->vel_mps.x, 1.0);
  EXPECT_EQ(h.active_at(Time{17})->vel_mps.x, 1.0);
  EXPECT_EQ(h.active_at(Time{18})->vel_mps.x, 2.0);
  EXPECT_EQ(h.next_change_after(Time{10}), Time{18});
  EXPECT_FALSE(h.next_change_after(Time{18}));
}

TEST(CommandHistoryTest, SameTickReplacesAndOlderIsRefused) {
  CommandHistory h;
  h.record(command(10, 1.0));
  EXPECT_TRUE(h.record(command(10, 3.0)));
  EXPECT_EQ(h.active_at(Time{10})->vel_mps.x, 3.0);
  EXPECT_FALSE(h.record(command(5, 9.0)));
  EXPECT_EQ(h.active_at(Time{10})->vel_mps.x, 3.0);
}

TEST(CommandHistoryTest, TheOldestIsOverwrittenWhenFull) {
  CommandHistory h;
  for (int i = 0; i < CommandHistory::kCapacity + 3; ++i) h.record(command(8 * i, i));
  // The first three are gone: before the oldest kept, nothing is known.
  EXPECT_FALSE(h.active_at(Time{8 * 3 - 1}));
  EXPECT_EQ(h.active_at(Time{8 * 3})->vel_mps.x, 3.0);
  EXPECT_EQ(h.active_at(Time{100000})->vel_mps.x, CommandHistory::kCapacity + 2);
}

}  // namespace
}  // namespace stp::tracking
