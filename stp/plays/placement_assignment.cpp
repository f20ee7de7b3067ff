// Role assignment for placements; see placement_assignment.h.
#include "stp/plays/placement_assignment.h"

#include <algorithm>
#include <functional>

namespace stp::plays {

namespace {

// More matchings than this (many robots) are not searched: the priority order decides.
constexpr long kMaxMatchings = 5040;

using Matching = std::vector<std::size_t>;  // robot index per role

// The matching's times, largest first: compared in that order, the least is the best.
std::vector<double> times_of(const std::vector<std::vector<double>>& cost, const Matching& m) {
  std::vector<double> t;
  for (std::size_t r = 0; r < m.size(); ++r) t.push_back(cost[r][m[r]]);
  std::sort(t.begin(), t.end(), std::greater<>());
  return t;
}

long matchings(std::size_t robots, std::size_t roles) {
  long n = 1;
  for (std::size_t i = 0; i < roles; ++i) {
    n *= static_cast<long>(robots - i);
    if (n > kMaxMatchings) return n;
  }
  return n;
}

// Every matching of the first m roles to distinct robots, by depth-first search in role and
// robot order (the first best found wins ties, so the result is deterministic).
void search(const std::vector<std::vector<double>>& cost, std::size_t robots, Matching& m,
            std::vector<bool>& used, std::optional<Matching>& best,
            std::vector<double>& best_times) {
  const std::size_t r = m.size();
  if (r == best_times.size()) {
    const std::vector<double> t = times_of(cost, m);
    if (!best || t < best_times) {
      best = m;
      best_times = t;
    }
    return;
  }
  for (std::size_t k = 0; k < robots; ++k) {
    if (used[k]) continue;
    used[k] = true;
    m.push_back(k);
    search(cost, robots, m, used, best, best_times);
    m.pop_back();
    used[k] = false;
  }
}

// The holders' matching of the first m roles, when every one of them holds one and is here.
std::optional<Matching> held(std::span<const int> robots,
                             std::span<const std::optional<int>> current, std::size_t m) {
  Matching out;
  std::vector<bool> used(robots.size(), false);
  for (std::size_t r = 0; r < m; ++r) {
    if (r >= current.size() || !current[r]) return std::nullopt;
    const auto it = std::find(robots.begin(), robots.end(), *current[r]);
    if (it == robots.end()) return std::nullopt;
    const auto k = static_cast<std::size_t>(it - robots.begin());
    if (used[k]) return std::nullopt;
    used[k] = true;
    out.push_back(k);
  }
  return out;
}

// The new matching is clearly faster than the holders': at the first rank (largest time
// first) where the two differ by more than the bias, the new one is the faster by more than
// the bias and the fraction.
bool clearly_better(const std::vector<double>& now, const std::vector<double>& best,
                    const RoleAssignmentConfig& config) {
  for (std::size_t i = 0; i < now.size(); ++i) {
    const double gain = now[i] - best[i];
    if (std::abs(gain) <= config.switch_bias_s) continue;
    return gain > config.switch_bias_s && gain > config.switch_fraction * now[i];
  }
  return false;
}

}  // namespace

std::vector<std::optional<int>> assign_placement_roles(const std::vector<std::vector<double>>& cost,
                                                       std::span<const int> robots,
                                                       std::span<const std::optional<int>> current,
                                                       const RoleAssignmentConfig& config) {
  const std::size_t m = std::min(cost.size(), robots.size());
  if (matchings(robots.size(), m) > kMaxMatchings)
    return assign_roles(cost, robots, current, config);
  std::vector<std::optional<int>> out(cost.size());
  std::optional<Matching> best;
  std::vector<double> best_times(m);
  Matching trial;
  std::vector<bool> used(robots.size(), false);
  search(cost, robots.size(), trial, used, best, best_times);
  if (!best) return out;
  if (const std::optional<Matching> now = held(robots, current, m)) {
    if (!clearly_better(times_of(cost, *now), best_times, config)) best = now;
  }
  for (std::size_t r = 0; r < m; ++r) out[r] = robots[(*best)[r]];
  return out;
}

}  // namespace stp::plays
