// The HTML report of a parameter sweep (sweep.h): the candidates ranked by the paired goal
// difference against the unchanged config (with the 95 % interval, Wilcoxon's p and Holm's
// correction over the candidates), a forest plot of those differences, a response curve per
// swept parameter (the paired difference against the parameter's value, with the interval as a
// band; in a grid of several parameters, one line per combination of the others; the line
// through the base's values of the others includes the base itself at 0), and the
// candidates ranked by each game-quality target. Self-contained, deterministic (html_document.h).
#pragma once

#include <string>

#include "arena/batch/sweep.h"

namespace arena {

struct SweepHtmlInput {
  std::string title;
  std::string command;
  std::string digest;
  std::string design;  // "grid", ...
  int seeds = 0;
  int opponents = 0;
};

std::string sweep_html(const SweepHtmlInput& in, const SweepReport& report);

// The response curve of axis `axis` as an SVG figure (for the page and its test).
std::string response_curve_svg(const SweepReport& report, std::size_t axis);

}  // namespace arena
