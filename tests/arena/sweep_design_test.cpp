// Tests for the sample designs of a sweep (arena/batch/sweep_design.cpp): a grid has every
// combination in nested-loop order, a Latin hypercube puts exactly one point in each stratum of
// every axis, and the random designs are reproducible from the seed alone.
#include "arena/batch/sweep_design.h"

#include <gtest/gtest.h>

#include <set>

namespace arena {
namespace {

std::vector<SweepAxis> ranges() {
  return {{"navigation.max_speed_mps", {}, 1.0, 2.0}, {"tactics.shoot.threshold", {}, 0.2, 0.8}};
}

TEST(SweepDesignTest, AGridHasEveryCombinationTheFirstAxisSlowest) {
  const std::vector<SweepAxis> axes = {{"a", {1.0, 2.0}, 0, 0}, {"b", {10.0, 20.0, 30.0}, 0, 0}};
  const auto points = design_points({DesignKind::kGrid, 0, 1}, axes);
  ASSERT_EQ(points.size(), 6u);
  EXPECT_EQ(points[0], (std::vector<double>{1.0, 10.0}));
  EXPECT_EQ(points[2], (std::vector<double>{1.0, 30.0}));
  EXPECT_EQ(points[3], (std::vector<double>{2.0, 10.0}));
  EXPECT_EQ(points[5], (std::vector<double>{2.0, 30.0}));
}

TEST(SweepDesignTest, ALatinHypercubeUsesEveryStratumOfEveryAxisOnce) {
  const int n = 10;
  const auto points = design_points({DesignKind::kLatinHypercube, n, 7}, ranges());
  ASSERT_EQ(points.size(), static_cast<std::size_t>(n));
  for (std::size_t a = 0; a < 2; ++a) {
    const SweepAxis axis = ranges()[a];
    std::set<int> strata;
    for (const std::vector<double>& p : points) {
      ASSERT_GE(p[a], axis.from);
      ASSERT_LT(p[a], axis.to);
      strata.insert(static_cast<int>((p[a] - axis.from) / (axis.to - axis.from) * n));
    }
    EXPECT_EQ(strata.size(), static_cast<std::size_t>(n)) << "axis " << a;
  }
}

TEST(SweepDesignTest, RandomDesignsFollowTheSeedAndNothingElse) {
  for (DesignKind kind : {DesignKind::kRandom, DesignKind::kLatinHypercube}) {
    const auto a = design_points({kind, 6, 3}, ranges());
    EXPECT_EQ(design_points({kind, 6, 3}, ranges()), a) << to_string(kind);
    EXPECT_NE(design_points({kind, 6, 4}, ranges()), a) << to_string(kind);
    // An axis added after the others leaves their values alone.
    std::vector<SweepAxis> more = ranges();
    more.push_back({"predicates.hold_s", {}, 0.1, 0.5});
    const auto b = design_points({kind, 6, 3}, more);
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(b[i][0], a[i][0]);
      EXPECT_EQ(b[i][1], a[i][1]);
    }
  }
  for (const std::vector<double>& p : design_points({DesignKind::kRandom, 50, 1}, ranges())) {
    EXPECT_GE(p[0], 1.0);
    EXPECT_LE(p[0], 2.0);
  }
  EXPECT_EQ(design_kind_from("latin_hypercube").value(), DesignKind::kLatinHypercube);
  EXPECT_FALSE(design_kind_from("lhs").has_value());
}

}  // namespace
}  // namespace arena
