// Who drives a team in a scenario or match (issue 3, section 4): the scenario's "teams" value
// per colour. A small typed value, so that later issues can add team programs read from a team
// config (a file path or an inline object) without changing its users.
//
//   "none"  no team program: nothing is rendered for the team, its robots move only by the
//           scenario's scripted commands.
//   "idle"  a stp::Team with the default stp::TeamConfig (its marker pattern set taken from
//           the match config's camera.patterns, the team's own hardware) that runs its full
//           perception every camera frame (calibration at setup, vision, tracking) and sends
//           no commands; scripted commands still drive its robots.
#pragma once

#include <string_view>

#include "arena/json_reader.h"

namespace arena {

struct TeamSetup {
  enum class Kind { kNone, kIdle };
  Kind kind = Kind::kNone;
  bool operator==(const TeamSetup&) const = default;

  // The team runs a stp::Team (and so a camera and perception).
  bool has_team() const { return kind != Kind::kNone; }
};

// "none" / "idle".
std::string_view to_string(TeamSetup::Kind kind);
Json to_json(const TeamSetup& setup);

// The value at `key` of the reader's object ("none" when absent); throws InputError naming the
// key for anything else.
TeamSetup read_team_setup(JsonReader& reader, std::string_view key);

}  // namespace arena
