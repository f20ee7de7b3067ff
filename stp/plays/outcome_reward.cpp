// The outcome -> reward table; see outcome_reward.h for the values and why.
#include "stp/plays/outcome_reward.h"

namespace stp::plays {

double outcome_reward(PlayResult result) {
  switch (result) {
    case PlayResult::kSucceeded:
      return 1.0;
    case PlayResult::kCompleted:
      return 0.75;
    case PlayResult::kAborted:
      return 0.25;
    case PlayResult::kFailed:
      return 0.0;
  }
  return 0.0;  // not reached: every result is listed
}

double outcome_loss(PlayResult result) {
  return 1.0 - outcome_reward(result);
}

}  // namespace stp::plays
