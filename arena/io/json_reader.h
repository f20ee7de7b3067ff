// Strict reading of JSON input files (DESIGN.md section 6: every JSON input is validated with
// messages that name the key and the file).
//
// parse_json_file() turns a file into a JSON value; a syntax error becomes an InputError
// "FILE:LINE:COL: what was expected" (nlohmann reports the byte offset of the last character
// it read, i.e. the end of the offending token; it is converted to a line and column here,
// both counting from 1), and a key given twice in one object is an error too. A JsonReader then
// walks one JSON object: it reads typed fields into values that already hold their defaults,
// keeps the key path (`config.radio.loss_rate`, `events[2].command.vx`), and finish() reports
// the first key that nobody read as unknown. Every error is an InputError whose message names
// the file and the key path: "FILE: key 'config.radio.loss_rate': expected a number, got string".
//
// There is one JSON parser, nlohmann's: parse_json_text() runs it with a parser callback that
// follows its events (object and array starts and ends, keys, values) to find a duplicate key and
// its path, which nlohmann's objects would silently overwrite, and position_of_offset() turns its
// error offset into a line and column. JsonReader is not a parser but a typed walk over the
// parsed value, which nlohmann's get<T>() does not give: defaults kept, the key path in every
// message, and unknown keys reported.
//
// Errors are thrown as InputError while reading, and turned into a Result at the boundary
// (load_scenario and the like), so that no exception reaches a caller that did not ask for one.
#pragma once

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace arena {

// Objects keep the order of their keys: files are read and logs written in a readable order.
using Json = nlohmann::ordered_json;

// A problem with an input file; the message names the file and the key or line and column.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A value or the InputError that prevented it.
template <typename T>
class Result {
 public:
  Result(T value) : state_(std::move(value)) {}
  Result(InputError error) : state_(std::move(error)) {}

  bool ok() const { return state_.index() == 0; }
  const T& value() const { return std::get<0>(state_); }
  T& value() { return std::get<0>(state_); }
  const InputError& error() const { return std::get<1>(state_); }

 private:
  std::variant<T, InputError> state_;
};

// The 1-based line and column of a 0-based byte offset into `text`.
struct TextPosition {
  int line = 1;
  int column = 1;
};
TextPosition position_of_offset(std::string_view text, std::size_t offset);

// Parses `text` read from `file` (the name used in messages). Throws InputError.
Json parse_json_text(std::string_view text, std::string_view file);
// Reads and parses a file. Throws InputError when it cannot be read or is not valid JSON.
Json parse_json_file(const std::filesystem::path& path);

// A number for messages: the shortest text that reads back as the same value ("0.015", "1e+30").
std::string format_number(double v);

// A short description of a JSON value's type for messages: "string", "number 2.5", "array".
std::string describe_json(const Json& value);

class JsonReader {
 public:
  // `object` must outlive the reader. Throws InputError when it is not a JSON object.
  JsonReader(const Json& object, std::string file, std::string path = "");

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  // `config.radio` + `loss_rate` -> `config.radio.loss_rate`.
  std::string key_path(std::string_view key) const;

  bool has(std::string_view key) const;
  // Typed fields: `out` keeps its value (the default) when the key is absent; a value of the
  // wrong type is an error. Integers must be written without a fraction.
  void read(std::string_view key, bool& out);
  void read(std::string_view key, int& out);
  void read(std::string_view key, std::int64_t& out);
  void read(std::string_view key, std::uint64_t& out);
  void read(std::string_view key, double& out);
  void read(std::string_view key, std::string& out);
  // Like read(), but the key must be present.
  template <typename T>
  void read_required(std::string_view key, T& out) {
    require(key);
    read(key, out);
  }
  void require(std::string_view key) const;

  // A nested object, read by its own reader (whose path extends this one's).
  JsonReader object(std::string_view key);
  // An array whose elements are all objects; absent means empty.
  std::vector<JsonReader> object_array(std::string_view key);
  // The raw value of a key (marked as read), for values of several possible types.
  const Json& raw(std::string_view key);

  // Throws InputError naming the key: "FILE: key 'PATH.KEY': MESSAGE".
  [[noreturn]] void fail(std::string_view key, std::string_view message) const;
  // The same for the object itself ("FILE: key 'PATH': MESSAGE").
  [[noreturn]] void fail_here(std::string_view message) const;
  // Throws for the first key (in file order) that was never read, listing the keys asked for.
  void finish() const;

 private:
  const Json& number_at(std::string_view key, const char* expected);
  const Json* find(std::string_view key) const;
  void note(std::string_view key) const;

  const Json& object_;
  std::string file_;
  std::string path_;
  std::set<std::string, std::less<>> used_;
  mutable std::vector<std::string> known_;  // every key asked for, in order, for messages
};

}  // namespace arena
