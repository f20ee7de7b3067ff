// The match log (docs/log-format.md) read back one frame line at a time, for tools that walk a
// whole match (the SSL export) and must keep their memory flat in its length: the header gives
// the resolved config, who drove each team and the camera models the teams estimated; each
// frame line gives its time, the true ball and robots, the referee's state, the RefBox
// characters delivered since the line before, and each perceiving team's detections.
//
// A frame line is kilobytes, most of it beliefs and robot reports that these tools do not need:
// its members are found by a byte scan (io/json_spans.h) and only the members read here are
// parsed. Every problem is an InputError that names the file and the line, as a compiler does:
// "LOG:7: the line is cut short (the log is truncated or corrupt)", "LOG:9: key 'ball.x':
// missing", "LOG:3:41: syntax error ...". Readers of the log ignore keys they do not know.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "arena/io/json_spans.h"
#include "arena/io/perception_config.h"
#include "arena/log/log_input.h"
#include "arena/log/match_log.h"
#include "sim/wire/detection_frame.h"
#include "sim/world.h"

namespace arena {

// The header as this stream reads it: beyond report/log_header.h's (which `arena render` and
// `arena view` read), the perception config and the camera models the teams estimated.
struct LogStreamHeader {
  int version = 0;
  std::uint64_t seed = 0;
  std::string scenario;
  sim::WorldConfig config;
  PerceptionConfig perception;
  // Per team (sim::wire::index): "none", "idle", or for a team that acts its playbook's name
  // ("tactics" when it plays pinned tactics, as report/log_header.h names it).
  std::array<std::string, 2> teams;
  std::array<bool, 2> perceives{};  // "idle" or acting
  // The header's value per team as written: "none", "idle" or the team config's canonical form.
  std::array<Json, 2> setups{"none", "none"};
  TeamCalibrations calibrations;
};

struct LoggedRobot {
  sim::wire::TeamColour team = sim::wire::TeamColour::kYellow;
  int id = 0;
  sim::wire::Vec2 pos_m;
  double theta_rad = 0.0;
};

struct LogFrameLine {
  std::int64_t line = 0;  // in the file, from 1 (the header)
  std::int64_t tick = 0;
  double t_s = 0.0;
  sim::wire::Vec2 ball_m;
  std::vector<LoggedRobot> robots;
  std::optional<char> referee;  // the last RefBox character issued
  std::string phase;
  sim::Score score;
  std::string delivered;  // RefBox characters delivered since the previous line, in order
  // The camera frames each team was given since the previous line (empty for a team that
  // does not perceive, and for a log written before the log carried them).
  std::array<std::vector<sim::wire::DetectionFrame>, 2> detections;
};

// Which of a frame line's larger parts to read: parsing is most of a reader's time, so what
// is not asked for is only scanned (and left empty).
struct LogParts {
  bool robots = true;
  std::array<bool, 2> detections{true, true};  // by sim::wire::index
};

class LogStream {
 public:
  // Opens the log, plain or compressed (log_input.h), and reads its header; throws InputError.
  explicit LogStream(const std::filesystem::path& path);

  const LogStreamHeader& header() const { return header_; }
  // Reads the next frame line into `frame` (reusing its buffers); false at the end of the log.
  // Throws InputError for a line that is not a frame line of the format.
  bool next(LogFrameLine& frame, const LogParts& parts = {});
  // The text of the frame line next() read last, for a reader of members this stream does not
  // read (its scan is io/json_spans.h; the spans' offsets are columns less one).
  const std::string& text() const { return text_; }

 private:
  std::filesystem::path path_;
  LogInput in_;  // plain or compressed
  std::int64_t line_ = 0;
  std::string text_;
  std::vector<JsonSpan> spans_;  // of the line, of its "teams", of one team's entry
  std::vector<JsonSpan> team_spans_;
  std::vector<JsonSpan> part_spans_;
  LogStreamHeader header_;
};

}  // namespace arena
