// A small streaming JSON writer for the match log's frame lines (docs/log-format.md; the
// determinism contract of DESIGN.md section 4): objects, arrays, keys and values are written
// in the order given, as the exact bytes nlohmann's compact dump() writes for the same values:
// no spaces; its string escaping (\" \\ \b \f \n \r \t, other control characters as \u00xx
// with lower-case hex, UTF-8 copied as is); integers in decimal; doubles as its Grisu2 digits
// laid out like printf's %g ("1.0" for an integral value, exponents such as "1e-05" and
// "1e+15" below 1e-4 and from 1e15 on); NaN and infinities as null.
//
// It exists for speed: building each frame line as an nlohmann object and dumping it cost about
// 0.38 ms a line in a full match. The log's digest is over its exact bytes, so the writer must
// agree with dump() byte for byte; tests/arena/json_writer_test.cpp checks it against dump().
//
// The writer does not check structure (a key outside an object, an unclosed array): callers
// write fixed shapes. It never throws (but for running out of memory): a string that is not
// valid UTF-8, which dump() would refuse with an exception, is written with each bad sequence
// as U+FFFD, as dump() does with error_handler_t::replace.
#pragma once

#include <concepts>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>

namespace arena {

class JsonWriter {
 public:
  // `capacity`: the bytes to make room for at first (a frame line of two acting teams is
  // about 7 kB); the buffer grows as needed.
  explicit JsonWriter(std::size_t capacity = 256);

  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  // An object's key; the next call writes its value.
  JsonWriter& key(std::string_view name);

  JsonWriter& value(std::string_view s);
  // Without this overload a string literal would convert to bool.
  JsonWriter& value(const char* s) { return value(std::string_view(s)); }
  JsonWriter& value(bool b);
  JsonWriter& value(double v);
  JsonWriter& value(std::nullptr_t);
  template <std::integral T>
  requires(!std::same_as<T, bool>) JsonWriter& value(T v) {
    if constexpr (std::is_signed_v<T>) {
      return signed_value(static_cast<std::int64_t>(v));
    } else {
      return unsigned_value(static_cast<std::uint64_t>(v));
    }
  }
  JsonWriter& null() { return value(nullptr); }

  // key(name) then value(v).
  template <typename T>
  JsonWriter& member(std::string_view name, const T& v) {
    key(name);
    return value(v);
  }

  // Raw bytes, e.g. the newline that ends a log line; no comma is put before them.
  JsonWriter& raw(std::string_view bytes);

  // Everything written so far.
  std::string_view text() const { return {buffer_.data(), size_}; }

 private:
  JsonWriter& signed_value(std::int64_t v);
  JsonWriter& unsigned_value(std::uint64_t v);
  // Room for `n` more bytes, and the comma before them when one is due; returns where the
  // bytes go. A frame line is some 1,000 short tokens, so each is written in place into a
  // buffer kept at its capacity rather than appended to a string piece by piece.
  char* start(std::size_t n);
  // Ends the bytes begun at start() at `end`; `comma_after`: whether a comma is due next.
  void finish(char* end, bool comma_after) {
    size_ = static_cast<std::size_t>(end - buffer_.data());
    need_comma_ = comma_after;
  }
  // A string value or key with its quotes.
  void write_string(std::string_view s, bool comma_after);

  std::string buffer_;  // sized to its capacity; the first size_ bytes are written
  std::size_t size_ = 0;
  // Whether a comma is due depends only on the token before: after a value or a closing
  // bracket it is, after an opening bracket or a key it is not. So one flag, no stack.
  bool need_comma_ = false;
};

}  // namespace arena
