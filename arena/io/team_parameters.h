// The tunables of a team config's "parameters" object (issue: parameter sweeps; paper, section
// 6.3: choosing skill and tactic parameters by hand is "a difficult and tedious process"). A plain
// constant table: each row names one field of stp::TeamConfig (skills, tactics, predicates'
// hysteresis, navigation and motion control) by a dotted key, with its unit, allowed range and
// meaning; its default is that field's in a default stp::TeamConfig, so the table cannot drift
// from the code. The file is read once into the config structs; nothing looks a key up at run
// time.
//
//   "parameters": {"navigation.max_speed_mps": 1.8, "tactics.shoot.threshold": 0.4}
//
// Unknown keys and values outside their range are InputErrors naming the file, the key and the
// range. Hysteresis pairs (an enter threshold below its leave threshold) are checked after
// every key is read. docs/team-config.md lists the table (parameters_markdown), and a test
// keeps the two alike.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "arena/io/bounds.h"
#include "arena/io/json_reader.h"
#include "stp/team.h"

namespace arena {

struct TeamParameter {
  std::string_view key;   // "navigation.max_speed_mps"
  std::string_view unit;  // "m/s"; "1" for a plain number
  bounds::Range range;
  double& (*field)(stp::TeamConfig& config);
  std::string_view meaning;
};

// Every tunable, grouped by module (skills, tactics, predicates, navigation, control).
std::span<const TeamParameter> team_parameters();
const TeamParameter* find_team_parameter(std::string_view key);

double parameter_value(const stp::TeamConfig& config, const TeamParameter& p);
double parameter_default(const TeamParameter& p);

// Reads the object at the reader's key "parameters" into `config` (absent: nothing changes).
// Throws InputError.
void read_team_parameters(JsonReader& reader, stp::TeamConfig& config);

// Sets one parameter, with its range and then the hysteresis pairs checked; the message names
// the key ("navigation.max_speed_mps: must be in (0, 10], got 12"). Used by sweeps.
std::optional<std::string> set_team_parameter(stp::TeamConfig& config, std::string_view key,
                                              double value);
// The first hysteresis pair the config breaks, as a message naming both keys.
std::optional<std::string> check_parameter_order(const stp::TeamConfig& config);

// The parameters whose value differs from the default, in table order (the canonical form of
// the "parameters" object; empty for a default config, so nothing changes in logs).
Json parameters_json(const stp::TeamConfig& config);
// Every parameter equal in both configs.
bool same_parameters(const stp::TeamConfig& a, const stp::TeamConfig& b);

// The table as docs/team-config.md shows it: | key | unit | default | range | meaning |.
std::string parameters_markdown();

}  // namespace arena
