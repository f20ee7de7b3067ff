// Fuzz target: the match log readers that render, view and export-ssl use: the header
// (arena/report/log_header.h), a frame of the field picture (log_frame.h) and the line-by-line
// stream (arena/log/log_stream.h).
#include "arena/log/log_stream.h"
#include "arena/report/log_frame.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path log = fuzz::as_file(fuzz::text_of(data, size), "log.jsonl");
  arena::read_log_frame(log, 1);
  try {
    arena::LogStream stream(log);
    arena::LogFrameLine frame;
    for (int i = 0; i < 1000 && stream.next(frame); ++i) {
    }
  } catch (const arena::InputError&) {
  }
  return 0;
}
