// Scanning an object's members without parsing them; see json_spans.h.
#include "arena/io/json_spans.h"

namespace arena {

namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

std::size_t skip_space(std::string_view text, std::size_t pos) {
  while (pos < text.size() && is_space(text[pos])) ++pos;
  return pos;
}

// The offset just after the string whose opening quote is at `pos`, or npos.
std::size_t skip_string(std::string_view text, std::size_t pos) {
  for (++pos; pos < text.size(); ++pos) {
    if (text[pos] == '\\') {
      ++pos;
    } else if (text[pos] == '"') {
      return pos + 1;
    }
  }
  return std::string_view::npos;
}

// The bytes a scan of a nested value stops at; the rest are skipped by one table look-up each.
struct StopBytes {
  bool stop[256] = {};
  constexpr StopBytes() {
    for (char c : {'"', '{', '}', '[', ']'}) stop[static_cast<unsigned char>(c)] = true;
  }
};
constexpr StopBytes kStops;

// The offset just after the value that starts at `pos`, or npos when it does not end.
std::size_t skip_value(std::string_view text, std::size_t pos) {
  const char first = text[pos];
  if (first == '"') return skip_string(text, pos);
  if (first != '{' && first != '[') {
    while (pos < text.size() && text[pos] != ',' && text[pos] != '}' && text[pos] != ']' &&
           !is_space(text[pos]))
      ++pos;
    return pos;
  }
  // One pass over the bytes: strings are walked inline (keys and names are short), everything
  // else by a table look-up.
  int depth = 0;
  const char* p = text.data() + pos;
  const char* const end = text.data() + text.size();
  while (p != end) {
    const unsigned char c = static_cast<unsigned char>(*p++);
    if (!kStops.stop[c]) continue;
    if (c == '"') {
      while (p < end && *p != '"') p += *p == '\\' ? 2 : 1;
      if (p >= end) return std::string_view::npos;
      ++p;
    } else if (c == '{' || c == '[') {
      ++depth;
    } else if (--depth == 0) {
      return static_cast<std::size_t>(p - text.data());
    }
  }
  return std::string_view::npos;
}

}  // namespace

std::optional<JsonSpanError> object_spans(std::string_view text, std::vector<JsonSpan>& out) {
  out.clear();
  std::size_t pos = skip_space(text, 0);
  if (pos >= text.size() || text[pos] != '{') return JsonSpanError{pos, "expected an object"};
  pos = skip_space(text, pos + 1);
  if (pos < text.size() && text[pos] == '}') {
    pos = skip_space(text, pos + 1);
    if (pos != text.size()) return JsonSpanError{pos, "bytes after the object"};
    return std::nullopt;
  }
  while (true) {
    if (pos >= text.size() || text[pos] != '"') {
      return JsonSpanError{pos, pos >= text.size() ? "the object is cut short" : "expected a key"};
    }
    const std::size_t key_end = skip_string(text, pos);
    if (key_end == std::string_view::npos) return JsonSpanError{pos, "a key is cut short"};
    JsonSpan span;
    span.key = text.substr(pos + 1, key_end - pos - 2);
    pos = skip_space(text, key_end);
    if (pos >= text.size() || text[pos] != ':') return JsonSpanError{pos, "expected ':'"};
    pos = skip_space(text, pos + 1);
    if (pos >= text.size()) return JsonSpanError{pos, "the object is cut short"};
    const std::size_t end = skip_value(text, pos);
    if (end == std::string_view::npos || end == pos)
      return JsonSpanError{pos, "a value is cut short"};
    span.value = text.substr(pos, end - pos);
    span.offset = pos;
    out.push_back(span);
    pos = skip_space(text, end);
    if (pos >= text.size()) return JsonSpanError{pos, "the object is cut short"};
    if (text[pos] == '}') break;
    if (text[pos] != ',') return JsonSpanError{pos, "expected ',' or '}'"};
    pos = skip_space(text, pos + 1);
  }
  pos = skip_space(text, pos + 1);
  if (pos != text.size()) return JsonSpanError{pos, "bytes after the object"};
  return std::nullopt;
}

const JsonSpan* find_span(const std::vector<JsonSpan>& spans, std::string_view key) {
  for (const JsonSpan& s : spans) {
    if (s.key == key) return &s;
  }
  return nullptr;
}

}  // namespace arena
