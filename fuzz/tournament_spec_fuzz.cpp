// Fuzz target: the tournament spec reader (arena/batch/tournament_spec.h): teams, pairings,
// seeds, the match config, and the seed-list and shard forms of the command line.
#include "arena/batch/tournament_spec.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = fuzz::text_of(data, size);
  arena::parse_tournament_spec(text, "fuzz.json", "/nonexistent");
  arena::parse_seed_list(text);
  arena::parse_shard(text);
  return 0;
}
