// Numbers as text and at the log's precision; see number_format.h.
#include "arena/io/number_format.h"

#include <cmath>
#include <cstdio>

namespace arena {

namespace {

std::string printed(const char* format, double v, int digits) {
  char buffer[352];  // "%.*f" of the largest double with a few decimals
  std::snprintf(buffer, sizeof buffer, format, digits, v);
  return buffer;
}

}  // namespace

std::string fixed(double v, int digits) {
  return printed("%.*f", v, digits);
}

std::string signed_fixed(double v, int digits) {
  return printed("%+.*f", v, digits);
}

double round_for_log(double v) {
  const double r = std::round(v * 1e6) / 1e6;
  return r == 0.0 ? 0.0 : r;  // no "-0.0" in the log
}

}  // namespace arena
