// Fuzz target: one tactic line with its parameters (stp/plays/language/tactic_line.h; Table 2).
#include "fuzz_input.h"
#include "stp/plays/language/tactic_line.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  stp::plays::parse_tactic_line(fuzz::text_of(data, size));
  return 0;
}
