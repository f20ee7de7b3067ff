// The random streams of one team's decisions (DESIGN.md section 4: every consumer of randomness
// gets its own stream): play selection draws from one, and each robot's tactic (its sample-based
// evaluations, paper section 4.3, and the estimates of role assignment made for it) from its own.
// All are children of the team's "decisions" stream, derived before any draw, so one extra
// tactic draw never shifts a later play choice or another robot's samples, and the paired seeds
// of an A/B comparison stay paired stream by stream. Each robot's planner (ERRT) has its own
// child too ("errt/ID", stp/team.cpp).
#pragma once

#include <string>
#include <vector>

#include "sim/wire/random_stream.h"

namespace stp::plays {

class DecisionStreams {
 public:
  // Children of `decisions` for play selection and for robots 0 to robots - 1.
  DecisionStreams(const sim::wire::RandomStream& decisions, int robots)
      : selection_(decisions.child("play_selection")), spare_(decisions.child("tactics/other")) {
    for (int id = 0; id < robots; ++id) {
      tactics_.push_back(decisions.child("tactics/" + std::to_string(id)));
    }
  }

  sim::wire::RandomStream& selection() { return selection_; }
  // Robot `robot_id`'s tactic stream; an id beyond the team's robots shares one spare stream.
  sim::wire::RandomStream& tactic(int robot_id) {
    if (robot_id < 0 || robot_id >= static_cast<int>(tactics_.size())) return spare_;
    return tactics_[static_cast<std::size_t>(robot_id)];
  }

 private:
  sim::wire::RandomStream selection_;
  std::vector<sim::wire::RandomStream> tactics_;
  sim::wire::RandomStream spare_;
};

}  // namespace stp::plays
