// A moment of a logged match read back as the state a run can start from (`arena branch`,
// docs/branch.md): frame line K of a match log (docs/log-format.md, versions 1 to 4) with what
// the lines before it say, read through the log's line reader (log/log_stream.h).
//
// What is carried over:
//   - bodies: the true ball and every robot at K, positions, headings and velocities (to the
//     log's 1e-6); the ball's friction phase from its last two frame lines (sliding when its
//     speed fell faster than halfway between the sliding and rolling decelerations, the speed
//     that slide started at from the first line of that slide within the last second); each
//     acting team's robots execute the packet their team last logged;
//   - the referee: phase, score, last command (line K); the half, the side each team defends,
//     the half's clock, the restart waiting after a decision (its kind, team, spot, time and
//     reason), the restart in progress (team, spot, since when) and the RefBox characters issued
//     and not yet delivered, from the judged events of every line up to K and the referee's own
//     rules (sim/referee.h); the last touch from the last line of the last 10 s in which the
//     robots of one team only were within touching distance of the ball (5 mm);
//   - each perceiving team's warm start (stp/warm_start.h): every RefBox character it was
//     delivered (dated by its decision's tick plus the referee latency), the detections of its
//     camera frames of the last 20 s with the packets it sent on each, the adaptation rule's
//     credited results and late credits in order, and the play running at K (its entry, step,
//     roles, start time and probability).
// The half's clock counts the camera periods of the half in which a line's phase stopped it; an
// operator halt or timeout is known only to the period. Frame K must be at a camera tick, as
// every frame line is.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "arena/io/json_reader.h"
#include "arena/log/log_stream.h"
#include "sim/world_state.h"
#include "stp/warm_start.h"

namespace arena {

struct LoggedTeam {
  // The team's warm start; `play` is the play running at K, to be kept only by a team whose
  // playbook is the one logged.
  stp::WarmStart warm;
  std::optional<std::string> running_play;  // its name
  std::vector<double> weights;              // the last weights logged (playbook order)
  std::vector<std::string> entry_names;     // entry -> play name, as seen in records ("" unseen)
};

struct LoggedMoment {
  LogStreamHeader header;
  std::int64_t frame = 0;  // K, counting the frame lines from 0
  std::int64_t line = 0;   // its line in the file (the header is line 1)
  std::string phase;       // the referee's phase at K, as logged
  sim::WorldState world;
  std::array<LoggedTeam, 2> teams;  // by wire::index; empty for a team that does not perceive
};

// Reads frame `frame` of `log` and the lines before it. A frame out of range is an InputError
// naming the log and the range ("LOG: --frame 900 is out of range: the log has 601 frame lines,
// 0 to 600"), as is anything that is not a match log, with its file and line.
Result<LoggedMoment> read_logged_moment(const std::filesystem::path& log, std::int64_t frame);

}  // namespace arena
