// Log-domain play weights; see exponential_weights.h.
#include "stp/plays/exponential_weights.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace stp::plays {

namespace {

constexpr double kMinusInf = -std::numeric_limits<double>::infinity();

bool is_applicable(const std::vector<bool>& applicable, std::size_t i) {
  return i < applicable.size() && applicable[i];
}

}  // namespace

ExponentialWeights::ExponentialWeights(const std::vector<double>& initial) {
  log_w_.reserve(initial.size());
  for (double w : initial) {
    const bool ok = std::isfinite(w) && w > 0.0;
    log_w_.push_back(ok ? std::log(w) : kMinusInf);
    if (ok) total_ += w;
  }
}

void ExponentialWeights::multiply(std::size_t i, double log_factor) {
  if (i >= log_w_.size() || !std::isfinite(log_factor)) return;
  log_w_[i] += log_factor;
}

std::vector<double> ExponentialWeights::normalised(const std::vector<bool>& applicable) const {
  std::vector<double> out(log_w_.size(), 0.0);
  double top = kMinusInf;
  for (std::size_t i = 0; i < log_w_.size(); ++i) {
    if (is_applicable(applicable, i)) top = std::max(top, log_w_[i]);
  }
  if (top == kMinusInf) return out;
  double sum = 0.0;
  for (std::size_t i = 0; i < log_w_.size(); ++i) {
    if (is_applicable(applicable, i)) out[i] = std::exp(log_w_[i] - top);
    sum += out[i];  // at least 1: the largest term is exp(0)
  }
  for (double& x : out) x /= sum;
  return out;
}

std::vector<double> ExponentialWeights::weights() const {
  std::vector<double> out = normalised(std::vector<bool>(log_w_.size(), true));
  for (double& x : out) x *= total_;
  return out;
}

}  // namespace stp::plays
