// The skeleton of the arena's self-contained HTML reports (DESIGN.md
// section 6, "reports (JSON + a self-contained HTML page with SVG plots)"): one page with inline
// CSS (readable on screen and in print; no script, no external font, style sheet or URL), a
// title, the command line that made it, a few facts about the run, and sections of tables and
// inline SVG figures (svg_plot.h).
//
// Every piece of text goes through xml_escaped (html_escape.h) here, so callers pass plain text;
// only figures (SVG) and the sections' own HTML are passed through as they are. The page is
// well-formed XML as well as HTML (every element closed, attributes quoted), so it can be
// checked with an XML parser. Nothing on it depends on the wall clock or the machine: the same
// input gives the same bytes.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace arena {

// Numbers on a page: fixed decimals; "–" (an en dash) for a value that is missing or not finite,
// so that no "nan" or "inf" is ever printed.
std::string fixed_text(double v, int decimals);
std::string fixed_text(const std::optional<double>& v, int decimals);
// A fraction as a percentage: 0.1034 -> "10.3%" (decimals 1); "–" when not finite.
std::string percent_text(double fraction, int decimals);
// "[low, high]" with fixed decimals, "–" for nothing.
std::string interval_text(const std::optional<std::pair<double, double>>& interval, int decimals);

enum class CellKind {
  kText,
  kNumber,      // right-aligned, tabular figures
  kCode,        // a command or digest, monospace
  kRowHeading,  // bold: the first cell of a group (Table 11's skill)
  kLink,        // the text as a link to href (a match's replay page)
};

struct HtmlCell {
  std::string text;
  CellKind kind = CellKind::kText;
  std::string href;  // kLink only: relative to the page
};

inline HtmlCell text_cell(std::string t) {
  return {std::move(t), CellKind::kText, {}};
}
inline HtmlCell number_cell(std::string t) {
  return {std::move(t), CellKind::kNumber, {}};
}
inline HtmlCell code_cell(std::string t) {
  return {std::move(t), CellKind::kCode, {}};
}
inline HtmlCell heading_cell(std::string t) {
  return {std::move(t), CellKind::kRowHeading, {}};
}
inline HtmlCell link_cell(std::string t, std::string href) {
  return {std::move(t), CellKind::kLink, std::move(href)};
}

struct HtmlTable {
  std::string caption;  // above the table, like the paper's "Table 9: ..." (empty for none)
  std::vector<std::string> header;
  std::vector<CellKind> header_kinds;  // aligns each header like its column (empty: text)
  std::vector<std::vector<HtmlCell>> rows;
  std::string css_class;  // extra class of the <table>
};

std::string html_table(const HtmlTable& table);

// <section> with an <h2> and an id for the table of contents.
std::string html_section(std::string_view id, std::string_view heading, std::string_view content);
// <h3> and the content.
std::string html_subsection(std::string_view heading, std::string_view content);
std::string html_paragraph(std::string_view text);
// An SVG figure with a caption below it.
std::string html_figure(std::string_view svg, std::string_view caption);

struct HtmlPage {
  std::string title;
  std::string command;                                     // the command line, shown as code
  std::vector<std::pair<std::string, std::string>> facts;  // label and value, deterministic
  // The table of contents: section id and heading, in order (empty: none).
  std::vector<std::pair<std::string, std::string>> contents;
  std::string body;  // the sections, HTML
};

std::string html_page(const HtmlPage& page);

}  // namespace arena
