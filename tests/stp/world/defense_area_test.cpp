// Tests for the defense area with a margin (stp/world/defense_area.h): the 2004 field's area in
// front of each goal, the goal behind it, and the margin on its field sides only.
#include "stp/world/defense_area.h"

#include <gtest/gtest.h>

namespace stp::world {
namespace {

using sim::wire::FieldGeometry;

TEST(DefenseAreaTest, CoversTheAreaInFrontOfEachGoalAndTheGoalBehindIt) {
  const FieldGeometry f;  // 2.8 m long: goal lines at x = -1.4 and 1.4, area 0.25 m deep, 1 m wide
  EXPECT_TRUE(in_defense_area(f, {-1.2, 0.0}, -1, 0.0));
  EXPECT_TRUE(in_defense_area(f, {-1.5, 0.0}, -1, 0.0));  // in the goal
  EXPECT_FALSE(in_defense_area(f, {-1.2, 0.0}, 1, 0.0));  // the other end
  EXPECT_TRUE(in_defense_area(f, {1.2, 0.3}, 1, 0.0));
  EXPECT_FALSE(in_defense_area(f, {-0.8, 0.0}, -1, 0.0));  // 0.6 m out
}

TEST(DefenseAreaTest, TheMarginGrowsItsFieldSides) {
  const FieldGeometry f;
  EXPECT_FALSE(in_defense_area(f, {-1.1, 0.0}, -1, 0.0));
  EXPECT_TRUE(in_defense_area(f, {-1.1, 0.0}, -1, 0.1));
  EXPECT_FALSE(in_defense_area(f, {-1.2, 0.55}, -1, 0.0));
  EXPECT_TRUE(in_defense_area(f, {-1.2, 0.55}, -1, 0.1));
  EXPECT_FALSE(in_defense_area(f, {-1.7, 0.0}, -1, 0.5));  // behind the goal, whatever the margin
}

}  // namespace
}  // namespace stp::world
