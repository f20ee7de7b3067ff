// The one limit on the length of a line of a match log or a tournament journal, and the line
// reader that keeps it (DESIGN.md section 6: the outputs read back, and bad input never crashes).
//
// A log or journal with one endless line (a damaged file, /dev/zero's bytes written into a
// regular file) must end with a message, not with the whole line in memory. The limit is 1 MiB:
// the longest line the arena writes is a frame line of a 5-on-5 match with both teams' beliefs,
// about 8.3 KB on the pixel path (a header about 4.6 KB, a journal line about 3.4 KB), so the
// limit leaves more than a hundredfold margin for larger configs and longer event lists while a
// reader holds at most 1 MiB of a bad line.
#pragma once

#include <cstddef>
#include <cstdint>
#include <istream>
#include <string>

namespace arena {

inline constexpr std::size_t kMaxLineBytes = std::size_t{1} << 20;

// "the line is longer than the limit of 1048576 bytes (1 MiB)".
std::string line_too_long(std::size_t limit = kMaxLineBytes);

// Reads the next line of `in` into `line`, without its '\n' (the last line may lack one);
// false at the end of the stream, as std::getline. A line longer than `limit` throws InputError
// "WHERE:NUMBER: the line is longer than ...", having read at most `limit` plus one chunk of
// it, so the rest of the line is never read into memory.
bool read_line(std::istream& in, std::string& line, const std::string& where, std::int64_t number,
               std::size_t limit = kMaxLineBytes);

}  // namespace arena
