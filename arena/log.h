// The match log (DIR/log.jsonl) and the match summary (DIR/summary.json); the format is
// documented, with its version, in docs/log-format.md.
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
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include "arena/game_quality.h"
#include "arena/json_reader.h"
#include "arena/perception_config.h"
#include "arena/perception_report.h"
#include "arena/play_log.h"
#include "arena/profile.h"
#include "arena/sha256.h"
#include "arena/team_setup.h"
#include "sim/world.h"
#include "stp/team.h"
#include "stp/tracking/tracked_world.h"
#include "stp/vision/vision.h"

namespace arena {

inline constexpr std::string_view kLogFormat = "stp-arena-log";
// Version 2: the header's config gains "perception" and the header "teams"; frame lines gain
// "teams" (each perceiving team's belief and vision counts). Summary version 2: "teams",
// "perception" (the error report per perceiving team) and "profile".
// Version 3 (issue 4): a team's value in "teams" (header and summary) may be its team config
// object; an acting team's entry in a frame line gains "robots" (tactic, skill, debug targets,
// path and packet of each robot).
// Version 4 (issue 5): a team with a playbook gains "plays" in frame lines (the running play,
// the plays started and ended, late credits, weights); the summary gains "plays" (the play
// records and Tables 9 and 10 per team). Scenarios may start as a match.
// Issue 12 added the summary's "quality" (the game-quality figures judged from the truth,
// game_quality.h): an added key, so no new version (docs/log-format.md).
inline constexpr int kLogVersion = 4;
inline constexpr std::string_view kSummaryFormat = "stp-arena-summary";
inline constexpr int kSummaryVersion = 4;

// Where the lines of a log go.
class LogSink {
 public:
  virtual ~LogSink() = default;
  virtual void write(std::string_view bytes) = 0;
};

// Keeps the log in memory (tests, digests without files).
class StringLogSink : public LogSink {
 public:
  void write(std::string_view bytes) override { text_ += bytes; }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

// Writes the log to a file; ok() tells whether every write so far succeeded (the file opened,
// and no batch handed to it failed).
class FileLogSink : public LogSink {
 public:
  explicit FileLogSink(const std::filesystem::path& path);
  ~FileLogSink() override;  // writes what is still pending when close() was not called
  FileLogSink(const FileLogSink&) = delete;
  FileLogSink& operator=(const FileLogSink&) = delete;
  void write(std::string_view bytes) override;
  bool ok() const { return static_cast<bool>(out_); }
  // Writes what is pending, flushes and closes; false when anything failed.
  bool close();

 private:
  void write_pending();

  // Lines not yet handed to the stream, written in batches of about 256 kB: std::ofstream
  // passes every write of 1 kB or more straight to the system, so a frame line of acting teams
  // was a writev(2) of its own.
  std::string pending_;
  std::ofstream out_;
};

// `v` rounded to 1e-6, with -0 written as 0: the precision of every float in the log.
double round_for_log(double v);

// Discards the lines (a run whose log nobody reads, e.g. `arena frame`); the digest is still
// computed.
class NullLogSink : public LogSink {
 public:
  void write(std::string_view) override {}
};

// Who drives each team, by wire::index(team).
using TeamSetups = std::array<TeamSetup, 2>;

// A perceiving team's belief at a frame line's time (world frame), its vision's raw counts of
// the last frame it processed, and what its robots did on that frame (empty unless it acts).
struct TeamBelief {
  sim::wire::TeamColour team = sim::wire::TeamColour::kYellow;
  stp::tracking::TrackedWorld belief;
  stp::vision::VisionCounts counts;
  std::vector<stp::RobotReport> robots;
  std::optional<PlayLine> plays;  // a team with a playbook
};

class MatchLog {
 public:
  explicit MatchLog(LogSink& sink);

  // The first line: format, version, seed, scenario name, who drives each team and the full
  // resolved config (the perception config as its "perception" key).
  void write_header(std::uint64_t seed, std::string_view scenario, const sim::WorldConfig& config,
                    const PerceptionConfig& perception, const TeamSetups& teams);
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

// What summary.json says about one run.
struct TeamSkillSummary {
  sim::wire::TeamColour team = sim::wire::TeamColour::kYellow;
  std::vector<stp::RobotSkillStats> robots;
};

struct MatchSummary {
  std::string scenario;
  std::string description;
  std::uint64_t seed = 0;
  double duration_s = 0.0;
  sim::wire::TickRate rate;  // of the physics, to give event times in seconds
  std::int64_t ticks = 0;
  std::int64_t frames = 0;
  sim::Score score;
  std::vector<sim::RefereeEvent> referee_events;
  std::array<sim::RadioStats, 2> radio;  // by wire::index(team)
  std::string log_digest;
  TeamSetups teams;
  std::vector<PerceptionReport> perception;  // one per perceiving team, yellow first
  // Skill transition statistics (Table 11) and loops, per robot, for each acting team.
  std::vector<TeamSkillSummary> skills;
  // Play records and Tables 9 and 10, for each team with a playbook.
  std::vector<TeamPlaySummary> plays;
  GameQuality quality;       // judged from the truth (game_quality.h)
  RunProfile profile;        // wall time by part; never part of the log
  double wall_time_s = 0.0;  // the whole run; never part of the log

  // Simulated seconds per wall second (0 when no wall time was measured).
  double speed_factor() const;
};

// The config as the log header writes it: sim::WorldConfig's fields and "perception".
Json to_json(const sim::WorldConfig& config, const PerceptionConfig& perception);
// "belief", "vision", and "robots" only when there are robot reports (an acting team).
Json to_json(const TeamBelief& belief);
// One robot of an acting team: id, tactic, machine, skill, status, aim and target when present,
// note, path and plan when navigating, and the packet sent (docs/log-format.md).
Json to_json(const stp::RobotReport& robot);
Json to_json(const RunProfile& profile);
Json to_json(const MatchSummary& summary);
Json to_json(const sim::RefereeEvent& event, sim::wire::TickRate rate);
// "running", "stopped", ...
std::string_view phase_name(sim::GamePhase phase);

}  // namespace arena
