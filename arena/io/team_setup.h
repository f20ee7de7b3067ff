// Who drives a team in a scenario or match: the scenario's "teams"
// value per colour.
//
//   "none"   no team program: nothing is rendered for the team, its robots move only by the
//            scenario's scripted commands.
//   "idle"   a stp::Team with the default stp::TeamConfig that runs its full perception every
//            camera frame (calibration at setup, vision, tracking) and sends no commands;
//            scripted commands still drive its robots.
//   "PATH"   any other string: a team config file (team_config_json.h), relative to the
//            scenario file's folder; the team perceives like an idle team and acts: its goalie
//            and pinned tactics run through skills and navigation and it sends radio packets.
//   {...}    the same team config written inline.
//
// In every case with a team, its marker pattern set comes from the match config's
// camera.patterns (the team's own hardware; perceiving_team.h, team_config_for).
#pragma once

#include <array>
#include <string>
#include <string_view>

#include "arena/io/json_reader.h"
#include "sim/wire/team_colour.h"
#include "sim/world.h"
#include "stp/team.h"

namespace arena {

struct TeamSetup {
  enum class Kind { kNone, kIdle, kStp };
  Kind kind = Kind::kNone;
  stp::TeamConfig config;  // kStp: the team config as read (acts = true); otherwise the default
  std::string source;      // kStp: the team config file as opened, "" when inline (messages only)

  // Same kind and the same team config (same_team_config); the source is not compared: a file
  // and the same object inline set up the same team.
  bool operator==(const TeamSetup& other) const;

  // The team runs a stp::Team (and so a camera and perception).
  bool has_team() const { return kind != Kind::kNone; }
  // The team sends radio packets of its own.
  bool acts() const { return kind == Kind::kStp; }
};

// "none" / "idle" / "stp".
std::string_view to_string(TeamSetup::Kind kind);
// "none", "idle", or the team config in canonical form (team_config_json.h), so that a log
// header says what ran whether the config came from a file or inline. The source path is left
// out: it depends on where the program was started, and the log must not.
Json to_json(const TeamSetup& setup);

// Who drives each team, by wire::index(team).
using TeamSetups = std::array<TeamSetup, 2>;

// {"yellow": ..., "blue": ...}, each as to_json(TeamSetup) writes it.
Json to_json(const TeamSetups& teams);

// The value at `key` of the reader's object ("none" when absent) for the team of `colour` in a
// match with `world`; a path is taken relative to the folder of the reader's file. Throws
// InputError naming the key, or the team config file and its key.
TeamSetup read_team_setup(JsonReader& reader, std::string_view key, const sim::WorldConfig& world,
                          sim::wire::TeamColour colour);

}  // namespace arena
