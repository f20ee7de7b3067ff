// Play weights kept as logarithms, for the exponential-weights rules (Exp3 and RWM, section 5.4):
// their updates multiply a weight by exp(x) with x up to a few units per play result, so over a
// long run (the bandit tool's thousands of rounds) the weights themselves would overflow or
// underflow a double, while their logarithms stay small. Only ratios of weights matter to
// selection, so the weights are read out normalised: over the applicable plays for selection,
// or scaled to the playbook's starting total for reports.
#pragma once

#include <cstddef>
#include <vector>

namespace stp::plays {

class ExponentialWeights {
 public:
  // Positive starting weights (a playbook's); a weight that is not positive and finite starts
  // at 0 (log -inf) and is never chosen while another applicable play has weight.
  explicit ExponentialWeights(const std::vector<double>& initial);

  std::size_t size() const { return log_w_.size(); }
  // w_i *= exp(log_factor); a non-finite factor is ignored.
  void multiply(std::size_t i, double log_factor);
  // w_i / (sum of w_j over applicable j) for applicable i, 0 elsewhere; all zeros when no
  // applicable play has weight. Computed as exp(log w_i - max log w), which cannot overflow.
  std::vector<double> normalised(const std::vector<bool>& applicable) const;
  // The weights in the playbook's units: proportional to w, summing to the starting total.
  std::vector<double> weights() const;

 private:
  std::vector<double> log_w_;
  double total_ = 0.0;  // the sum of the starting weights
};

}  // namespace stp::plays
