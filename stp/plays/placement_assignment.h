// Role assignment while the robots take their places for a kickoff or a penalty (the referee
// judges every robot placed, all at once, a few seconds after the restart is called; DESIGN's
// referee, sim/referee.h). The paper's priority order (section 5.3, role_assignment.h) gives
// the first role the nearest robot and leaves the last role whatever robot is left, often one
// deep in the other half that must come back round the ball's keep-out circle: the team is
// placed only when that one arrives. Here the robots are matched to the roles so that the last
// robot arrives as early as it can (the largest time is the least; among equal ones, the second
// largest, and so on), with a bias toward the holders: the robots swap only when the new
// matching is clearly faster, by the same margins as role_assignment.h. A placed robot is then
// not sent off its place because a teammate passing by is momentarily nearer to it.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "stp/plays/role_assignment.h"

namespace stp::plays {

// cost[r][k]: seconds for robots[k] to take role r. current[r]: the robot holding role r now.
// Returns the robot for each role. When there are fewer robots than roles the first roles (in
// priority order) are filled; the rest get nullopt.
std::vector<std::optional<int>> assign_placement_roles(const std::vector<std::vector<double>>& cost,
                                                       std::span<const int> robots,
                                                       std::span<const std::optional<int>> current,
                                                       const RoleAssignmentConfig& config);

}  // namespace stp::plays
