// The team config as JSON (DESIGN.md section 6): what a team plays with, read as
// strictly as the match config (config_json.h). For now it pins tactics to robots, so that the
// tactics of Table 2 run without plays (paper, section 4.1):
//
//   {"goalie": 0,
//    "tactics": {"1": "shoot A",
//                "2": "defend_line {-1400 1150} {-1400 -1150} 1100 1400"}}
//
//   goalie   the robot id that runs `goalie` always, or null for none (default 0); when the
//            match's referee is known (a scenario's team), it must be the referee's goalie id
//            for that colour, or the rules would punish the team's goalie in its defense area
//   tactics  robot id ("0" .. robots_per_team - 1) -> one tactic line of the play language
//            (stp::plays::parse_tactic_line: millimetres and degrees in the team's own frame,
//            attacking +x; a role number such as `pass 2` names the robot with that id). A
//            robot neither pinned nor the goalie runs `stop`. The goalie's id may only be
//            pinned to "goalie".
//
//   parameters  the team's tunables, {"navigation.max_speed_mps": 1.8, ...} (team_parameters.h)
//
// Other keys are unknown keys. The result is a stp::TeamConfig with acts = true and every other
// field at its default; the marker pattern set is not the config's business: the match config gives
// it (perceiving_team.h, team_config_for). Errors are InputErrors naming the file and key path,
// a bad tactic line also its column: "FILE: key 'tactics.2': column 14: expected ...".
#pragma once

#include <filesystem>
#include <optional>

#include "arena/io/json_reader.h"
#include "sim/wire/team_colour.h"
#include "sim/world.h"
#include "stp/team.h"

namespace arena {

// Reads the team config object of `reader` for a match with `world`'s robots_per_team; with a
// colour, the goalie is also checked against that colour's referee goalie id. Throws InputError.
stp::TeamConfig read_team_config(JsonReader& reader, const sim::WorldConfig& world,
                                 std::optional<sim::wire::TeamColour> colour = std::nullopt);

// The same from a file; the errors name the file.
Result<stp::TeamConfig> load_team_config(
    const std::filesystem::path& path, const sim::WorldConfig& world,
    std::optional<sim::wire::TeamColour> colour = std::nullopt);

// The canonical form: {"goalie": id or null, "tactics": {id: line}} with the robots in id order
// and each line as stp::plays::to_string prints it; it reads back to the same config.
Json to_json(const stp::TeamConfig& config);

// The fields a team config file sets are equal (goalie, pinned tactics, acts, playbook,
// adaptation, parameters); the other fields of stp::TeamConfig are not compared (they have no
// key).
bool same_team_config(const stp::TeamConfig& a, const stp::TeamConfig& b);

}  // namespace arena
