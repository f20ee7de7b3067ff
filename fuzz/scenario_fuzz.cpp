// Fuzz target: the scenario reader (arena/run/scenario.h), with the match config, team configs
// and events a scenario holds.
#include "arena/run/scenario.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  arena::parse_scenario(fuzz::text_of(data, size), "fuzz.json");
  return 0;
}
