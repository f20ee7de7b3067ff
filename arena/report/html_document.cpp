// The HTML page skeleton and tables of the reports (html_document.h).
#include "arena/report/html_document.h"

#include <cmath>
#include <cstdio>

#include "arena/io/html_escape.h"

namespace arena {

namespace {

constexpr const char* kMissing = "\u2013";

// Plain, print-friendly: system fonts only, tables with light rules, figures that scale down.
constexpr const char* kStyle =
    R"(body { font-family: -apple-system, "Segoe UI", Helvetica, Arial, sans-serif;
  max-width: 70em; margin: 1.5em auto; padding: 0 1em; color: #1a1a1a; line-height: 1.4; }
h1 { font-size: 1.6em; margin-bottom: 0.2em; }
h2 { font-size: 1.3em; border-bottom: 1px solid #cccccc; padding-bottom: 0.2em; margin-top: 1.8em; }
h3 { font-size: 1.1em; margin-top: 1.4em; }
code, pre, .code { font-family: "DejaVu Sans Mono", Menlo, Consolas, monospace; font-size: 0.9em; }
pre.command { background: #f4f4f4; padding: 0.5em 0.7em; overflow-x: auto; white-space: pre-wrap;
  word-break: break-all; }
table { border-collapse: collapse; margin: 0.6em 0 1.2em 0; font-size: 0.92em; }
caption { caption-side: top; text-align: left; font-style: italic; padding-bottom: 0.3em; }
th, td { padding: 0.2em 0.6em; border-bottom: 1px solid #e2e2e2; text-align: left;
  vertical-align: top; }
th { border-bottom: 2px solid #999999; }
td.num, th.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
td.code { word-break: break-all; }
td.head { font-weight: bold; }
dl.facts { display: grid; grid-template-columns: max-content auto; gap: 0.1em 1em; }
dl.facts dt { font-weight: bold; }
dl.facts dd { margin: 0; }
figure { margin: 0.8em 0 1.4em 0; }
figure svg { max-width: 100%; height: auto; }
figcaption { font-size: 0.9em; color: #444444; }
nav ul { columns: 2; }
.note { color: #444444; font-size: 0.92em; }
@media print { body { max-width: none; margin: 0; } h2 { break-after: avoid; }
  table, figure { break-inside: avoid; } nav { display: none; } }
)";

const char* cell_class(CellKind k) {
  switch (k) {
    case CellKind::kNumber:
      return " class=\"num\"";
    case CellKind::kCode:
      return " class=\"code\"";
    case CellKind::kRowHeading:
      return " class=\"head\"";
    case CellKind::kText:
    case CellKind::kLink:
      break;
  }
  return "";
}

std::string cell_html(const HtmlCell& c) {
  const std::string text = xml_escaped(c.text);
  if (c.kind == CellKind::kLink)
    return "<td><a href=\"" + xml_escaped(c.href) + "\">" + text + "</a></td>";
  return std::string("<td") + cell_class(c.kind) + ">" +
         (c.kind == CellKind::kCode ? "<code>" + text + "</code>" : text) + "</td>";
}

}  // namespace

std::string fixed_text(double v, int decimals) {
  if (!std::isfinite(v)) return kMissing;
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
  std::string s = buffer;
  // "-0.00" says nothing a "0.00" does not.
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

std::string fixed_text(const std::optional<double>& v, int decimals) {
  return v ? fixed_text(*v, decimals) : kMissing;
}

std::string percent_text(double fraction, int decimals) {
  if (!std::isfinite(fraction)) return kMissing;
  return fixed_text(100.0 * fraction, decimals) + "%";
}

std::string interval_text(const std::optional<std::pair<double, double>>& i, int decimals) {
  if (!i || !std::isfinite(i->first) || !std::isfinite(i->second)) return kMissing;
  // Appended piece by piece: "[" + a temporary trips GCC 12's false -Wrestrict.
  std::string out = "[";
  out += fixed_text(i->first, decimals);
  out += ", ";
  out += fixed_text(i->second, decimals);
  out += "]";
  return out;
}

std::string html_table(const HtmlTable& t) {
  std::string out = "<table";
  if (!t.css_class.empty()) out += " class=\"" + xml_escaped(t.css_class) + "\"";
  out += ">\n";
  if (!t.caption.empty()) out += "<caption>" + xml_escaped(t.caption) + "</caption>\n";
  if (!t.header.empty()) {
    out += "<thead><tr>";
    for (std::size_t i = 0; i < t.header.size(); ++i) {
      const CellKind k = i < t.header_kinds.size() ? t.header_kinds[i] : CellKind::kText;
      out += std::string("<th") + (k == CellKind::kNumber ? " class=\"num\"" : "") + ">" +
             xml_escaped(t.header[i]) + "</th>";
    }
    out += "</tr></thead>\n";
  }
  out += "<tbody>\n";
  for (const std::vector<HtmlCell>& row : t.rows) {
    out += "<tr>";
    for (const HtmlCell& c : row) out += cell_html(c);
    out += "</tr>\n";
  }
  out += "</tbody>\n</table>\n";
  return out;
}

std::string html_section(std::string_view id, std::string_view heading, std::string_view content) {
  return "<section id=\"" + xml_escaped(id) + "\">\n<h2>" + xml_escaped(heading) + "</h2>\n" +
         std::string(content) + "</section>\n";
}

std::string html_subsection(std::string_view heading, std::string_view content) {
  return "<h3>" + xml_escaped(heading) + "</h3>\n" + std::string(content);
}

std::string html_paragraph(std::string_view text) {
  return "<p>" + xml_escaped(text) + "</p>\n";
}

std::string html_figure(std::string_view svg, std::string_view caption) {
  std::string out = "<figure>\n" + std::string(svg);
  if (!caption.empty()) out += "<figcaption>" + xml_escaped(caption) + "</figcaption>\n";
  return out + "</figure>\n";
}

std::string html_page(const HtmlPage& p) {
  std::string out = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\"/>\n";
  out += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\"/>\n";
  out += "<title>" + xml_escaped(p.title) + "</title>\n<style>\n" + kStyle + "</style>\n</head>\n";
  out += "<body>\n<h1>" + xml_escaped(p.title) + "</h1>\n";
  if (!p.command.empty()) out += "<pre class=\"command\">" + xml_escaped(p.command) + "</pre>\n";
  if (!p.facts.empty()) {
    out += "<dl class=\"facts\">\n";
    for (const auto& [label, value] : p.facts)
      out += "<dt>" + xml_escaped(label) + "</dt><dd>" + xml_escaped(value) + "</dd>\n";
    out += "</dl>\n";
  }
  if (!p.contents.empty()) {
    out += "<nav>\n<ul>\n";
    for (const auto& [id, heading] : p.contents)
      out += "<li><a href=\"#" + xml_escaped(id) + "\">" + xml_escaped(heading) + "</a></li>\n";
    out += "</ul>\n</nav>\n";
  }
  out += p.body;
  out += "</body>\n</html>\n";
  return out;
}

}  // namespace arena
