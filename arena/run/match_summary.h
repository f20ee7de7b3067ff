// The match summary (DIR/summary.json): what one run of a scenario or match says about itself,
// beside its log (match_log.h); the format is documented, with its version, in
// docs/log-format.md. Its wall times are never part of the log (DESIGN.md section 4).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "arena/io/json_reader.h"
#include "arena/io/team_setup.h"
#include "arena/log/play_log.h"
#include "arena/run/expect.h"
#include "arena/run/game_quality.h"
#include "arena/run/perception_report.h"
#include "arena/run/profile.h"
#include "sim/world.h"
#include "stp/team.h"

namespace arena {

inline constexpr std::string_view kSummaryFormat = "stp-arena-summary";
// Version 2: "teams", "perception" (the error report per perceiving team) and "profile".
// Version 3: a team's value in "teams" may be its team config object. Version 4: "plays" (the
// play records and Tables 9 and 10 per team). "quality" (the game-quality figures judged from
// the truth, game_quality.h) is an added key, so no new version (docs/log-format.md).
inline constexpr int kSummaryVersion = 4;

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
  std::string log_digest;                // SHA-256 of the log's plain bytes, however it is stored
  std::string log_file = "log.jsonl";    // its name in the match's folder (log_compression.h)
  TeamSetups teams;
  std::vector<PerceptionReport> perception;  // one per perceiving team, yellow first
  // Skill transition statistics (Table 11) and loops, per robot, for each acting team.
  std::vector<TeamSkillSummary> skills;
  // Play records and Tables 9 and 10, for each team with a playbook.
  std::vector<TeamPlaySummary> plays;
  GameQuality quality;               // judged from the truth (game_quality.h)
  std::vector<ExpectResult> expect;  // the scenario's expectations, judged (expect.h)
  RunProfile profile;                // wall time by part; never part of the log
  double wall_time_s = 0.0;          // the whole run; never part of the log

  // Simulated seconds per wall second (0 when no wall time was measured).
  double speed_factor() const;
};

Json to_json(const MatchSummary& summary);

}  // namespace arena
