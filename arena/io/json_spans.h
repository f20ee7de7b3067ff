// The members of a JSON object's text as byte spans, found without parsing their values: a
// reader that needs a few members of a long line (a match log's frame line is kilobytes of
// beliefs and robot reports) skips the rest at the speed of a byte scan, then parses only the
// spans it wants with the one JSON parser (json_reader.h). The scan follows strings (with their
// escapes) and brackets; it checks that the object is closed and nothing but white space
// follows, which catches a line cut short, but it does not check what it skips: a value that is
// parsed later is checked then.
#pragma once

#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

namespace arena {

struct JsonSpan {
  std::string_view key;    // the key's text between its quotes, escapes as written
  std::string_view value;  // the value's text, from its first to its last byte
  std::size_t offset = 0;  // of the value in the scanned text
};

// Where and why a scan failed: the byte offset in the scanned text.
struct JsonSpanError {
  std::size_t offset = 0;
  const char* what = "";
};

// The members of the object in `text`, in order, or the first problem: not an object, an
// unterminated string, object or array, a missing ':' or ',', or bytes after the object.
// `out` is cleared first; its capacity is kept, so a reader that reuses it does not allocate.
std::optional<JsonSpanError> object_spans(std::string_view text, std::vector<JsonSpan>& out);

// The member named `key` among `spans`, or nothing.
const JsonSpan* find_span(const std::vector<JsonSpan>& spans, std::string_view key);

}  // namespace arena
