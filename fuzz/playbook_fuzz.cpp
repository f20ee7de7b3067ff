// Fuzz target: the playbook loader (stp/plays/playbook.h), both forms: `weight play` lines of a
// .playbook and the CMDragons'02 `weight<TAB>stem` lines of a .plb, the plays they name missing.
#include "fuzz_input.h"
#include "stp/plays/playbook.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = fuzz::text_of(data, size);
  const bool plb = size > 0 && (data[0] & 1);
  const stp::plays::PlaybookParse p =
      stp::plays::load_playbook(fuzz::as_file(text, plb ? "fuzz.plb" : "fuzz.playbook"));
  if (p.playbook && !p.errors.empty()) __builtin_trap();
  return 0;
}
