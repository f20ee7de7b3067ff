// Role assignment; see role_assignment.h.
#include "stp/plays/role_assignment.h"

#include <algorithm>

namespace stp::plays {

std::vector<std::optional<int>> assign_roles(const std::vector<std::vector<double>>& cost,
                                             std::span<const int> robots,
                                             std::span<const std::optional<int>> current,
                                             const RoleAssignmentConfig& config, bool fixed) {
  std::vector<std::optional<int>> out(cost.size());
  std::vector<bool> taken(robots.size(), false);
  const auto index_of = [&](int robot) -> std::optional<std::size_t> {
    for (std::size_t k = 0; k < robots.size(); ++k)
      if (robots[k] == robot) return k;
    return std::nullopt;
  };
  if (fixed) {
    // Holders keep their roles; the empty roles are filled below from the rest.
    for (std::size_t r = 0; r < cost.size() && r < current.size(); ++r) {
      if (!current[r]) continue;
      if (const auto k = index_of(*current[r]); k && !taken[*k]) {
        out[r] = robots[*k];
        taken[*k] = true;
      }
    }
  }
  for (std::size_t r = 0; r < cost.size(); ++r) {
    if (out[r]) continue;
    std::optional<std::size_t> best;
    for (std::size_t k = 0; k < robots.size(); ++k) {
      if (taken[k]) continue;
      // Ties go to the lower id (robots are given in id order), so the result is deterministic.
      if (!best || cost[r][k] < cost[r][*best]) best = k;
    }
    if (!best) break;
    // The holder keeps the role unless the best is clearly better.
    if (r < current.size() && current[r]) {
      if (const auto h = index_of(*current[r]); h && !taken[*h] && *h != *best) {
        const double holder = cost[r][*h];
        const double gain = holder - cost[r][*best];
        if (gain <= config.switch_bias_s || gain <= config.switch_fraction * holder) best = h;
      }
    }
    out[r] = robots[*best];
    taken[*best] = true;
  }
  return out;
}

}  // namespace stp::plays
