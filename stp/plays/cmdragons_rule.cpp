// The CMDragons multiplicative play-weight rule; see cmdragons_rule.h.
#include "stp/plays/cmdragons_rule.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "stp/plays/play_selection.h"

namespace stp::plays {

namespace {

std::string number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

}  // namespace

std::optional<std::string> CmdragonsConfig::validate() const {
  if (!std::isfinite(success_factor) || success_factor <= 1.0) {
    return "success_factor must be a number > 1, got " + number(success_factor);
  }
  if (!std::isfinite(completion_factor) || completion_factor < 1.0) {
    return "completion_factor must be a number >= 1, got " + number(completion_factor);
  }
  if (!std::isfinite(min_weight) || min_weight <= 0.0) {
    return "min_weight must be a number > 0, got " + number(min_weight);
  }
  if (!std::isfinite(max_weight) || max_weight <= min_weight) {
    return "max_weight must be a number > min_weight (" + number(min_weight) + "), got " +
           number(max_weight);
  }
  return std::nullopt;
}

CmdragonsRule::CmdragonsRule(const CmdragonsConfig& config, const std::vector<double>& initial)
    : config_(config) {
  weights_.reserve(initial.size());
  for (double w : initial) {
    const double start = std::isfinite(w) ? w : config_.min_weight;
    weights_.push_back({std::clamp(start, config_.min_weight, config_.max_weight), 0, 0});
  }
}

double CmdragonsRule::value(const Weight& w) const {
  return w.base * std::pow(config_.success_factor, static_cast<double>(w.net_successes)) *
         std::pow(config_.completion_factor, static_cast<double>(w.net_completions));
}

std::vector<double> CmdragonsRule::weights() const {
  std::vector<double> out;
  out.reserve(weights_.size());
  for (const Weight& w : weights_) out.push_back(value(w));
  return out;
}

std::vector<double> CmdragonsRule::probabilities(const std::vector<bool>& applicable) const {
  return selection_probabilities(weights(), applicable);
}

bool CmdragonsRule::update(std::size_t play, PlayResult result, double /*probability*/) {
  if (play >= weights_.size()) return false;
  Weight next = weights_[play];
  switch (result) {
    case PlayResult::kSucceeded:
      ++next.net_successes;
      break;
    case PlayResult::kCompleted:
      ++next.net_completions;
      break;
    case PlayResult::kAborted:
      --next.net_completions;
      break;
    case PlayResult::kFailed:
      --next.net_successes;
      break;
  }
  const double w = value(next);
  if (w < config_.min_weight) {
    next = {config_.min_weight, 0, 0};
  } else if (w > config_.max_weight) {
    next = {config_.max_weight, 0, 0};
  }
  weights_[play] = next;
  return true;
}

}  // namespace stp::plays
