// The `rwm` adaptation rule: randomized weighted majority (Littlestone and Warmuth, "The
// weighted majority algorithm", Information and Computation 108, 1994; the paper's [26]), the
// other weighted-experts algorithm of section 5.4, on losses 1 - reward (outcome_reward.h).
// Plays are selected with probability w_j / sum of the applicable weights, and RWM multiplies
// each expert's weight by beta^loss.
//
// RWM is a full-information algorithm: it sees every expert's loss each round. A team sees
// only the result of the play it ran, so the update uses the importance-weighted estimate
// loss / p for the chosen play (p its selection probability) and 0 for the others, which is
// the true loss of every play in expectation:
//
//   w_i <- w_i * beta^(loss / p)     for the chosen play i only.
//
// This is RWM's update in expectation, and it is the loss form of exponential weights for
// bandits (Bubeck and Cesa-Bianchi, "Regret analysis of stochastic and nonstochastic
// multi-armed bandit problems", 2012, Theorem 3.1): with eta = ln(1 / beta), K plays always
// applicable and T rounds, the expected regret against the best fixed play is at most
// ln K / eta + eta T K / 2, and sqrt(2 T K ln K) with eta = sqrt(2 ln K / (T K)). Unlike Exp3
// it needs no explicit exploration: losses only ever shrink the chosen play's weight, so the
// estimates cannot blow a weight up.
//
// Sometimes-applicable plays are handled as in Exp3 (exp3_rule.h): the distribution is over
// the applicable plays, and the update divides by the probability the play was chosen with.
// The default beta = 0.92 is e^-eta for the tuned eta with K = 5 plays and T = 100 selections.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "stp/plays/exponential_weights.h"
#include "stp/plays/play.h"

namespace stp::plays {

struct RwmConfig {
  double beta = 0.92;  // the weight factor per unit of loss, in (0, 1)
  bool operator==(const RwmConfig&) const = default;

  // "beta must be in (0, 1), got 1", or nothing.
  std::optional<std::string> validate() const;
};

// e^-eta for the tuned eta = sqrt(2 ln K / (T K)) of the bound in the header; 0.5 for a single
// arm (any beta has no regret there).
double rwm_tuned_beta(std::size_t arms, double rounds);

class RwmRule {
 public:
  // `config` must pass validate(); starting weights are a playbook's (positive).
  RwmRule(const RwmConfig& config, const std::vector<double>& initial);

  // Proportional to the RWM weights, summing to the starting total.
  std::vector<double> weights() const { return weights_.weights(); }
  // w_j / sum of the applicable weights (0 for the others).
  std::vector<double> probabilities(const std::vector<bool>& applicable) const;
  // The importance-weighted update of the header; false (and no change) for a play index out
  // of range or a probability outside (0, 1].
  bool update(std::size_t play, PlayResult result, double probability);

 private:
  RwmConfig config_;
  ExponentialWeights weights_;
};

}  // namespace stp::plays
