// The bounds on every number a user gives; see bounds.h.
#include "arena/io/bounds.h"

#include <cmath>

#include "arena/io/json_reader.h"

namespace arena::bounds {

std::string to_string(const Range& range) {
  std::string text(range.lo_open ? "(" : "[");
  text += range.lo_text.empty() ? format_number(range.lo) : range.lo_text;
  text += ", ";
  text += format_number(range.hi);
  text += "]";
  return text;
}

Range duration_s(int physics_hz) {
  // One tick is the shortest time the simulation can tell apart from none.
  return Range{1.0 / physics_hz, kMaxDurationS, false,
               "1/" + std::to_string(physics_hz) + " s (one tick)"};
}

Range optional_duration_s() {
  return Range{0.0, kMaxDurationS, false, ""};
}

Range positive_duration_s() {
  return Range{0.0, kMaxDurationS, true, ""};
}

Range latency_s() {
  return Range{0.0, kMaxLatencyS, false, ""};
}

Range rate() {
  return Range{0.0, 1.0, false, ""};
}

Range count(double lo, double hi) {
  return Range{lo, hi, false, ""};
}

Range positive_up_to(double hi) {
  return Range{0.0, hi, true, ""};
}

Range up_to(double hi) {
  return Range{0.0, hi, false, ""};
}

std::optional<std::string> out_of_range(double value, const Range& range) {
  if (std::isfinite(value) && range.contains(value)) return std::nullopt;
  return "must be in " + to_string(range) + ", got " + format_number(value);
}

std::optional<std::string> check(std::string_view name, double value, const Range& range) {
  std::optional<std::string> why = out_of_range(value, range);
  if (why) *why = std::string(name) + ": " + *why;
  return why;
}

}  // namespace arena::bounds
