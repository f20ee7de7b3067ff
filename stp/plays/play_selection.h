// Play selection (paper, section 5.4): among the applicable plays p_1..p_k with weights w_i,
// play p_j is chosen with probability w_j / (w_1 + ... + w_k), with one draw from the team's
// decision stream (DESIGN.md section 4).
//
// The weights are indexed by play (the playbook's order) and the mask says which plays are
// applicable now; a play outside the mask (or past its end) is never chosen. The adaptation
// rules (adaptation_rule.h) turn their weights into the distribution they play (Exp3 mixes in
// its exploration); select_play() then draws from whatever non-negative numbers it is given,
// normalised over the applicable plays.
//
// Determinism: select_play() takes exactly one uniform draw from the stream when at least one
// play is applicable, and none otherwise, so the number of draws never depends on the weights.
// Bad numbers never throw: negative or non-finite weights count as 0, and when no applicable
// play has a positive weight every applicable play is equally likely (a playbook's weights are
// positive, so this is a guard, not a feature).
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "sim/wire/random_stream.h"

namespace stp::plays {

struct PlaySelection {
  std::size_t play = 0;      // index into the weights (the playbook's order)
  double probability = 1.0;  // the probability it was chosen with, in (0, 1]
  bool operator==(const PlaySelection&) const = default;
};

// The distribution select_play() draws from: w_j / sum over applicable plays for an applicable
// play j, 0 for the others. All zeros when no play is applicable. Its size is weights.size().
std::vector<double> selection_probabilities(const std::vector<double>& weights,
                                            const std::vector<bool>& applicable);

// Chooses an applicable play with probability proportional to its weight; nullopt (and no
// draw) when no play is applicable.
std::optional<PlaySelection> select_play(const std::vector<double>& weights,
                                         const std::vector<bool>& applicable,
                                         sim::wire::RandomStream& decisions);

}  // namespace stp::plays
