// Shared pieces of the tactic interface; see tactic.h.
#include "stp/tactics/tactic.h"

namespace stp::tactics {

const char* to_string(TacticStatus s) {
  switch (s) {
    case TacticStatus::kInProgress:
      return "in_progress";
    case TacticStatus::kSucceeded:
      return "succeeded";
    case TacticStatus::kFailed:
      return "failed";
  }
  return "in_progress";
}

}  // namespace stp::tactics
