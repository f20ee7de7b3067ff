// The streaming JSON writer of the match log; see json_writer.h. Each rule below is the one of
// nlohmann's serializer (nlohmann/detail/output/serializer.hpp, version 3.11), which the log's
// bytes were first written with.
#include "arena/io/json_writer.h"

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>

namespace arena {

namespace {

// Bytes a string holds as they are: printable ASCII but for the quote and the backslash.
constexpr std::array<bool, 256> kPlain = [] {
  std::array<bool, 256> plain{};
  for (int c = 0x20; c < 0x80; ++c) plain[static_cast<std::size_t>(c)] = c != '"' && c != '\\';
  return plain;
}();

bool all_plain(std::string_view s) {
  for (char c : s) {
    if (!kPlain[static_cast<unsigned char>(c)]) return false;
  }
  return true;
}

// Whether `s` is well-formed UTF-8 (Unicode Table 3-7: no overlong forms, no surrogates,
// nothing past U+10FFFF), the strings nlohmann's UTF-8 decoder accepts.
bool valid_utf8(std::string_view s) {
  const auto* p = reinterpret_cast<const unsigned char*>(s.data());
  const auto* end = p + s.size();
  auto continuation = [&](const unsigned char* q, unsigned char lo, unsigned char hi) {
    return q < end && *q >= lo && *q <= hi;
  };
  while (p < end) {
    const unsigned char c = *p;
    if (c < 0x80) {
      ++p;
      continue;
    }
    int extra = 0;
    unsigned char lo = 0x80, hi = 0xBF;  // the range of the first continuation byte
    if (c >= 0xC2 && c <= 0xDF) {
      extra = 1;
    } else if (c >= 0xE0 && c <= 0xEF) {
      extra = 2;
      if (c == 0xE0) lo = 0xA0;  // overlong below U+0800
      if (c == 0xED) hi = 0x9F;  // surrogates U+D800..U+DFFF
    } else if (c >= 0xF0 && c <= 0xF4) {
      extra = 3;
      if (c == 0xF0) lo = 0x90;  // overlong below U+10000
      if (c == 0xF4) hi = 0x8F;  // past U+10FFFF
    } else {
      return false;  // a continuation byte first, C0, C1 or F5..FF
    }
    if (!continuation(p + 1, lo, hi)) return false;
    for (int i = 2; i <= extra; ++i) {
      if (!continuation(p + i, 0x80, 0xBF)) return false;
    }
    p += 1 + extra;
  }
  return true;
}

// `s` escaped as dump() escapes it, quotes included, from `p` (room for 6 bytes a byte and 2);
// `s` is valid UTF-8. Returns the end.
char* put_escaped(char* p, std::string_view s) {
  *p++ = '"';
  for (char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c >= 0x20 && c != '"' && c != '\\') {
      *p++ = ch;  // copied as is, UTF-8 included
      continue;
    }
    *p++ = '\\';
    switch (c) {
      case '"':
        *p++ = '"';
        break;
      case '\\':
        *p++ = '\\';
        break;
      case '\b':
        *p++ = 'b';
        break;
      case '\f':
        *p++ = 'f';
        break;
      case '\n':
        *p++ = 'n';
        break;
      case '\r':
        *p++ = 'r';
        break;
      case '\t':
        *p++ = 't';
        break;
      default: {
        // Other control characters as \u00xx with lower-case hex digits, as dump() writes them.
        static constexpr char kHex[] = "0123456789abcdef";
        *p++ = 'u';
        *p++ = '0';
        *p++ = '0';
        *p++ = kHex[c >> 4];
        *p++ = kHex[c & 0xF];
        break;
      }
    }
  }
  *p++ = '"';
  return p;
}

// A double the log rounded to 1e-6 (1e-4 <= v < 1e9), written from `p` as nlohmann writes it,
// without running Grisu2; nullptr when that cannot be shown, and then the caller runs it.
//
// Why the bytes are the same: v is the double nearest to c = N / 10^6 for the integer N
// nearest to v * 10^6, if c lies inside v's rounding interval (v +- half an ulp; only a
// quarter ulp below a power of two). Two different decimals of at most 15 significant digits
// never round to the same double (DBL_DIG), and c has at most 15 (N < 10^15), so c is the
// only decimal that short in the interval, hence the shortest. Grisu2 finds the shortest
// decimal in the interval shrunk by its 64-bit rounding errors, a few units in 2^-64 relative,
// under 1/400 ulp; with c more than 1/64 ulp inside the interval, c is in the shrunk one too,
// so Grisu2's digits are c's, and its final rounding cannot move to another decimal of that
// length (there is none). Where c lies in the interval is known exactly: fma(v, 10^6, -N) is
// v * 10^6 - N without rounding (a multiple of ulp * 2^6 under 2^14 of them, which a double
// holds exactly). nlohmann lays digits out like %g: for 1e-4 <= v < 1e15 in fixed notation,
// with ".0" after an integral value, which is what the end of this function writes. The test
// compares the result with dump() on a million such values (with a margin of 0 instead of 1/64
// about one value in 700 differs).
char* put_micro(char* p, double v) {
  if (!(v >= 1e-4 && v < 1e9)) return nullptr;
  const double n = (v * 1e6 + 0x1p52) - 0x1p52;  // v * 10^6 to the nearest integer (< 2^52)
  const double d = std::fma(v, 1e6, -n);         // exact: (v - c) * 10^6
  const auto bits = std::bit_cast<std::uint64_t>(v);
  const std::uint64_t biased_exponent = bits >> 52;  // v is normal: v >= 1e-4
  const double ulp = std::bit_cast<double>((biased_exponent - 52) << 52);
  const bool power_of_two = (bits & ((std::uint64_t{1} << 52) - 1)) == 0;
  constexpr double kMargin = 1.0 / 64;
  const double half_width = (power_of_two && d > 0 ? 0.25 : 0.5) - kMargin;  // d > 0: c < v
  if (!(std::fabs(d) <= half_width * ulp * 1e6)) return nullptr;

  const auto micros = static_cast<std::uint64_t>(n);
  p = std::to_chars(p, p + 20, micros / 1000000).ptr;
  *p++ = '.';
  std::uint64_t fraction = micros % 1000000;
  if (fraction == 0) {
    *p++ = '0';
    return p;
  }
  int digits = 6;
  while (fraction % 10 == 0) {
    fraction /= 10;
    --digits;
  }
  for (int i = digits - 1; i >= 0; --i) {
    p[i] = static_cast<char>('0' + fraction % 10);
    fraction /= 10;
  }
  return p + digits;
}

}  // namespace

JsonWriter::JsonWriter(std::size_t capacity) {
  buffer_.resize(capacity);
}

char* JsonWriter::start(std::size_t n) {
  if (buffer_.size() - size_ < n + 1) buffer_.resize(std::max(2 * buffer_.size(), size_ + n + 1));
  char* p = buffer_.data() + size_;
  if (need_comma_) *p++ = ',';
  return p;
}

JsonWriter& JsonWriter::begin_object() {
  char* p = start(1);
  *p++ = '{';
  finish(p, false);
  return *this;
}

JsonWriter& JsonWriter::end_object() {
  need_comma_ = false;
  char* p = start(1);
  *p++ = '}';
  finish(p, true);
  return *this;
}

JsonWriter& JsonWriter::begin_array() {
  char* p = start(1);
  *p++ = '[';
  finish(p, false);
  return *this;
}

JsonWriter& JsonWriter::end_array() {
  need_comma_ = false;
  char* p = start(1);
  *p++ = ']';
  finish(p, true);
  return *this;
}

JsonWriter& JsonWriter::key(std::string_view name) {
  if (all_plain(name)) {
    // The log's keys: "name": in one piece.
    char* p = start(name.size() + 3);
    *p++ = '"';
    std::memcpy(p, name.data(), name.size());
    p += name.size();
    *p++ = '"';
    *p++ = ':';
    finish(p, false);
    return *this;
  }
  write_string(name, false);
  char* p = start(1);  // no comma is due right after a string
  *p++ = ':';
  finish(p, false);
  return *this;
}

JsonWriter& JsonWriter::value(std::string_view s) {
  write_string(s, true);
  return *this;
}

JsonWriter& JsonWriter::value(bool b) {
  const std::string_view token = b ? "true" : "false";
  char* p = start(token.size());
  std::memcpy(p, token.data(), token.size());
  finish(p + token.size(), true);
  return *this;
}

JsonWriter& JsonWriter::value(double v) {
  char* first = start(64);  // nlohmann's to_chars asks for up to 64 bytes
  if (!std::isfinite(v)) {
    std::memcpy(first, "null", 4);  // dump() writes NaN and infinities as null
    finish(first + 4, true);
    return *this;
  }
  // nlohmann's own Grisu2 formatter, the one dump() calls, unless put_micro() can show what
  // it would write: std::to_chars gives the truly shortest digits, which differ from Grisu2's
  // in rare last-digit cases, and "1" for 1.0 where dump() writes "1.0".
  char* p = first;
  if (std::signbit(v)) *p++ = '-';
  char* end = v == 0 ? nullptr : put_micro(p, std::fabs(v));
  if (end == nullptr) end = nlohmann::detail::to_chars(first, first + 64, v);
  finish(end, true);
  return *this;
}

JsonWriter& JsonWriter::value(std::nullptr_t) {
  char* p = start(4);
  std::memcpy(p, "null", 4);
  finish(p + 4, true);
  return *this;
}

JsonWriter& JsonWriter::raw(std::string_view bytes) {
  const bool comma = need_comma_;
  need_comma_ = false;
  char* p = start(bytes.size());
  std::memcpy(p, bytes.data(), bytes.size());
  finish(p + bytes.size(), comma);
  return *this;
}

JsonWriter& JsonWriter::signed_value(std::int64_t v) {
  char* p = start(20);
  finish(std::to_chars(p, p + 20, v).ptr, true);
  return *this;
}

JsonWriter& JsonWriter::unsigned_value(std::uint64_t v) {
  char* p = start(20);
  finish(std::to_chars(p, p + 20, v).ptr, true);
  return *this;
}

void JsonWriter::write_string(std::string_view s, bool comma_after) {
  if (all_plain(s)) {
    // Nearly every string of the log (keys, names, tactic lines, notes).
    char* p = start(s.size() + 2);
    *p++ = '"';
    std::memcpy(p, s.data(), s.size());
    p += s.size();
    *p++ = '"';
    finish(p, comma_after);
  } else if (valid_utf8(s)) {
    finish(put_escaped(start(6 * s.size() + 2), s), comma_after);
  } else {
    // Rare and never in a well-formed log: dump() would throw; let nlohmann place the
    // replacement characters, so the bytes are exactly those of its replace mode (it re-reads
    // a byte that ended a bad sequence, which is easy to get subtly different).
    const std::string text = nlohmann::json(std::string(s))
                                 .dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    char* p = start(text.size());
    std::memcpy(p, text.data(), text.size());
    finish(p + text.size(), comma_after);
  }
}

}  // namespace arena
