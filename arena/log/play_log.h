// The plays of a team with a playbook as the match log and summary write them (paper, section
// 5.4; docs/log-format.md): each play's start and end with its result and the weights after it
// in the frame lines, and the play records with the paper's Tables 9 and 10 in the summary.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "arena/io/json_reader.h"
#include "sim/wire/team_colour.h"
#include "sim/wire/time.h"
#include "stp/plays/play_engine.h"
#include "stp/team.h"

namespace arena {

class JsonWriter;

// What a team with a playbook did with its plays since the previous frame line: the play running
// now, the plays that started and ended (with their results), the earlier plays a referee
// outcome was credited to late (the blame window, play_engine.h), and the weights after these
// changes (only when something changed).
struct PlayLine {
  std::optional<stp::PlayReport> running;
  std::vector<stp::plays::PlayRecord> started;
  std::vector<stp::plays::PlayRecord> ended;
  std::vector<stp::plays::PlayRecord> late_credits;
  std::vector<double> weights;  // by playbook entry; empty when nothing changed
};

// The plays of a team with a playbook over the run: the adaptation rule, every play record in
// order, and the paper's Tables 9 and 10 (play, weight, selections, selection %) at half time
// (when the team heard 'h') and at the end.
struct TeamPlaySummary {
  sim::wire::TeamColour team = sim::wire::TeamColour::kYellow;
  std::string rule;
  std::vector<stp::plays::PlayRecord> history;
  std::optional<std::vector<stp::plays::PlayUsage>> half_time;
  std::vector<stp::plays::PlayUsage> end;
  stp::plays::PlayEngineDiagnostics diagnostics;
};

// What a team's frame lines have told of its plays so far, so that each play record is told once
// as started, once as ended and once as late-credited; and its usage at half time, for the
// summary.
class PlayLogCursor {
 public:
  // The play part of the next frame line: `running` is the team's last report of its play.
  PlayLine next(const stp::plays::PlayEngine& engine,
                const std::optional<stp::PlayReport>& running);
  // Keeps the usage now as the half-time Tables 9 and 10.
  void snapshot_half_time(const stp::plays::PlayEngine& engine) {
    half_time_usage_ = engine.usage();
  }
  TeamPlaySummary summary(const stp::plays::PlayEngine& engine, sim::wire::TeamColour team,
                          const std::string& rule) const;

 private:
  std::size_t started_logged_ = 0;
  std::size_t ended_logged_ = 0;
  std::vector<bool> late_logged_;  // by history index
  std::optional<std::vector<stp::plays::PlayUsage>> half_time_usage_;
};

// The play part of a frame line, streamed into it (match_log.cpp; json_writer.h).
void write_json(JsonWriter& out, const PlayLine& plays);
Json to_json(const stp::plays::PlayRecord& record);
// One row per playbook entry: play, weight, selections, selection %.
Json usage_json(const std::vector<stp::plays::PlayUsage>& usage);
// The rows as the paper prints Tables 9 and 10.
std::string usage_table(const std::vector<stp::plays::PlayUsage>& usage);
Json to_json(const TeamPlaySummary& plays);

}  // namespace arena
