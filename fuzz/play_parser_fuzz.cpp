// Fuzz target: the play language's parser (stp/plays/language/play_parser.h; paper, Tables 5, 7
// and 8, and the CMDragons'02 dialect), with every tactic line and predicate it reads.
#include "fuzz_input.h"
#include "stp/plays/language/play_parser.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const stp::plays::PlayParse p = stp::plays::parse_play(fuzz::text_of(data, size), "fuzz.play");
  if (p.play && !p.errors.empty()) __builtin_trap();  // a play comes with no errors, or none
  return 0;
}
