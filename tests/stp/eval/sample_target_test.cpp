// Sample-based target positions (stp/eval/sample_target.cpp, paper section 4.3): uniform
// samples stay in their region, the best sample wins, and a previous target within alpha
// deviations of the best is kept.
#include "stp/eval/sample_target.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace stp::eval {
namespace {

using sim::wire::RandomStream;

TEST(SampleTargetTest, SamplesStayInTheirRegionAndRepeatWithTheSeed) {
  const Region rect = RectRegion{{{0.0, 0.0}, {1.0, 0.0}}, 0.4};
  const Region disc = CircleRegion{{{0.5, -0.5}, 0.3}};
  RandomStream a(7, "yellow/decisions"), b(7, "yellow/decisions");
  for (int i = 0; i < 1000; ++i) {
    const Vec2 p = sample_point(rect, a);
    EXPECT_GE(p.x, 0.0);
    EXPECT_LE(p.x, 1.0);
    EXPECT_LE(std::abs(p.y), 0.2);
    EXPECT_EQ(p, sample_point(rect, b));
    const Vec2 q = sample_point(disc, a);
    EXPECT_LE((q - Vec2{0.5, -0.5}).norm(), 0.3);
    EXPECT_EQ(q, sample_point(disc, b));
  }
}

TEST(SampleTargetTest, BestSampleIsChosenAndAnAlphaOptimalPreviousIsKept) {
  const Region rect = RectRegion{{{0.0, 0.0}, {1.0, 0.0}}, 1.0};
  const Vec2 goal{0.8, 0.3};
  const Objective closeness = [&](Vec2 p) { return -(p - goal).norm(); };
  const SampleConfig config{200, 1.0};

  RandomStream rng(1, "test");
  const auto fresh = sample_target(rect, closeness, config, rng);
  ASSERT_TRUE(fresh);
  EXPECT_FALSE(fresh->kept_previous);
  EXPECT_LT((fresh->target_m - goal).norm(), 0.1);
  EXPECT_EQ(fresh->value, fresh->best_value);
  EXPECT_GT(fresh->value_std, 0.0);

  // Slightly worse than the best sample: within one deviation, so it stays.
  const Vec2 near{0.75, 0.3};
  RandomStream again(1, "test");
  const auto kept = sample_target(rect, closeness, config, again, near);
  ASSERT_TRUE(kept);
  EXPECT_TRUE(kept->kept_previous);
  EXPECT_EQ(kept->target_m, near);
  EXPECT_EQ(kept->best_value, fresh->best_value);

  // Far worse, or with alpha 0: the best sample replaces it.
  RandomStream third(1, "test");
  const auto dropped = sample_target(rect, closeness, {200, 0.0}, third, near);
  ASSERT_TRUE(dropped);
  EXPECT_FALSE(dropped->kept_previous);
  EXPECT_EQ(dropped->target_m, fresh->target_m);
}

TEST(SampleTargetTest, ReceivePassValuePrefersAClearShotAndLane) {
  const Segment goal{{1.4, 0.35}, {1.4, -0.35}};
  const Vec2 ball{0.0, -0.5};
  const Vec2 point{0.8, 0.0};
  const double len = (point - ball).norm();
  EXPECT_NEAR(receive_pass_value(point, ball, goal, {}, 0.1, 0.1), 1.0 - 0.1 * len, 1e-9);
  // A robot on the pass lane leaves the shot open but closes the lane.
  const std::vector<Circle> on_lane{{{0.4, -0.25}, 0.1}};
  EXPECT_NEAR(receive_pass_value(point, ball, goal, on_lane, 0.1, 0.1), -0.1 * len, 1e-9);
}

}  // namespace
}  // namespace stp::eval
