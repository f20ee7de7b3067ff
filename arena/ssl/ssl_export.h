// `arena export-ssl`: a match log (docs/log-format.md) written as an SSL log file
// (ssl_log_file.h) that the SSL community's log players, viewers and analysis tools read. The
// log is streamed: one frame line at a time is read, turned into its records and written, so
// memory stays flat in the match's length. Nothing is simulated again: everything comes from the
// log (the truth, the detections each team's vision made of each camera frame, the camera
// models the teams estimated, the RefBox characters delivered). docs/ssl-export.md says what
// each record holds.
//
// Records, in order of receive time:
//   - a geometry packet (vision, type 4) at the first frame line and then every
//     `geometry_period_s`: the field and one calibration per exported camera;
//   - a detection frame (vision, type 4) per camera frame of each exported team's camera
//     (camera id 0 is yellow's camera, 1 blue's), received when it was sent: with the vision
//     source, each frame the team's vision processed, sent at capture + the vision latency;
//     with the truth source, the truth at every camera tick, sent at once;
//   - a referee message (type 3) for each RefBox character that changed it, and every
//     `referee_period_s` in between, as the game controller repeats its state.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>

#include "sim/wire/team_colour.h"

namespace arena::ssl {

enum class Source { kVision, kTruth };

struct ExportOptions {
  std::filesystem::path log;
  std::filesystem::path out;  // ".gz": gzip-compressed
  Source source = Source::kVision;
  std::optional<sim::wire::TeamColour> team;  // one team's camera; both when unset
  double geometry_period_s = 1.0;
  double referee_period_s = 0.1;  // the game controller's 10 Hz
};

struct ExportCounts {
  std::int64_t frame_lines = 0;
  std::array<std::int64_t, 2> detection_frames{};  // by camera id
  std::int64_t geometry_packets = 0;
  std::int64_t referee_messages = 0;
  std::int64_t records = 0;
  double duration_s = 0.0;  // of the match: the last frame line's time
};

// Writes the file (as .NAME.part beside it, renamed when complete: a failed export leaves an
// existing file of that name as it was); throws InputError naming the file (and line) for a log
// that cannot be read or exported, or an output that cannot be written.
ExportCounts export_ssl(const ExportOptions& options);

}  // namespace arena::ssl
