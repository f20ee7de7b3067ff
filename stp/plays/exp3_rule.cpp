// Exp3; see exp3_rule.h.
#include "stp/plays/exp3_rule.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "stp/plays/outcome_reward.h"

namespace stp::plays {

std::optional<std::string> Exp3Config::validate() const {
  if (std::isfinite(gamma) && gamma > 0.0 && gamma <= 1.0) return std::nullopt;
  std::ostringstream out;
  out << "gamma must be in (0, 1], got " << gamma;
  return out.str();
}

double exp3_tuned_gamma(std::size_t arms, double g) {
  if (arms < 2 || !(g > 0.0)) return 1.0;
  const double k = static_cast<double>(arms);
  return std::min(1.0, std::sqrt(k * std::log(k) / ((std::numbers::e - 1.0) * g)));
}

Exp3Rule::Exp3Rule(const Exp3Config& config, const std::vector<double>& initial)
    : config_(config), weights_(initial) {}

std::vector<double> Exp3Rule::probabilities(const std::vector<bool>& applicable) const {
  std::vector<double> p = weights_.normalised(applicable);
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) k += (i < applicable.size() && applicable[i]);
  if (k == 0) return p;
  const double explore = config_.gamma / static_cast<double>(k);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (i < applicable.size() && applicable[i]) p[i] = (1.0 - config_.gamma) * p[i] + explore;
  }
  return p;
}

bool Exp3Rule::update(std::size_t play, PlayResult result, double probability) {
  if (play >= weights_.size() || !(probability > 0.0 && probability <= 1.0)) return false;
  const double estimate = outcome_reward(result) / probability;
  weights_.multiply(play, config_.gamma * estimate / static_cast<double>(weights_.size()));
  return true;
}

}  // namespace stp::plays
