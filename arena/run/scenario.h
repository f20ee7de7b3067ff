// A scenario: a short, scripted situation on the field (DESIGN.md section 6), read from JSON
// and run in a sim::World with the match log written as it goes.
//
//   {"name": "straight_kick", "description": "...", "seed": 1, "duration_s": 2,
//    "config": {"radio": {"loss_rate": 0}, "perception": "pixels"},   the match config
//    "ball": {"x": 0, "y": 0, "vx": 0, "vy": 0},       world frame, m and m/s
//    "robots": [{"team": "yellow", "id": 0, "x": -0.3, "y": 0, "theta": 0}],
//    "teams": {"yellow": "idle", "blue": "../playbooks/teams/example_tactics.json"},
//    "events": [{"t": 0.5, "robot": "yellow/0", "command": {"vx": 1, "kick": 3.5}},
//               {"t": 1, "referee": "S"}, {"t": 2, "place_ball": {"x": 0, "y": 0}}]}
//
// Required: name (letters, digits, '_', '-', '.'; it names the output folder) and duration_s.
// Defaults: seed 1, ball at rest on the centre spot, no robots (unlisted robots are absent),
// both teams "none" (team_setup.h), pixel perception (perception_config.h), no events. Robots must
// lie wholly inside the field, ids in [0, robots_per_team), none listed twice, none overlapping;
// the ball inside the field or a goal.
//
// Running: robots and ball are placed, then the game runs as after a force start (and the teams
// are given that 's'), unless an event at t = 0 is a referee command, in which case that command
// sets the game state, or "start" is "match": the referee then runs a whole match from its first
// kickoff ('1'), and the run ends at the first frame after the match's end ('H') or at
// duration_s. Event times are seconds rounded to ticks; the events of a tick are
// applied in file order before the frame line of that tick is written and before the physics
// step that follows. A robot command is a radio packet sent through the team's radio (latency
// and loss apply), re-sent every control period (one camera period) until that robot's next
// command, as a team program would, so the watchdog never stops it. The run ends at the last
// camera frame at or before duration_s, so the log holds floor(duration_s * frame_hz) + 1 frame
// lines (tick 0 included); an event later than that last frame is an error. Teams with a program
// ("idle", or a team config that acts) perceive through their own cameras in a fixed order each
// tick, described in scenario_run.h; an acting team's packets go through its radio, but for the
// robots that have a scripted command (the script drives those).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <variant>
#include <vector>

#include "arena/io/json_reader.h"
#include "arena/io/perception_config.h"
#include "arena/io/team_setup.h"
#include "arena/log/log_sink.h"
#include "arena/run/expect.h"
#include "arena/run/match_summary.h"
#include "sim/world.h"

namespace arena {

struct ScenarioTeams {
  TeamSetup yellow;
  TeamSetup blue;
  const TeamSetup& of(sim::wire::TeamColour team) const {
    return team == sim::wire::TeamColour::kYellow ? yellow : blue;
  }
};

struct BallStart {
  sim::wire::Vec2 pos_m;
  sim::wire::Vec2 vel_mps;  // non-zero: the ball starts sliding, as if just kicked
};

struct RobotStart {
  sim::wire::TeamColour team = sim::wire::TeamColour::kYellow;
  int id = 0;
  sim::wire::Vec2 pos_m;
  double theta_rad = 0.0;
};

// The events a scenario can script.
struct RobotCommand {
  sim::wire::TeamColour team = sim::wire::TeamColour::kYellow;
  sim::wire::RadioPacket packet;  // packet.robot_id is the robot
};
struct RefereeInjection {
  sim::wire::RefereeCommand command = sim::wire::RefereeCommand::kStop;
};
struct BallPlacement {
  BallStart ball;
};

struct ScenarioEvent {
  double t_s = 0.0;
  std::variant<RobotCommand, RefereeInjection, BallPlacement> action;
};

// How the game begins: running as after a force start (the default), or with the referee's whole
// match procedure ('1', the first-half kickoff, halves, the end), the run then ending with the
// match or at duration_s, whichever comes first.
enum class ScenarioStart { kRunning, kMatch };

struct Scenario {
  std::string name;
  std::string description;
  std::uint64_t seed = 1;
  double duration_s = 0.0;
  ScenarioStart start = ScenarioStart::kRunning;  // "start": "running" or "match"
  sim::WorldConfig config;                        // "config" but for its "perception" key
  PerceptionConfig perception;                    // "config.perception"
  BallStart ball;
  std::vector<RobotStart> robots;
  ScenarioTeams teams;
  std::vector<ScenarioEvent> events;
  std::vector<ExpectCriterion> expect;  // what counts as the scenario's behaviour (expect.h)
};

// Reads and validates a scenario file; the error names the file and the key or line:column.
Result<Scenario> load_scenario(const std::filesystem::path& path);
// The same from text; `file` is the name used in messages.
Result<Scenario> parse_scenario(std::string_view text, std::string_view file);

// The tick of the last frame line: duration_s rounded down to a whole camera period (for a
// validated config, whose camera.frame_hz divides physics.physics_hz).
std::int64_t last_frame_tick(const sim::WorldConfig& config, double duration_s);

// Runs a scenario with a seed (scenario_run.h), writing the match log to `log`. No files. The
// wall time of the run and of its parts goes to the summary (wall_time_s, profile and the
// perception reports' timing), never into the log.
MatchSummary run_scenario(const Scenario& scenario, std::uint64_t seed, LogSink& log);

// Runs a scenario into a folder (created if needed): DIR/log.jsonl (DIR/log.jsonl.zst when
// compressed; the summary's log_file names it) and DIR/summary.json. The error names the file
// that failed.
Result<MatchSummary> run_scenario_to_dir(const Scenario& scenario, std::uint64_t seed,
                                         const std::filesystem::path& out_dir,
                                         LogCompression compression = LogCompression::kNone);

}  // namespace arena
