// Reading and writing team configs; see team_config_json.h for the schema and the rules.
#include "arena/io/team_config_json.h"

#include <algorithm>
#include <charconv>
#include <string>
#include <variant>

#include "arena/io/team_parameters.h"
#include "stp/plays/adaptation_rule.h"
#include "stp/plays/language/tactic_line.h"
#include "stp/plays/playbook.h"

namespace arena {

namespace {

std::string id_range(const sim::WorldConfig& world) {
  return "[0, " + std::to_string(world.robots_per_team - 1) +
         "] (config.robots_per_team = " + std::to_string(world.robots_per_team) + ")";
}

// The same wording as a scenario's robot ids, so that both read alike.
void check_id(JsonReader& reader, std::string_view key, int id, const sim::WorldConfig& world) {
  if (id < 0 || id >= world.robots_per_team) {
    reader.fail(key, "robot id must be in " + id_range(world) + ", got " + std::to_string(id));
  }
}

std::optional<int> read_goalie(JsonReader& reader, const sim::WorldConfig& world) {
  std::optional<int> goalie = 0;  // stp::TeamConfig's default
  if (!reader.has("goalie")) return goalie;
  const Json& value = reader.raw("goalie");
  if (value.is_null()) return std::nullopt;
  if (!value.is_number_integer()) {
    reader.fail("goalie", "expected a robot id or null, got " + describe_json(value));
  }
  const bool in_range =
      value.is_number_unsigned() &&
      value.get<std::uint64_t>() < static_cast<std::uint64_t>(world.robots_per_team);
  if (!in_range) {
    reader.fail("goalie", "robot id must be in " + id_range(world) + ", got " + value.dump());
  }
  return static_cast<int>(value.get<std::uint64_t>());
}

// "2" -> 2; only the plain decimal spelling of an id ("02", "+2", " 2" are not ids).
std::optional<int> parse_id(const std::string& key) {
  int id = -1;
  const char* last = key.data() + key.size();
  const auto [ptr, ec] = std::from_chars(key.data(), last, id);
  if (key.empty() || ec != std::errc() || ptr != last || std::to_string(id) != key) {
    return std::nullopt;
  }
  return id;
}

// Role numbers name robots by id while there are no plays (tactic_params.h, RoleRef).
void check_roles(JsonReader& tactics, const std::string& key, int robot,
                 const stp::tactics::TacticSpec& spec, const sim::WorldConfig& world) {
  for (const stp::tactics::TacticParam& p : spec.params) {
    const auto* role = std::get_if<stp::tactics::RoleRef>(&p);
    if (role == nullptr) continue;
    if (role->role < 0 || role->role >= world.robots_per_team) {
      const std::string why = " names no robot: role numbers are robot ids in ";
      tactics.fail(key, "role " + std::to_string(role->role) + why + id_range(world));
    }
    if (role->role == robot) {
      tactics.fail(key, "role " + std::to_string(role->role) + " is robot " +
                            std::to_string(robot) + " itself");
    }
  }
}

std::vector<stp::PinnedTactic> read_tactics(JsonReader& reader, const sim::WorldConfig& world,
                                            std::optional<int> goalie) {
  std::vector<stp::PinnedTactic> pinned;
  if (!reader.has("tactics")) return pinned;
  const Json& value = reader.raw("tactics");
  if (!value.is_object()) {
    reader.fail("tactics",
                "expected an object from robot id to tactic line, got " + describe_json(value));
  }
  JsonReader tactics(value, reader.file(), reader.key_path("tactics"));
  for (auto it = value.begin(); it != value.end(); ++it) {
    const std::string& key = it.key();
    const std::optional<int> id = parse_id(key);
    if (!id) tactics.fail(key, "expected a robot id in " + id_range(world) + " as the key");
    check_id(tactics, key, *id, world);
    const Json& line = tactics.raw(key);
    if (!line.is_string()) {
      tactics.fail(key, "expected a tactic line (a string), got " + describe_json(line));
    }
    const std::string text = line.get<std::string>();
    const stp::plays::TacticParse parse = stp::plays::parse_tactic_line(text);
    if (!parse.spec) {
      const stp::plays::TacticParseError error =
          parse.error.value_or(stp::plays::TacticParseError{1, "not a tactic line"});
      tactics.fail(key, "column " + std::to_string(error.column) + ": " + error.message);
    }
    if (goalie == *id && parse.spec->name != "goalie") {
      tactics.fail(key, "robot " + key +
                            " is the goalie (key 'goalie') and runs \"goalie\", got \"" + text +
                            "\" (make another robot the goalie, or none with null)");
    }
    check_roles(tactics, key, *id, *parse.spec, world);
    pinned.push_back({*id, *parse.spec});
  }
  std::sort(pinned.begin(), pinned.end(),
            [](const stp::PinnedTactic& a, const stp::PinnedTactic& b) {
              return a.robot_id < b.robot_id;
            });
  return pinned;
}

void check_referee_goalie(JsonReader& reader, const sim::WorldConfig& world,
                          sim::wire::TeamColour colour, std::optional<int> goalie) {
  const bool yellow = colour == sim::wire::TeamColour::kYellow;
  const int referee = yellow ? world.referee.goalie_id_yellow : world.referee.goalie_id_blue;
  if (!goalie || *goalie == referee) return;
  reader.fail("goalie", "robot " + std::to_string(*goalie) + " cannot be " +
                            std::string(sim::wire::to_string(colour)) +
                            "'s goalie: the referee takes robot " + std::to_string(referee) +
                            " for it (config.referee.goalie_id_" +
                            std::string(sim::wire::to_string(colour)) + ")");
}

// "playbook": a playbook file relative to the file the config is in (the team config file, or
// the scenario for an inline one). Its first error is reported at the key, with its own file,
// line and column.
std::optional<stp::plays::Playbook> read_playbook(JsonReader& reader) {
  if (!reader.has("playbook")) return std::nullopt;
  std::string relative;
  reader.read("playbook", relative);
  const std::filesystem::path path = std::filesystem::path(reader.file()).parent_path() / relative;
  const stp::plays::PlaybookParse p = stp::plays::load_playbook(path);
  if (!p.playbook) {
    const std::string more =
        p.errors.size() > 1 ? " (and " + std::to_string(p.errors.size() - 1) + " more)" : "";
    reader.fail("playbook", p.errors.front().what() + more);
  }
  return p.playbook;
}

// "adaptation": {"rule": "exp3", "gamma": 0.1}: the rule and its own parameters only.
stp::plays::AdaptationConfig read_adaptation(JsonReader& reader) {
  stp::plays::AdaptationConfig config;
  if (!reader.has("adaptation")) return config;
  JsonReader a = reader.object("adaptation");
  std::string rule = stp::plays::to_string(config.rule);
  a.read("rule", rule);
  const std::optional<stp::plays::RuleKind> kind = stp::plays::rule_kind_from(rule);
  if (!kind)
    a.fail("rule", "expected one of " + stp::plays::rule_kind_names() + ", got \"" + rule + "\"");
  config.rule = *kind;
  for (std::string_view key : stp::plays::rule_param_keys(*kind)) {
    if (!a.has(key)) continue;
    double v = *stp::plays::rule_param(config, key);
    a.read(key, v);
    stp::plays::set_rule_param(config, key, v);
  }
  a.finish();
  if (const std::optional<std::string> bad = config.validate())
    a.fail(bad->substr(0, bad->find(' ')), *bad);
  return config;
}

}  // namespace

stp::TeamConfig read_team_config(JsonReader& reader, const sim::WorldConfig& world,
                                 std::optional<sim::wire::TeamColour> colour) {
  stp::TeamConfig config;
  config.acts = true;
  config.goalie_id = read_goalie(reader, world);
  config.tactics = read_tactics(reader, world, config.goalie_id);
  config.playbook = read_playbook(reader);
  config.plays.adaptation = read_adaptation(reader);
  read_team_parameters(reader, config);
  reader.finish();
  if (colour) check_referee_goalie(reader, world, *colour, config.goalie_id);
  return config;
}

Result<stp::TeamConfig> load_team_config(const std::filesystem::path& path,
                                         const sim::WorldConfig& world,
                                         std::optional<sim::wire::TeamColour> colour) {
  try {
    const Json json = parse_json_file(path);
    JsonReader reader(json, path.string());
    return read_team_config(reader, world, colour);
  } catch (const InputError& e) {
    return e;
  }
}

Json to_json(const stp::TeamConfig& config) {
  Json j = Json::object();
  j["goalie"] = config.goalie_id ? Json(*config.goalie_id) : Json(nullptr);
  Json tactics = Json::object();
  for (const stp::PinnedTactic& p : config.tactics) {
    tactics[std::to_string(p.robot_id)] = stp::plays::to_string(p.spec);
  }
  j["tactics"] = std::move(tactics);
  // Only the tuned parameters, and only when there are some: a default config prints as before.
  if (Json params = parameters_json(config); !params.empty()) j["parameters"] = std::move(params);
  if (!config.playbook) return j;  // adaptation only matters to a team with plays
  j["playbook"] = config.playbook->name;
  Json adaptation = {{"rule", stp::plays::to_string(config.plays.adaptation.rule)}};
  for (std::string_view key : stp::plays::rule_param_keys(config.plays.adaptation.rule))
    adaptation[std::string(key)] = *stp::plays::rule_param(config.plays.adaptation, key);
  j["adaptation"] = std::move(adaptation);
  return j;
}

bool same_team_config(const stp::TeamConfig& a, const stp::TeamConfig& b) {
  return a.goalie_id == b.goalie_id && a.tactics == b.tactics && a.acts == b.acts &&
         a.playbook == b.playbook && a.plays.adaptation == b.plays.adaptation &&
         same_parameters(a, b);
}

}  // namespace arena
