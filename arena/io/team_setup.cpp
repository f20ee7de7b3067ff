// Reading and writing the team setup of a scenario; see team_setup.h.
#include "arena/io/team_setup.h"

#include <filesystem>

#include "arena/io/team_config_json.h"

namespace arena {

namespace {

constexpr std::string_view kExpected =
    "expected \"none\", \"idle\", a team config file or a team config object";

TeamSetup from_file(JsonReader& reader, std::string_view key, const std::string& name,
                    const sim::WorldConfig& world, sim::wire::TeamColour colour) {
  const std::filesystem::path scenario_dir = std::filesystem::path(reader.file()).parent_path();
  const std::filesystem::path path = (scenario_dir / name).lexically_normal();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    reader.fail(key, "cannot open team config file '" + path.string() + "' (" +
                         std::string(kExpected) + ")");
  }
  Result<stp::TeamConfig> config = load_team_config(path, world, colour);
  if (!config.ok()) throw config.error();
  return TeamSetup{TeamSetup::Kind::kStp, std::move(config.value()), path.string()};
}

}  // namespace

bool TeamSetup::operator==(const TeamSetup& other) const {
  return kind == other.kind && same_team_config(config, other.config);
}

std::string_view to_string(TeamSetup::Kind kind) {
  switch (kind) {
    case TeamSetup::Kind::kNone:
      return "none";
    case TeamSetup::Kind::kIdle:
      return "idle";
    case TeamSetup::Kind::kStp:
      return "stp";
  }
  return "none";
}

Json to_json(const TeamSetup& setup) {
  if (setup.kind == TeamSetup::Kind::kStp) return to_json(setup.config);
  return std::string(to_string(setup.kind));
}

TeamSetup read_team_setup(JsonReader& reader, std::string_view key, const sim::WorldConfig& world,
                          sim::wire::TeamColour colour) {
  TeamSetup setup;
  if (!reader.has(key)) return setup;
  const Json& value = reader.raw(key);
  if (value.is_object()) {
    JsonReader inline_config(value, reader.file(), reader.key_path(key));
    return TeamSetup{TeamSetup::Kind::kStp, read_team_config(inline_config, world, colour), ""};
  }
  if (!value.is_string())
    reader.fail(key, std::string(kExpected) + ", got " + describe_json(value));
  const std::string text = value.get<std::string>();
  if (text == "none") return setup;
  if (text == "idle") return TeamSetup{TeamSetup::Kind::kIdle, {}, ""};
  return from_file(reader, key, text, world, colour);
}

Json to_json(const TeamSetups& teams) {
  Json j = Json::object();
  for (sim::wire::TeamColour team : sim::wire::kBothTeams) {
    j[std::string(sim::wire::to_string(team))] = to_json(teams[sim::wire::index(team)]);
  }
  return j;
}

}  // namespace arena
