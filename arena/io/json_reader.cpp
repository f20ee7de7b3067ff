// Strict JSON reading with file, key path, line and column in every message; see json_reader.h.
#include "arena/io/json_reader.h"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>

#include "sim/wire/input_file.h"

namespace arena {

namespace {

// No input of the house nests deeper than a few levels; a deeper one is garbage or a probe, and
// it would cost gigabytes (a 50 MB nested array took 4.3 GB before its error).
constexpr std::size_t kMaxJsonDepth = 256;

// Where the parser is, to name the key of a duplicate: one frame per open object or array.
struct ParseFrame {
  bool array = false;
  int index = -1;   // the current element of an array
  std::string key;  // the current key of an object
  std::set<std::string> keys;
};

std::string frames_path(const std::vector<ParseFrame>& frames, const std::string& last_key) {
  std::string path;
  for (std::size_t i = 0; i + 1 < frames.size(); ++i) {
    if (frames[i].array) {
      path += "[" + std::to_string(frames[i].index) + "]";
    } else {
      path += (path.empty() ? "" : ".") + frames[i].key;
    }
  }
  return path + (path.empty() ? "" : ".") + last_key;
}

// Follows the parse to find the first key given twice in one object.
class DuplicateKeyFinder {
 public:
  bool on_event(nlohmann::json::parse_event_t event, const Json& parsed) {
    using Event = nlohmann::json::parse_event_t;
    switch (event) {
      case Event::object_start:
      case Event::array_start:
        next_element();
        if (frames_.size() >= kMaxJsonDepth) {
          throw InputError("objects and arrays nested deeper than " +
                           std::to_string(kMaxJsonDepth) + " levels");
        }
        frames_.push_back({event == Event::array_start, -1, {}, {}});
        break;
      case Event::object_end:
      case Event::array_end:
        if (!frames_.empty()) frames_.pop_back();
        break;
      case Event::key:
        on_key(parsed.get<std::string>());
        break;
      case Event::value:
        next_element();
        break;
    }
    return true;
  }
  const std::optional<std::string>& duplicate() const { return duplicate_; }

 private:
  void next_element() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
  }
  void on_key(const std::string& key) {
    if (frames_.empty()) return;
    ParseFrame& top = frames_.back();
    if (!top.keys.insert(key).second && !duplicate_) duplicate_ = frames_path(frames_, key);
    top.key = key;
  }

  std::vector<ParseFrame> frames_;
  std::optional<std::string> duplicate_;
};

// "[json.exception.out_of_range.406] number overflow" -> "number overflow".
std::string without_exception_id(const std::string& what) {
  const std::size_t end = what.rfind("] ", what.find(' '));
  return what.rfind("[json.exception.", 0) == 0 && end != std::string::npos ? what.substr(end + 2)
                                                                            : what;
}

// nlohmann's message without its "[json.exception...] parse error at line 1, column 2: " prefix.
std::string parse_error_reason(const std::string& what) {
  const std::size_t at = what.find("parse error");
  if (at == std::string::npos) return what;
  const std::size_t colon = what.find(": ", at);
  return colon == std::string::npos ? what : what.substr(colon + 2);
}

}  // namespace

std::string format_number(double v) {
  // The shortest text that reads back as the same double: a rejected 86400.0000001 must not be
  // printed as 86400.
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  return ec == std::errc() ? std::string(buffer, end) : std::string("?");
}

TextPosition position_of_offset(std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  TextPosition pos;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++pos.line;
      line_start = i + 1;
    }
  }
  pos.column = static_cast<int>(offset - line_start) + 1;
  return pos;
}

Json parse_json_text(std::string_view text, std::string_view file) {
  // nlohmann stops at a NUL byte as at the end of the text, and would accept what came before.
  if (const std::size_t nul = text.find('\0'); nul != std::string_view::npos) {
    const TextPosition pos = position_of_offset(text, nul);
    throw InputError(std::string(file) + ":" + std::to_string(pos.line) + ":" +
                     std::to_string(pos.column) + ": a NUL byte, which JSON text cannot hold");
  }
  DuplicateKeyFinder finder;
  Json value;
  try {
    value = Json::parse(text, [&finder](int, nlohmann::json::parse_event_t e, Json& v) {
      return finder.on_event(e, v);
    });
  } catch (const nlohmann::json::parse_error& e) {
    // `byte` counts from 1 and names the last character read: the one that broke the syntax.
    const TextPosition pos = position_of_offset(text, e.byte > 0 ? e.byte - 1 : 0);
    throw InputError(std::string(file) + ":" + std::to_string(pos.line) + ":" +
                     std::to_string(pos.column) + ": " + parse_error_reason(e.what()));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(std::string(file) + ": invalid JSON: " + without_exception_id(e.what()));
  } catch (const InputError& e) {
    throw InputError(std::string(file) + ": " + e.what());
  }
  if (finder.duplicate()) {
    throw InputError(std::string(file) + ": key '" + *finder.duplicate() + "': given twice");
  }
  return value;
}

Json parse_json_file(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::string text;
  std::string error;
  if (!sim::wire::read_input_file(path, text, error)) throw InputError(name + ": " + error);
  return parse_json_text(text, name);
}

std::string describe_json(const Json& value) {
  if (value.is_number_float()) return "number " + format_number(value.get<double>());
  if (value.is_number()) return "integer " + value.dump();
  if (value.is_string()) return "string " + value.dump();
  if (value.is_boolean()) return "boolean";
  return value.type_name();
}

JsonReader::JsonReader(const Json& object, std::string file, std::string path)
    : object_(object), file_(std::move(file)), path_(std::move(path)) {
  if (!object_.is_object()) fail_here("expected an object, got " + describe_json(object_));
}

std::string JsonReader::key_path(std::string_view key) const {
  if (path_.empty()) return std::string(key);
  if (!key.empty() && key.front() == '[') return path_ + std::string(key);
  return path_ + "." + std::string(key);
}

const Json* JsonReader::find(std::string_view key) const {
  const auto it = object_.find(key);
  return it == object_.end() ? nullptr : &*it;
}

void JsonReader::note(std::string_view key) const {
  if (std::find(known_.begin(), known_.end(), key) == known_.end()) known_.emplace_back(key);
}

bool JsonReader::has(std::string_view key) const {
  note(key);
  return find(key) != nullptr;
}

void JsonReader::require(std::string_view key) const {
  if (!has(key)) fail(key, "missing (this key is required)");
}

const Json& JsonReader::raw(std::string_view key) {
  require(key);
  used_.emplace(key);
  return *find(key);
}

const Json& JsonReader::number_at(std::string_view key, const char* expected) {
  const Json& v = raw(key);
  if (!v.is_number()) fail(key, std::string("expected ") + expected + ", got " + describe_json(v));
  return v;
}

void JsonReader::read(std::string_view key, bool& out) {
  if (!has(key)) return;
  const Json& v = raw(key);
  if (!v.is_boolean()) fail(key, "expected true or false, got " + describe_json(v));
  out = v.get<bool>();
}

void JsonReader::read(std::string_view key, std::int64_t& out) {
  if (!has(key)) return;
  const Json& v = number_at(key, "an integer");
  if (v.is_number_float()) fail(key, "expected an integer, got " + describe_json(v));
  if (v.is_number_unsigned() &&
      v.get<std::uint64_t>() >
          static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
    fail(key, "integer " + v.dump() + " is too large");
  }
  out = v.get<std::int64_t>();
}

void JsonReader::read(std::string_view key, int& out) {
  if (!has(key)) return;
  std::int64_t wide = out;
  read(key, wide);
  if (wide < std::numeric_limits<int>::min() || wide > std::numeric_limits<int>::max()) {
    fail(key, "integer " + std::to_string(wide) + " is out of range");
  }
  out = static_cast<int>(wide);
}

void JsonReader::read(std::string_view key, std::uint64_t& out) {
  if (!has(key)) return;
  const Json& v = number_at(key, "a non-negative integer");
  if (v.is_number_float() || (v.is_number_integer() && !v.is_number_unsigned())) {
    fail(key, "expected a non-negative integer, got " + describe_json(v));
  }
  out = v.get<std::uint64_t>();
}

void JsonReader::read(std::string_view key, double& out) {
  if (!has(key)) return;
  out = number_at(key, "a number").get<double>();
}

void JsonReader::read(std::string_view key, std::string& out) {
  if (!has(key)) return;
  const Json& v = raw(key);
  if (!v.is_string()) fail(key, "expected a string, got " + describe_json(v));
  out = v.get<std::string>();
}

JsonReader JsonReader::object(std::string_view key) {
  static const Json kEmpty = Json::object();
  if (!has(key)) return JsonReader(kEmpty, file_, key_path(key));
  return JsonReader(raw(key), file_, key_path(key));
}

std::vector<JsonReader> JsonReader::object_array(std::string_view key) {
  std::vector<JsonReader> elements;
  if (!has(key)) return elements;
  const Json& v = raw(key);
  if (!v.is_array()) fail(key, "expected an array, got " + describe_json(v));
  elements.reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    elements.emplace_back(v[i], file_, key_path(key) + "[" + std::to_string(i) + "]");
  }
  return elements;
}

void JsonReader::fail(std::string_view key, std::string_view message) const {
  throw InputError(file_ + ": key '" + key_path(key) + "': " + std::string(message));
}

void JsonReader::fail_here(std::string_view message) const {
  if (path_.empty()) throw InputError(file_ + ": top level: " + std::string(message));
  throw InputError(file_ + ": key '" + path_ + "': " + std::string(message));
}

void JsonReader::finish() const {
  for (auto it = object_.begin(); it != object_.end(); ++it) {
    if (used_.find(it.key()) != used_.end()) continue;
    std::string known;
    for (const std::string& k : known_) known += (known.empty() ? "" : ", ") + k;
    fail(it.key(), known.empty() ? "unknown key" : "unknown key (expected one of: " + known + ")");
  }
}

}  // namespace arena
