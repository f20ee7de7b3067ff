// Fuzz target: the journal reader that --resume and merge use (arena/batch/journal.h).
#include "arena/batch/journal.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  arena::parse_journal(fuzz::text_of(data, size), "fuzz.jsonl");
  return 0;
}
