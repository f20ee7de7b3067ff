// What a team is given to start warm at a moment of a match instead of from nothing (`arena
// branch`, docs/branch.md; Team::warm_start). It is what the team itself took in and did
// before that moment, as a match log records it: the RefBox characters it was delivered, the
// detections of its last camera frames with the packets it sent on each, and, for a team with a
// playbook, the adaptation rule's updates so far and the play running at the moment. The team
// folds these through its own modules (game state, tracking, world model, predicates, the play
// engine), so nothing of its insides is set from outside.
#pragma once

#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include "sim/wire/detection_frame.h"
#include "sim/wire/radio_packet.h"
#include "sim/wire/referee_command.h"
#include "sim/wire/time.h"
#include "stp/plays/play_resume.h"

namespace stp {

struct WarmFrame {
  sim::wire::DetectionFrame detections;         // with its capture time
  sim::wire::Time delivered;                    // when the team was given the frame
  std::vector<sim::wire::RadioPacket> packets;  // what the team sent on it
};

struct WarmStart {
  // Every RefBox character delivered to the team, in order, each with a time no earlier than
  // its delivery and no later than the next frame the team processed after it.
  std::vector<std::pair<sim::wire::Time, sim::wire::RefereeCommand>> referee;
  std::vector<WarmFrame> frames;           // the last frames before the moment, oldest first
  std::vector<plays::PlayCredit> credits;  // in the order the rule was given them
  std::optional<plays::ResumedPlay> play;  // only for a team whose playbook is the one logged
};

}  // namespace stp
