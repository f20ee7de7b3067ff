// Tests for the placement role assignment (stp/plays/placement_assignment.cpp): the earliest
// last arrival where the priority order leaves the far robot the far role, the next largest
// time among equal largest ones, the bias toward the holders (a placed robot keeps its place
// when a teammate passes near it), and running out of robots.
#include "stp/plays/placement_assignment.h"

#include <gtest/gtest.h>

#include "stp/plays/role_assignment.h"

namespace stp::plays {
namespace {

using Assignment = std::vector<std::optional<int>>;

const std::vector<int> kRobots = {1, 2, 3};

TEST(PlacementAssignmentTest, TheLastArrivalIsTheEarliest) {
  // Robot 3 is far from everything, nearest to role 0's place. The priority order gives role 0
  // robot 1 (0.5 s) and leaves robot 3 role 2 (3 s); the matching sends robot 3 to role 0.
  const std::vector<std::vector<double>> cost = {{0.5, 1.0, 1.8}, {1.0, 0.4, 2.5}, {0.6, 0.8, 3.0}};
  EXPECT_EQ(assign_roles(cost, kRobots, Assignment{}, {}), (Assignment{1, 2, 3}));
  EXPECT_EQ(assign_placement_roles(cost, kRobots, Assignment{}, {}), (Assignment{3, 2, 1}));
}

TEST(PlacementAssignmentTest, EqualLastArrivalsAreRankedByTheNextLargest) {
  // Robot 3 takes 2 s to any place; of the rest, the matching with 0.2 s + 0.3 s beats
  // 0.9 s + 1.0 s.
  const std::vector<std::vector<double>> cost = {{0.2, 0.9, 2.0}, {1.0, 0.3, 2.0}, {0.5, 0.5, 2.0}};
  EXPECT_EQ(assign_placement_roles(cost, kRobots, Assignment{}, {}), (Assignment{1, 2, 3}));
}

TEST(PlacementAssignmentTest, APlacedRobotKeepsItsPlaceWhenATeammatePassesBy) {
  // Robot 1 is placed in role 0 (0.1 s); robot 2, passing by on its way to role 1, is as near
  // role 0's place. Swapping gains nothing clear: the holders stay.
  const Assignment held = {1, 2};
  const std::vector<std::vector<double>> cost = {{0.1, 0.05}, {0.8, 0.9}};
  EXPECT_EQ(assign_placement_roles(cost, std::vector<int>{1, 2}, held, {}), held);
  // A clearly earlier last arrival (1.5 s against 0.5 s) does swap them.
  EXPECT_EQ(assign_placement_roles({{0.1, 0.4}, {0.5, 1.5}}, std::vector<int>{1, 2}, held, {}),
            (Assignment{2, 1}));
}

TEST(PlacementAssignmentTest, FirstRolesAreFilledWhenRobotsRunOut) {
  EXPECT_EQ(assign_placement_roles({{1.0}, {0.5}, {0.2}}, std::vector<int>{4}, Assignment{}, {}),
            (Assignment{4, std::nullopt, std::nullopt}));
  EXPECT_EQ(assign_placement_roles({}, kRobots, Assignment{}, {}), Assignment{});
}

}  // namespace
}  // namespace stp::plays
