// What a play engine takes to resume at a moment of a match (a warm start, stp/warm_start.h):
// the adaptation rule's updates so far and the play running at that moment, as a match log
// records them (docs/log-format.md, a team's plays in a frame line).
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "stp/plays/play.h"

namespace stp::plays {

// A result the adaptation rule was given (a credited end or a late credit).
struct PlayCredit {
  std::size_t entry = 0;  // playbook entry
  PlayResult result = PlayResult::kAborted;
  double probability = 1.0;  // of the play's selection
};

// The play running at the moment.
struct ResumedPlay {
  std::size_t entry = 0;
  std::size_t step = 0;                   // the sequence step all roles are at
  std::vector<std::optional<int>> roles;  // robot per role, in priority order
  double start_s = 0.0;                   // when it was selected (the team's clock)
  double probability = 1.0;               // of its selection
};

}  // namespace stp::plays
