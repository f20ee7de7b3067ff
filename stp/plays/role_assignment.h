// Role assignment and switching (paper, section 5.3): roles are filled in priority order, the
// first role choosing among all field robots, the next among the rest, and so on, each by the
// cost its current tactic gives (the tactic's estimated time for that robot to take it on).
// Re-run every frame, with a bias toward the robot that holds the role now: another robot takes
// the role only when it is clearly better, by more than `switch_bias_s` and by more than
// `switch_fraction` of the holder's cost (Fig. 7). The bias stops two robots of nearly equal
// cost from trading a role back and forth as noise moves their estimates. While a kickoff or
// penalty is set up, the executor matches robots to roles for the earliest last arrival instead
// (placement_assignment.h), with the same bias.
#pragma once

#include <optional>
#include <span>
#include <vector>

namespace stp::plays {

struct RoleAssignmentConfig {
  double switch_bias_s = 0.3;    // the newcomer must be this much faster...
  double switch_fraction = 0.2;  // ...and this fraction of the holder's time faster
  bool operator==(const RoleAssignmentConfig&) const = default;
};

// cost[r][k]: seconds for robots[k] to take role r. current[r]: the robot holding role r now
// (nullopt for none). Returns the robot for each role (nullopt when robots ran out). With
// `fixed`, roles keep their holders while those are still available (FIXEDROLES).
std::vector<std::optional<int>> assign_roles(const std::vector<std::vector<double>>& cost,
                                             std::span<const int> robots,
                                             std::span<const std::optional<int>> current,
                                             const RoleAssignmentConfig& config,
                                             bool fixed = false);

}  // namespace stp::plays
