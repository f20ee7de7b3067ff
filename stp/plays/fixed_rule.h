// The `none` adaptation rule (paper, section 5.4: "these weights can simply be specified in the
// playbook and left alone"): the playbook's weights never change, and plays are selected with
// probability w_j / sum of the applicable weights. The baseline that the other rules are
// compared with (in the bandit tool its regret grows linearly with the rounds).
#pragma once

#include <cstddef>
#include <vector>

#include "stp/plays/play.h"

namespace stp::plays {

class FixedRule {
 public:
  explicit FixedRule(std::vector<double> weights) : weights_(std::move(weights)) {}

  const std::vector<double>& weights() const { return weights_; }
  std::vector<double> probabilities(const std::vector<bool>& applicable) const;
  // Changes nothing; false for a play index out of range.
  bool update(std::size_t play, PlayResult result, double probability);

 private:
  std::vector<double> weights_;
};

}  // namespace stp::plays
