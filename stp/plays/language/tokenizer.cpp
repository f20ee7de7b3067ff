// The play language's tokenizer; see tokenizer.h.
#include "stp/plays/language/tokenizer.h"

#include <charconv>
#include <cmath>

namespace stp::plays {

std::vector<Token> tokenize(std::string_view line, std::size_t from, TokenRules rules) {
  const auto blank = [&](char c) {
    return c == ' ' || c == '\t' || c == '\r' || (rules.comma_is_blank && c == ',');
  };
  const auto brace = [](char c) { return c == '{' || c == '}'; };
  std::vector<Token> out;
  std::size_t i = from;
  while (i < line.size()) {
    const char c = line[i];
    if (blank(c)) {
      ++i;
    } else if (brace(c) || (rules.bang_is_token && c == '!')) {
      out.push_back({std::string(1, c), static_cast<int>(i) + 1});
      ++i;
    } else {
      const std::size_t start = i;
      while (i < line.size() && !blank(line[i]) && !brace(line[i])) ++i;
      out.push_back({std::string(line.substr(start, i - start)), static_cast<int>(start) + 1});
    }
  }
  return out;
}

bool parse_number(std::string_view text, double& out) {
  const char* first = text.data();
  const char* last = first + text.size();
  if (first != last && *first == '+') ++first;
  const auto [ptr, ec] = std::from_chars(first, last, out);
  return ec == std::errc() && ptr == last && std::isfinite(out);
}

bool parse_int(std::string_view text, int& out) {
  double v = 0.0;
  if (!parse_number(text, v) || v != std::floor(v) || std::abs(v) > 1e6) return false;
  out = static_cast<int>(v);
  return true;
}

}  // namespace stp::plays
