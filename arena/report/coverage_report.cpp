// The coverage summary and page; see coverage_report.h.
#include "arena/report/coverage_report.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "arena/io/html_escape.h"
#include "arena/io/number_format.h"
#include "arena/report/html_document.h"

namespace arena {

namespace {

std::string situation_name(const CoverageSituation& s) {
  return std::string(to_string(s.referee)) + ", ball " + to_string(s.owner) + ", " +
         std::to_string(s.opponents_our_half) + " opponents in our half";
}

// The possible cells of a situation.
int possible(const CoverageSituation& s) {
  return static_cast<int>(
      std::count_if(s.count.begin(), s.count.end(), [](int c) { return c >= 0; }));
}

std::string cell_text(const CoverageResult& r, std::size_t cell) {
  const std::size_t nx = r.xs_m.size();
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%.2f, %.2f)", r.xs_m[cell % nx], r.ys_m[cell / nx]);
  return buf;
}

// Per referee situation, the share of its possible states where play j applies.
double share(const CoverageResult& r, std::size_t j, int referee) {
  std::int64_t yes = 0, all = 0;
  for (const CoverageSituation& s : r.situations) {
    if (referee >= 0 && static_cast<int>(s.referee) != referee) continue;
    all += possible(s);
    yes += std::count(s.applies[j].begin(), s.applies[j].end(), true);
  }
  return all > 0 ? static_cast<double>(yes) / all : 0.0;
}

}  // namespace

std::string coverage_summary(const CoverageResult& r) {
  std::ostringstream out;
  const std::int64_t states = r.states(), holes = r.holes();
  out << "coverage of " << r.playbook << ": " << states << " game states (" << kRefereeSituations
      << " referee situations x " << kBallOwners << " ball owners x opponents in our half x "
      << r.xs_m.size() << " x " << r.ys_m.size() << " ball cells)\n";
  out << "holes: " << holes << " states (" << percent_text(states ? double(holes) / states : 0, 1)
      << ") where no play applies\n";
  for (const CoverageSituation& s : r.situations) {
    const auto n = std::count(s.count.begin(), s.count.end(), 0);
    if (n == 0) continue;
    const auto first = std::find(s.count.begin(), s.count.end(), 0) - s.count.begin();
    out << "  " << situation_name(s) << ": " << n << " of " << possible(s)
        << " cells, e.g. ball at " << cell_text(r, static_cast<std::size_t>(first)) << "\n";
  }
  const std::vector<std::int64_t> per_play = r.states_per_play();
  std::string never;
  for (std::size_t j = 0; j < r.plays.size(); ++j)
    if (per_play[j] == 0) never += (never.empty() ? "" : ", ") + r.plays[j];
  out << "plays that never apply: " << (never.empty() ? "none" : never) << "\n";
  int most = 0;
  const CoverageSituation* where = nullptr;
  std::size_t where_cell = 0;
  for (const CoverageSituation& s : r.situations)
    for (std::size_t c = 0; c < s.count.size(); ++c)
      if (s.count[c] > most) {
        most = s.count[c];
        where = &s;
        where_cell = c;
      }
  out << "crowded (more than " << r.many << " plays apply): " << r.crowded() << " states";
  if (where != nullptr)
    out << "; at most " << most << " plays, e.g. " << situation_name(*where) << ", ball at "
        << cell_text(r, where_cell);
  out << "\nshare of the states where each play applies (all / running):\n";
  for (std::size_t j = 0; j < r.plays.size(); ++j)
    out << "  " << r.plays[j] << "  " << percent_text(share(r, j, -1), 1) << " / "
        << percent_text(share(r, j, 0), 1) << "\n";
  return out.str();
}

namespace {

// One field map: a cell's colour is the fewest plays that apply there over the opponent counts
// (red: a hole for some count), its title the play count range.
std::string field_map(const CoverageResult& r, int referee, int owner) {
  const std::size_t nx = r.xs_m.size(), ny = r.ys_m.size();
  const double px = 8.0;
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << nx * px << "\" height=\""
      << ny * px << "\" viewBox=\"0 0 " << nx * px << " " << ny * px << "\">";
  const int top = std::max(1, r.many);
  for (std::size_t cell = 0; cell < nx * ny; ++cell) {
    int lo = 1 << 30, hi = -1;
    for (const CoverageSituation& s : r.situations) {
      if (static_cast<int>(s.referee) != referee || static_cast<int>(s.owner) != owner) continue;
      if (s.count[cell] < 0) continue;
      lo = std::min(lo, s.count[cell]);
      hi = std::max(hi, s.count[cell]);
    }
    std::string fill = "#dddddd";  // impossible for every count
    if (hi >= 0 && lo == 0) fill = "#d62728";
    if (hi >= 0 && lo > 0) {
      const int shade = 230 - std::min(lo, top) * 170 / top;
      char buf[16];
      std::snprintf(buf, sizeof buf, "#%02x%02xff", shade, shade);
      fill = buf;
    }
    // SVG's y grows downward; the team frame's y grows to the left of the attack.
    const std::size_t col = cell % nx, row = ny - 1 - cell / nx;
    svg << "<rect x=\"" << col * px << "\" y=\"" << row * px << "\" width=\"" << px
        << "\" height=\"" << px << "\" fill=\"" << fill << "\"><title>"
        << xml_escaped(cell_text(r, cell)) << ": "
        << (hi < 0 ? std::string("impossible") : std::to_string(lo) + "-" + std::to_string(hi))
        << " plays</title></rect>";
  }
  svg << "<line x1=\"" << nx * px / 2 << "\" y1=\"0\" x2=\"" << nx * px / 2 << "\" y2=\"" << ny * px
      << "\" stroke=\"#333\" stroke-width=\"1\"/></svg>";
  return svg.str();
}

}  // namespace

std::string log_coverage_summary(const LogCoverage& c) {
  std::ostringstream out;
  const double frames = static_cast<double>(std::max<std::int64_t>(1, c.frames));
  out << "over " << c.logs << " logs: " << c.frames << " side-frames (" << fixed_text(c.seconds, 1)
      << " s of play, both sides)\n";
  out << "holes: " << c.holes << " side-frames (" << percent_text(c.holes / frames, 1)
      << " of the time) where no play applies\n";
  for (int r = 0; r < kRefereeSituations; ++r)
    for (int o = 0; o < kBallOwners; ++o) {
      const std::size_t k = static_cast<std::size_t>(r * kBallOwners + o);
      if (c.situation_holes[k] == 0) continue;
      out << "  " << to_string(static_cast<RefereeSituation>(r)) << ", ball "
          << to_string(static_cast<BallOwner>(o)) << ": " << c.situation_holes[k] << " of "
          << c.situation_frames[k] << " frames\n";
    }
  std::string never;
  for (std::size_t j = 0; j < c.plays.size(); ++j)
    if (c.frames_per_play[j] == 0) never += (never.empty() ? "" : ", ") + c.plays[j];
  out << "plays that never applied: " << (never.empty() ? "none" : never) << "\n";
  out << "crowded (more than " << c.many << " plays apply): " << c.crowded << " side-frames\n";
  out << "share of the time each play applies:\n";
  for (std::size_t j = 0; j < c.plays.size(); ++j)
    out << "  " << c.plays[j] << "  " << percent_text(c.frames_per_play[j] / frames, 1) << "\n";
  return out.str();
}

std::string coverage_html(const CoverageResult& r, const std::optional<LogCoverage>& logs,
                          const std::string& command) {
  HtmlPage page;
  page.title = "Playbook coverage: " + r.playbook;
  page.command = command;
  const std::int64_t states = r.states();
  page.facts = {{"game states", std::to_string(states)},
                {"holes", std::to_string(r.holes()) + " (" +
                              percent_text(states ? double(r.holes()) / states : 0, 1) + ")"},
                {"crowded (> " + std::to_string(r.many) + " plays)", std::to_string(r.crowded())},
                {"plays", std::to_string(r.plays.size())}};
  HtmlTable table;
  table.caption = "Share of the possible states where each play applies, per referee situation";
  table.header = {"play", "all"};
  for (int k = 0; k < kRefereeSituations; ++k)
    table.header.push_back(to_string(static_cast<RefereeSituation>(k)));
  for (std::size_t j = 0; j < r.plays.size(); ++j) {
    std::vector<HtmlCell> row{code_cell(r.plays[j]), number_cell(percent_text(share(r, j, -1), 1))};
    for (int k = 0; k < kRefereeSituations; ++k)
      row.push_back(number_cell(percent_text(share(r, j, k), 1)));
    table.rows.push_back(std::move(row));
  }
  std::string maps;
  for (int k = 0; k < kRefereeSituations; ++k)
    for (int o = 0; o < kBallOwners; ++o)
      maps += html_figure(field_map(r, k, o),
                          std::string(to_string(static_cast<RefereeSituation>(k))) + ", ball " +
                              to_string(static_cast<BallOwner>(o)) +
                              ": red where no play applies (for some opponent count), darker "
                              "blue where more apply; we attack to the right");
  page.contents = {{"plays", "Plays"}, {"maps", "Field maps"}};
  page.body =
      html_section("plays", "Plays", html_table(table)) + html_section("maps", "Field maps", maps);
  if (logs) {
    HtmlTable seen;
    seen.caption = "Over " + std::to_string(logs->logs) +
                   " logged matches, both sides: " + std::to_string(logs->frames) +
                   " frames, of which " + std::to_string(logs->holes) + " with no applicable play";
    seen.header = {"play", "share of the time it applies"};
    const double frames = static_cast<double>(std::max<std::int64_t>(1, logs->frames));
    for (std::size_t j = 0; j < logs->plays.size(); ++j)
      seen.rows.push_back({code_cell(logs->plays[j]),
                           number_cell(percent_text(logs->frames_per_play[j] / frames, 1))});
    page.contents.push_back({"logs", "In the logs"});
    page.body += html_section("logs", "In the logs", html_table(seen));
  }
  return html_page(page);
}

}  // namespace arena
