// Play selection by weight; see play_selection.h.
#include "stp/plays/play_selection.h"

#include <algorithm>
#include <cmath>

namespace stp::plays {

namespace {

// The weight that selection uses: negative, NaN and infinite weights count as 0.
double usable(double w) {
  return std::isfinite(w) && w > 0.0 ? w : 0.0;
}

bool is_applicable(const std::vector<bool>& applicable, std::size_t i) {
  return i < applicable.size() && applicable[i];
}

// The weights selection draws from: usable weights of applicable plays, or 1 for every
// applicable play when none of them has a positive weight (the guard of the header).
std::vector<double> masked(const std::vector<double>& weights, const std::vector<bool>& applicable,
                           double& total) {
  std::vector<double> out(weights.size(), 0.0);
  total = 0.0;
  for (std::size_t i = 0; i < weights.size(); ++i) {
    if (is_applicable(applicable, i)) out[i] = usable(weights[i]);
    total += out[i];
  }
  if (total > 0.0 && std::isfinite(total)) return out;
  total = 0.0;
  for (std::size_t i = 0; i < weights.size(); ++i) {
    out[i] = is_applicable(applicable, i) ? 1.0 : 0.0;
    total += out[i];
  }
  return out;
}

}  // namespace

std::vector<double> selection_probabilities(const std::vector<double>& weights,
                                            const std::vector<bool>& applicable) {
  double total = 0.0;
  std::vector<double> p = masked(weights, applicable, total);
  if (total == 0.0) return p;  // no play is applicable: all zeros
  for (double& x : p) x /= total;
  return p;
}

std::optional<PlaySelection> select_play(const std::vector<double>& weights,
                                         const std::vector<bool>& applicable,
                                         sim::wire::RandomStream& decisions) {
  double total = 0.0;
  const std::vector<double> w = masked(weights, applicable, total);
  if (total == 0.0) return std::nullopt;
  // Inverse of the cumulative distribution, with one uniform draw in [0, total).
  const double u = decisions.uniform() * total;
  double cumulative = 0.0;
  std::size_t chosen = w.size();
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (w[i] <= 0.0) continue;
    chosen = i;  // the last play with weight, should rounding leave u past the final sum
    cumulative += w[i];
    if (u < cumulative) break;
  }
  return PlaySelection{chosen, w[chosen] / total};
}

}  // namespace stp::plays
