// Reading and writing the team setup of a scenario; see team_setup.h.
#include "arena/team_setup.h"

#include <array>
#include <string>

namespace arena {

namespace {

constexpr std::array<TeamSetup::Kind, 2> kKinds = {TeamSetup::Kind::kNone, TeamSetup::Kind::kIdle};

}  // namespace

std::string_view to_string(TeamSetup::Kind kind) {
  switch (kind) {
    case TeamSetup::Kind::kNone:
      return "none";
    case TeamSetup::Kind::kIdle:
      return "idle";
  }
  return "none";
}

Json to_json(const TeamSetup& setup) {
  return std::string(to_string(setup.kind));
}

TeamSetup read_team_setup(JsonReader& reader, std::string_view key) {
  TeamSetup setup;
  if (!reader.has(key)) return setup;
  const Json& value = reader.raw(key);
  if (value.is_string()) {
    for (TeamSetup::Kind kind : kKinds) {
      if (value.get<std::string>() == to_string(kind)) return TeamSetup{kind};
    }
  }
  reader.fail(key, "expected \"none\" or \"idle\", got " + describe_json(value));
}

}  // namespace arena
