// Names of the skill state machines and of the request's modes, for the log and the overlay
// (the machine names are the paper's: MoveBall as in Table 3); see skill_request.h.
#include "stp/skills/skill_request.h"

namespace stp::skills {

const char* to_string(Machine m) {
  switch (m) {
    case Machine::kStop:
      return "Stop";
    case Machine::kVelocity:
      return "Velocity";
    case Machine::kPosition:
      return "Position";
    case Machine::kMoveBall:
      return "MoveBall";
    case Machine::kDribbleToPoint:
      return "DribbleToPoint";
    case Machine::kReceive:
      return "Receive";
    case Machine::kGoalie:
      return "Goalie";
    case Machine::kBlock:
      return "Block";
  }
  return "Stop";
}

const char* to_string(KickMode k) {
  switch (k) {
    case KickMode::kNoKick:
      return "NoKick";
    case KickMode::kKickIfWeCan:
      return "KickIfWeCan";
    case KickMode::kKickAnywhere:
      return "KickAnywhere";
  }
  return "NoKick";
}

const char* to_string(TacticKind t) {
  switch (t) {
    case TacticKind::kOther:
      return "other";
    case TacticKind::kShoot:
      return "shoot";
    case TacticKind::kPass:
      return "pass";
    case TacticKind::kClear:
      return "clear";
    case TacticKind::kSteal:
      return "steal";
    case TacticKind::kDribble:
      return "dribble";
    case TacticKind::kSpin:
      return "spin";
    case TacticKind::kCharge:
      return "charge";
    case TacticKind::kGoalie:
      return "goalie";
  }
  return "other";
}

}  // namespace stp::skills
