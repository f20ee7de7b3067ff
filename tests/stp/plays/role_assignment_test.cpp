// Tests for role assignment and switching (stp/plays/role_assignment.cpp): priority order,
// cheapest robot per role, the switching bias of Fig. 7, FIXEDROLES, and running out of robots.
#include "stp/plays/role_assignment.h"

#include <gtest/gtest.h>

namespace stp::plays {
namespace {

using Assignment = std::vector<std::optional<int>>;

const std::vector<int> kRobots = {1, 2, 3};

TEST(RoleAssignmentTest, CheapestRobotPerRoleInPriorityOrder) {
  // Role 0 is cheapest for robot 2; role 1 would also prefer robot 2 but it is taken, and the
  // tie between robots 1 and 3 goes to the lower id.
  const std::vector<std::vector<double>> cost = {{3.0, 1.0, 2.0}, {1.5, 0.5, 1.5}};
  EXPECT_EQ(assign_roles(cost, kRobots, Assignment{}, {}), (Assignment{2, 1}));
}

TEST(RoleAssignmentTest, HolderKeepsTheRoleUnlessAnotherIsClearlyBetter) {
  const std::vector<std::optional<int>> held = {1};
  // 0.2 s faster: inside the 0.3 s bias, robot 1 keeps it.
  EXPECT_EQ(assign_roles({{1.0, 0.8, 2.0}}, kRobots, held, {}), (Assignment{1}));
  // 0.5 s faster, and more than 20 % of 1.0 s: robot 2 takes over.
  EXPECT_EQ(assign_roles({{1.0, 0.5, 2.0}}, kRobots, held, {}), (Assignment{2}));
  // 0.5 s faster but only 10 % of the holder's 5 s: robot 1 keeps it.
  EXPECT_EQ(assign_roles({{5.0, 4.5, 6.0}}, kRobots, held, {}), (Assignment{1}));
}

TEST(RoleAssignmentTest, NoOscillationBetweenNearlyEqualRobots) {
  // Noise swaps which robot looks faster by 0.1 s every frame; the holder never changes.
  std::vector<std::optional<int>> held;
  int changes = 0;
  for (int frame = 0; frame < 30; ++frame) {
    const double wobble = frame % 2 == 0 ? 0.05 : -0.05;
    const Assignment a = assign_roles({{1.0 + wobble, 1.0 - wobble, 3.0}}, kRobots, held, {});
    if (!held.empty() && a != held) ++changes;
    held = a;
  }
  EXPECT_EQ(changes, 0);
}

TEST(RoleAssignmentTest, FixedRolesKeepTheirHolders) {
  const std::vector<std::optional<int>> held = {3, 1};
  EXPECT_EQ(assign_roles({{5.0, 0.1, 9.0}, {9.0, 0.1, 0.2}}, kRobots, held, {}, true),
            (Assignment{3, 1}));
  // A holder that left the field is replaced from the others.
  EXPECT_EQ(assign_roles({{5.0, 0.1}, {0.2, 0.1}}, std::vector<int>{1, 2}, held, {}, true),
            (Assignment{2, 1}));
}

TEST(RoleAssignmentTest, LaterRolesStayEmptyWhenRobotsRunOut) {
  EXPECT_EQ(assign_roles({{1.0}, {1.0}, {1.0}}, std::vector<int>{4}, Assignment{}, {}),
            (Assignment{4, std::nullopt, std::nullopt}));
}

}  // namespace
}  // namespace stp::plays
