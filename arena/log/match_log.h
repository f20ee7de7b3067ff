// The match log (DIR/log.jsonl); the format is documented, with its version, in
// docs/log-format.md (the summary that goes with it is match_summary.h).
//
// The log is JSON Lines: a header line, then one frame line per camera period with the true
// ball and robots, the referee's last command, phase and score, what happened since the
// previous frame (RefBox characters delivered to the teams, judged referee events), and for
// each team that perceives its belief at the frame's time and its vision's counts (and, for a
// team that acts, each robot's tactic, skill, targets, path and packet). Floats are
// rounded to 1e-6 so the lines stay readable. Lines go to a LogSink that the caller passes in
// (a file, or a string in tests) and through a streaming SHA-256 at the same time: the digest
// is that of the exact bytes written. The log holds nothing that depends on the machine or the
// wall clock, so the same binary, config and seed give the same bytes (DESIGN.md section 4);
// the wall time of a run lives only in the summary.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "arena/io/json_reader.h"
#include "arena/io/perception_config.h"
#include "arena/io/sha256.h"
#include "arena/io/team_setup.h"
#include "arena/log/log_sink.h"
#include "arena/log/play_log.h"
#include "sim/world.h"
#include "stp/team.h"
#include "stp/tracking/tracked_world.h"
#include "stp/vision/vision.h"

namespace arena {

inline constexpr std::string_view kLogFormat = "stp-arena-log";
// Version 2: the header's config gains "perception" and the header "teams"; frame lines gain
// "teams" (each perceiving team's belief and vision counts).
// Version 3: a team's value in "teams" (header and summary) may be its team config object; an
// acting team's entry in a frame line gains "robots" (tactic, skill, debug targets, path and
// packet of each robot).
// Version 4: a team with a playbook gains "plays" in frame lines (the running play, the plays
// started and ended, late credits, weights). Scenarios may start as a match.
inline constexpr int kLogVersion = 4;

// Checks that `line` (read by `header`) is a match log's header line ("type": "header", the
// format) of a version this arena reads, and returns that version; fails naming the line and key
// otherwise. Every reader of logs starts with it, so all give the same messages.
int read_log_header_version(const Json& line, JsonReader& header);

// A perceiving team's belief at a frame line's time (world frame), its vision's raw counts of
// the last frame it processed, what its robots did on that frame (empty unless it acts), and
// the detections of every frame it was given since the previous frame line (what its camera
// saw through its vision, before tracking: the SSL export's vision frames).
struct TeamBelief {
  sim::wire::TeamColour team = sim::wire::TeamColour::kYellow;
  stp::tracking::TrackedWorld belief;
  stp::vision::VisionCounts counts;
  std::vector<stp::RobotReport> robots;
  std::optional<PlayLine> plays;  // a team with a playbook
  std::vector<sim::wire::DetectionFrame> detections;
};

// The camera models the teams estimated at setup, by sim::wire::index (none in the detections
// mode, or for a team that does not perceive).
using TeamCalibrations = std::array<std::optional<sim::wire::CameraModel>, 2>;

class MatchLog {
 public:
  explicit MatchLog(LogSink& sink);

  // The first line: format, version, seed, scenario name, who drives each team, the camera
  // models the teams estimated ("calibration", only when one did) and the full resolved config
  // (the perception config as its "perception" key).
  void write_header(std::uint64_t seed, std::string_view scenario, const sim::WorldConfig& config,
                    const PerceptionConfig& perception, const TeamSetups& teams,
                    const TeamCalibrations& calibrations = {});
  // Remembers what a tick delivered, for the next frame line.
  void add_tick(const sim::TickEvents& events);
  // A RefBox character the arena gave the teams itself (the force start of a scenario that
  // starts running), for the next frame line's "delivered".
  void add_delivered(sim::wire::RefereeCommand command) { delivered_.push_back(command); }
  // One frame line: the world now (`truth` is world.truth()), what happened since the previous
  // frame line, and the perceiving teams' beliefs (yellow first; "teams" is left out when there
  // are none).
  void write_frame(const sim::World& world, const sim::WorldTruth& truth,
                   const std::vector<TeamBelief>& beliefs);

  std::int64_t frames() const { return frames_; }
  // SHA-256 of every byte written; call once the log is complete.
  std::string digest() { return hash_.hex_digest(); }

 private:
  void write_line(const Json& line);

  LogSink& sink_;
  Sha256 hash_;
  std::vector<sim::wire::RefereeCommand> delivered_;  // since the previous frame line
  std::size_t events_logged_ = 0;                     // referee events already in a frame line
  std::int64_t frames_ = 0;
};

// "belief", "vision", "detections" only when some frames were given, and "robots" only when
// there are robot reports (an acting team).
Json to_json(const TeamBelief& belief);
// One robot of an acting team: id, tactic, machine, skill, status, aim and target when present,
// note, path and plan when navigating, and the packet sent (docs/log-format.md).
Json to_json(const stp::RobotReport& robot);
Json to_json(const sim::RefereeEvent& event, sim::wire::TickRate rate);
// "running", "stopped", ...
std::string_view phase_name(sim::GamePhase phase);

}  // namespace arena
