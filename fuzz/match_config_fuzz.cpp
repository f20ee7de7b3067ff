// Fuzz target: the match config reader (arena/io/config_json.h): every key of sim::WorldConfig
// with its bounds, and the whole-config validation.
#include "arena/io/config_json.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const arena::Json json = arena::parse_json_text(fuzz::text_of(data, size), "fuzz.json");
    arena::JsonReader reader(json, "fuzz.json");
    sim::WorldConfig config;
    arena::from_json(reader, config);
  } catch (const arena::InputError&) {
  }
  return 0;
}
