// The one table that turns a play's result (paper, section 5.2.2) into a reward in [0, 1]: the
// input of the reward-based adaptation rules (Exp3 gains, RWM losses = 1 - reward; section 5.4)
// and of the regret reports. The CMDragons multipliers (cmdragons_rule.h) are a rule of their
// own and do not read this table.
//
//   result      reward   why
//   succeeded   1        a goal for us, or an equally valuable result (a penalty kick for us)
//   completed   0.75     the play ran to its end (a shot taken, a defence turned into offense)
//   aborted     0.25     stopped without completing (a timeout, lost offense, their free kick)
//   failed      0        a goal or a penalty kick against us
//
// Why these numbers: the table is symmetric about 1/2 (reward(r) + reward(mirror of r) = 1,
// where succeeded mirrors failed and completed mirrors aborted), so a result that is good for
// one team scores what the mirror result scores for the other: the game is zero-sum, as the
// CMDragons multipliers are (x4 against x1/4, x4/3 against x3/4). A completed play sits halfway
// between neutral (1/2) and a goal: it usually ends in a shot or in possession, which is about
// half of what scoring is worth; the gaps succeeded-completed and aborted-failed are equal.
// Aborted and completed are 1/2 apart, so the frequent, non-scoring results still teach the
// rules something (goals are rare: most plays end completed or aborted).
#pragma once

#include "stp/plays/play.h"

namespace stp::plays {

// The reward of a result, in [0, 1] (the table above).
double outcome_reward(PlayResult result);
// The loss of a result, 1 - outcome_reward(result): what the RWM rule minimises.
double outcome_loss(PlayResult result);

}  // namespace stp::plays
