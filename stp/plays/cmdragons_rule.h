// The `cmdragons` adaptation rule (paper, section 5.4; the CMDragons playbook code, DESIGN.md
// section 7): when a play ends, its weight is multiplied by
//
//   succeeded  x4      completed  x4/3      aborted  x3/4      failed  x1/4
//
// and kept within [min_weight, max_weight]; plays are selected with probability w_j / sum of the
// applicable weights. The multipliers come in reciprocal pairs (a failure undoes a success, an
// abort undoes a completion), so the config holds two factors: success_factor (x on succeeded,
// / on failed) and completion_factor (x on completed, / on aborted). Between clamps a play's
// weight is therefore
//
//   w = base * success_factor^(S - F) * completion_factor^(C - A)
//
// with S, C, A, F the results counted since the last clamp and base the playbook weight (or the
// bound it was last clamped to). The weight is computed from that formula, not by repeated
// multiplication, so it never drifts: a success followed by a failure leaves it exactly where
// it was. The rule ignores the selection probability.
//
// The bounds (DESIGN.md section 7 gives the multipliers; the bounds are ours):
//  - the floor, 0.01, keeps every play selectable so that the team can come back to it when the
//    opponent changes (a play at the floor next to plays of weight 1 is still tried about once
//    in a hundred selections). The paper's Table 9 shows weights down to 0.015 after a half.
//  - the ceiling, 16 = 4^2, two net successes above a playbook weight of 1: a play that did well
//    is never more than two failures from an ordinary weight, so the team re-adapts within a few
//    selections when it stops working. Without it a play that keeps completing climbs by 4/3
//    each time (a defensive play reached 875 in one match), and every other play
//    applicable beside it is then hardly ever tried again. The paper's largest weight
//    after a half is 2.631 (Table 9), well inside it. The bound also keeps the bandit tool's
//    thousands of rounds finite (4^n would overflow).
// A clamp forgets the history below the floor or above the ceiling, as the repeated
// multiplication w = clamp(w * m) does.
//
// When every outcome is a failure, every play that is tried falls to the floor (after
// log_4(w0 / 0.01) failures, 4 for w0 = 1) and stays there; plays at the floor are selected
// uniformly among themselves (the probability is w_j over the applicable weights, and the
// weights are equal), so the team keeps trying all of its applicable plays in equal shares, as
// with fresh equal weights, and the first non-failure lifts that play above the others. No
// play is ever excluded and nothing divides by zero (the floor is > 0).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "stp/plays/play.h"

namespace stp::plays {

struct CmdragonsConfig {
  double success_factor = 4.0;           // x on succeeded, / on failed; > 1
  double completion_factor = 4.0 / 3.0;  // x on completed, / on aborted; >= 1
  double min_weight = 0.01;              // the floor, > 0, in the playbook's weight units
  double max_weight = 16.0;              // the ceiling, > min_weight: 4^2, see above
  bool operator==(const CmdragonsConfig&) const = default;

  // The first field that is out of range ("min_weight must be > 0, got 0"), or nothing.
  std::optional<std::string> validate() const;
};

class CmdragonsRule {
 public:
  // `config` must pass validate(); starting weights are clamped into [min_weight, max_weight].
  CmdragonsRule(const CmdragonsConfig& config, const std::vector<double>& initial);

  std::vector<double> weights() const;
  std::vector<double> probabilities(const std::vector<bool>& applicable) const;
  // Multiplies the play's weight by its result's factor and clamps it; false (and no change)
  // for a play index out of range. `probability` is not used.
  bool update(std::size_t play, PlayResult result, double probability);

 private:
  // One play's weight: base * success_factor^net_successes * completion_factor^net_completions.
  struct Weight {
    double base = 1.0;
    std::int64_t net_successes = 0;    // S - F since the last clamp
    std::int64_t net_completions = 0;  // C - A since the last clamp
  };
  double value(const Weight& w) const;

  CmdragonsConfig config_;
  std::vector<Weight> weights_;
};

}  // namespace stp::plays
