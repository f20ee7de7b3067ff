// The `exp3` adaptation rule: Exp3 of Auer, Cesa-Bianchi, Freund and Schapire ("The
// nonstochastic multiarmed bandit problem", SIAM J. Computing 32(1), 2002; the paper's [4]),
// one of the weighted-experts algorithms of section 5.4. With k applicable plays it selects
// play i with
//
//   p_i = (1 - gamma) w_i / (sum of applicable w_j) + gamma / k
//
// and, when the play ends with reward x in [0, 1] (outcome_reward.h), it multiplies the weight
// of that play alone by exp(gamma * (x / p) / N): x / p is the importance-weighted reward, an
// unbiased estimate of every play's reward, whichever was chosen. N is the number of plays the
// rule keeps, the K of Auer et al. when every play is applicable.
//
// Plays that are only sometimes applicable (sleeping arms; no bound is known for Exp3 there):
// the distribution is computed over the applicable plays only, as above, and the update is
// importance-weighted by the probability the play was actually chosen with. Dividing by N
// rather than by k keeps gamma * x / (p N) <= k / N <= 1 (p >= gamma / k), the condition that
// Auer et al.'s analysis needs, whatever the applicable set; with every play applicable it is
// their rule exactly.
//
// Bound (their Theorem 3.1 and Corollary 3.2): with every play applicable, the expected regret
// against the best fixed play over rounds with total reward at most g is at most
// (e - 1) gamma g + K ln K / gamma, and with gamma = min(1, sqrt(K ln K / ((e - 1) g))) at most
// 2 sqrt(e - 1) sqrt(g K ln K). The default gamma = 0.2 is that tuned value (0.22) rounded,
// for K = 5 plays and g = 100 (at most 100 rewarded selections); the bandit tool tunes it for
// its own K and g. Auer et al. start from equal weights; here Exp3 starts from the playbook's
// weights, a prior that changes ln K in the bound into ln of 1 / (the best play's share of the
// total).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "stp/plays/exponential_weights.h"
#include "stp/plays/play.h"

namespace stp::plays {

struct Exp3Config {
  double gamma = 0.2;  // the exploration rate, in (0, 1]
  bool operator==(const Exp3Config&) const = default;

  // "gamma must be in (0, 1], got 0", or nothing.
  std::optional<std::string> validate() const;
};

// Auer et al.'s tuned gamma for K arms and total reward at most g (Corollary 3.2); 1 for a
// single arm, where there is nothing to learn.
double exp3_tuned_gamma(std::size_t arms, double g);

class Exp3Rule {
 public:
  // `config` must pass validate(); starting weights are a playbook's (positive).
  Exp3Rule(const Exp3Config& config, const std::vector<double>& initial);

  // Proportional to the Exp3 weights, summing to the starting total.
  std::vector<double> weights() const { return weights_.weights(); }
  // The mixed distribution of the header over the applicable plays (0 for the others).
  std::vector<double> probabilities(const std::vector<bool>& applicable) const;
  // The importance-weighted update of the header; false (and no change) for a play index out
  // of range or a probability outside (0, 1].
  bool update(std::size_t play, PlayResult result, double probability);

 private:
  Exp3Config config_;
  ExponentialWeights weights_;
};

}  // namespace stp::plays
