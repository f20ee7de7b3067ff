// Randomized weighted majority on importance-weighted losses; see rwm_rule.h.
#include "stp/plays/rwm_rule.h"

#include <cmath>
#include <sstream>

#include "stp/plays/outcome_reward.h"

namespace stp::plays {

std::optional<std::string> RwmConfig::validate() const {
  if (std::isfinite(beta) && beta > 0.0 && beta < 1.0) return std::nullopt;
  std::ostringstream out;
  out << "beta must be in (0, 1), got " << beta;
  return out.str();
}

double rwm_tuned_beta(std::size_t arms, double rounds) {
  if (arms < 2 || !(rounds > 0.0)) return 0.5;
  const double k = static_cast<double>(arms);
  return std::exp(-std::sqrt(2.0 * std::log(k) / (rounds * k)));
}

RwmRule::RwmRule(const RwmConfig& config, const std::vector<double>& initial)
    : config_(config), weights_(initial) {}

std::vector<double> RwmRule::probabilities(const std::vector<bool>& applicable) const {
  return weights_.normalised(applicable);
}

bool RwmRule::update(std::size_t play, PlayResult result, double probability) {
  if (play >= weights_.size() || !(probability > 0.0 && probability <= 1.0)) return false;
  weights_.multiply(play, std::log(config_.beta) * outcome_loss(result) / probability);
  return true;
}

}  // namespace stp::plays
