// Fixed play weights; see fixed_rule.h.
#include "stp/plays/fixed_rule.h"

#include "stp/plays/play_selection.h"

namespace stp::plays {

std::vector<double> FixedRule::probabilities(const std::vector<bool>& applicable) const {
  return selection_probabilities(weights_, applicable);
}

bool FixedRule::update(std::size_t play, PlayResult /*result*/, double /*probability*/) {
  return play < weights_.size();
}

}  // namespace stp::plays
