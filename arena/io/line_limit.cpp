// The line length limit of logs and journals; see line_limit.h.
#include "arena/io/line_limit.h"

#include <array>

#include "arena/io/json_reader.h"

namespace arena {

std::string line_too_long(std::size_t limit) {
  std::string text = "the line is longer than the limit of " + std::to_string(limit) + " bytes";
  if (limit >= (std::size_t{1} << 20)) text += " (" + std::to_string(limit >> 20) + " MiB)";
  return text;
}

bool read_line(std::istream& in, std::string& line, const std::string& where, std::int64_t number,
               std::size_t limit) {
  line.clear();
  // istream::getline into a buffer stops at the buffer's end (failbit) instead of growing, so
  // a line is read chunk by chunk and its length checked after each one.
  std::array<char, 1 << 14> chunk;
  while (true) {
    in.getline(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    const auto got = static_cast<std::size_t>(in.gcount());
    const bool full = in.fail() && !in.eof() && got == chunk.size() - 1;
    if (in.fail() && !full) {  // the stream ended before this chunk
      if (line.empty()) return false;
      in.clear(in.rdstate() & ~std::ios::failbit);  // as std::getline: a last line, eofbit only
      return true;
    }
    // A '\n' was extracted (and counted by gcount) unless the stream ended or the chunk filled.
    line.append(chunk.data(), got - (full || in.eof() ? 0 : 1));
    if (line.size() > limit) {
      throw InputError(where + ":" + std::to_string(number) + ": " + line_too_long(limit));
    }
    if (!full) return true;
    in.clear(in.rdstate() & ~std::ios::failbit);
  }
}

}  // namespace arena
