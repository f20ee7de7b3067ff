// Named random streams (sim/wire/random_stream.h): reproducible from (seed, name), independent
// between names, and with the moments their distributions promise.
#include "sim/wire/random_stream.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace sim::wire {
namespace {

std::vector<std::uint64_t> draws(RandomStream s, int n) {
  std::vector<std::uint64_t> out;
  for (int i = 0; i < n; ++i) out.push_back(s.next_u64());
  return out;
}

TEST(RandomStreamTest, SameSeedAndNameGiveTheSameSequence) {
  EXPECT_EQ(draws(RandomStream(9, "yellow/radio"), 50), draws(RandomStream(9, "yellow/radio"), 50));
}

TEST(RandomStreamTest, NamesAndSeedsGiveDifferentSequences) {
  const auto base = draws(RandomStream(9, "yellow/radio"), 50);
  EXPECT_NE(base, draws(RandomStream(9, "blue/radio"), 50));
  EXPECT_NE(base, draws(RandomStream(10, "yellow/radio"), 50));
  EXPECT_NE(draws(RandomStream::derive(9, "yellow", "radio"), 50),
            draws(RandomStream::derive(9, "yellow", "camera"), 50));
}

TEST(RandomStreamTest, KnownFirstValueGuardsAgainstAccidentalChanges) {
  // Every match log depends on these bits: a change to the seeding or the generator changes
  // every digest, so it must be deliberate and update this committed value.
  RandomStream s(1, "referee");
  EXPECT_EQ(s.next_u64(), 0x0f6aeb232eec9ed6ULL);
  EXPECT_EQ(RandomStream::fnv1a("a"), 0xaf63dc4c8601ec8cULL);  // FNV-1a reference value
}

TEST(RandomStreamTest, UniformAndNormalHaveTheirMoments) {
  RandomStream s(3, "test");
  const int n = 200000;
  double sum_u = 0, sum_n = 0, sum_n2 = 0;
  for (int i = 0; i < n; ++i) {
    const double u = s.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum_u += u;
    const double z = s.normal();
    sum_n += z;
    sum_n2 += z * z;
  }
  EXPECT_NEAR(sum_u / n, 0.5, 0.005);
  EXPECT_NEAR(sum_n / n, 0.0, 0.01);
  EXPECT_NEAR(sum_n2 / n, 1.0, 0.02);
}

TEST(RandomStreamTest, BelowIsUniformOverItsRange) {
  RandomStream s(4, "test");
  std::vector<int> counts(7, 0);
  for (int i = 0; i < 70000; ++i) ++counts[s.below(7)];
  for (int c : counts) EXPECT_NEAR(c, 10000, 500);
}

TEST(RandomStreamTest, ChildrenAreIndependentOfTheParentsLaterDraws) {
  RandomStream parent(42, "yellow/decisions");
  RandomStream a = parent.child("errt/0");
  RandomStream b = parent.child("errt/1");
  const RandomStream a_again = parent.child("errt/0");
  EXPECT_NE(a.next_u64(), b.next_u64());
  for (int i = 0; i < 10; ++i) parent.next_u64();
  RandomStream a_copy = a_again;
  RandomStream fresh = RandomStream(42, "yellow/decisions").child("errt/0");
  EXPECT_EQ(a_copy.next_u64(), fresh.next_u64());
  EXPECT_NE(RandomStream(42, "yellow/decisions").next_u64(), fresh.next_u64());
}

}  // namespace
}  // namespace sim::wire
