// Names of the command modes, for the log and the overlay; see robot_command.h.
#include "stp/nav/robot_command.h"

namespace stp::nav {

const char* to_string(CommandMode m) {
  switch (m) {
    case CommandMode::kStop:
      return "stop";
    case CommandMode::kNavigate:
      return "navigate";
    case CommandMode::kMove:
      return "move";
    case CommandMode::kVelocity:
      return "velocity";
  }
  return "stop";
}

}  // namespace stp::nav
