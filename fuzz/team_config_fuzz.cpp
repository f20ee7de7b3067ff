// Fuzz target: the team config reader (arena/io/team_config_json.h): goalie, pinned tactics,
// playbook path, adaptation rule, navigation and skill parameters.
#include "arena/io/team_config_json.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const arena::Json json = arena::parse_json_text(fuzz::text_of(data, size), "fuzz.json");
    arena::JsonReader reader(json, "fuzz.json");
    arena::read_team_config(reader, sim::WorldConfig{}, sim::wire::TeamColour::kYellow);
  } catch (const arena::InputError&) {
  }
  return 0;
}
