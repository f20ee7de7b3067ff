// The page of `arena reproduce` (reproduce_html_report.h).
#include "arena/report/reproduce_html_report.h"

#include "arena/report/html_document.h"

namespace arena {

namespace {

std::string rate_text(const ClaimResult& c) {
  const auto n = c.runs.size();
  if (n == 0) return "–";
  return std::to_string(c.met) + "/" + std::to_string(n) + " = " +
         percent_text(static_cast<double>(c.met) / static_cast<double>(n), 0);
}

std::string wilson_text(const ClaimResult& c) {
  if (!c.wilson) return "–";
  std::string out = "[";
  out += percent_text(c.wilson->low, 0);
  out += ", ";
  out += percent_text(c.wilson->high, 0);
  out += "]";
  return out;
}

std::string time_text(const ClaimResult& c) {
  if (!c.median_s) return "–";
  return fixed_text(*c.median_s, 2) + " s [" + fixed_text(c.min_s, 2) + ", " +
         fixed_text(c.max_s, 2) + "]";
}

std::string claims_overview(const ReproductionPage& page) {
  HtmlTable t;
  t.header = {"claim",       "criterion",   "target",
              "arena: rate", "95 % Wilson", "sequence: median [range]",
              "verdict"};
  t.header_kinds = {CellKind::kText,   CellKind::kText,   CellKind::kNumber, CellKind::kNumber,
                    CellKind::kNumber, CellKind::kNumber, CellKind::kText};
  for (const ClaimResult& c : page.claims) {
    t.rows.push_back({heading_cell(c.claim.title), text_cell(c.criterion_description),
                      number_cell(percent_text(c.claim.target_rate, 0)), number_cell(rate_text(c)),
                      number_cell(wilson_text(c)), number_cell(time_text(c)),
                      text_cell(to_string(c.verdict))});
  }
  if (page.table_11) {
    const Table11Result& r = *page.table_11;
    t.rows.push_back(
        {heading_cell("Table 11: skill transitions"),
         text_cell("every transition of the paper's table occurs; no loops"), number_cell("all"),
         number_cell(std::to_string(r.paper_rows_seen) + "/" + std::to_string(r.paper_rows) +
                     " rows, " + std::to_string(r.loops) + " loops"),
         number_cell("–"), number_cell("–"), text_cell(to_string(r.verdict))});
  }
  return html_table(t);
}

std::string claim_section(const ClaimResult& c, const ClaimFrames& frames) {
  std::string body =
      html_paragraph("The paper: \"" + c.claim.statement + "\" (" + c.claim.paper_numbers + ").");
  body += html_paragraph("Scenario " + c.claim.scenario + ", criterion " + c.claim.criterion +
                         ": " + c.criterion_description + ".");
  body += html_paragraph("The arena: " + rate_text(c) + " of the seeds, 95 % Wilson interval " +
                         wilson_text(c) + "; sequence time " + time_text(c) +
                         ". ClaimVerdict: " + to_string(c.verdict) + " (" + c.verdict_rule + ").");
  HtmlTable runs;
  runs.header = {"seed", "met", "sequence (s)"};
  runs.header_kinds = {CellKind::kNumber, CellKind::kText, CellKind::kNumber};
  for (const ClaimRun& r : c.runs) {
    runs.rows.push_back({number_cell(std::to_string(r.seed)), text_cell(r.met ? "yes" : "no"),
                         number_cell(r.met ? fixed_text(r.duration_s, 2) : "–")});
  }
  body += html_table(runs);
  if (c.shown) {
    body += html_paragraph("Seed " + std::to_string(c.runs[*c.shown].seed) +
                           " at the moments the paper's images show:");
    for (const auto& [caption, svg] : frames.frames) body += html_figure(svg, caption);
  }
  return html_section(c.claim.id, c.claim.title, body);
}

std::string table_11_section(const ReproductionPage& page) {
  const Table11Result& r = *page.table_11;
  HtmlTable t;
  t.caption =
      "Table 11, the paper's (RoboDragons game) beside the arena's (" + page.table_11_setup + ")";
  t.header = {"Skill",         "Cause",       "Transition",   "paper Count",
              "paper Percent", "arena Count", "arena Percent"};
  t.header_kinds = {CellKind::kText,   CellKind::kText,   CellKind::kText,  CellKind::kNumber,
                    CellKind::kNumber, CellKind::kNumber, CellKind::kNumber};
  std::string last_skill;
  for (const Table11Row& row : r.rows) {
    const bool first = row.skill != last_skill;
    last_skill = row.skill;
    t.rows.push_back(
        {first ? heading_cell(row.skill) : text_cell(""), text_cell(row.cause),
         text_cell(row.transition),
         number_cell(row.paper_count ? std::to_string(*row.paper_count) : "–"),
         number_cell(row.paper_percent ? fixed_text(*row.paper_percent, 2) + "%" : "–"),
         number_cell(std::to_string(row.count)),
         number_cell(row.count > 0 ? fixed_text(row.percent, 2) + "%" : "–")});
  }
  std::string body = html_table(t);
  body += html_paragraph(std::to_string(r.paper_rows_seen) + " of the paper's " +
                         std::to_string(r.paper_rows) +
                         " transitions occur; loops reported: " + std::to_string(r.loops) +
                         ". ClaimVerdict: " + to_string(r.verdict) + " (" + r.verdict_rule +
                         "). Rows without paper numbers are transitions of this "
                         "implementation's state machines that the paper's table does not list.");
  return html_section("table11", "Table 11: skill transitions over a match", body);
}

std::string play_table(const std::string& caption, const std::vector<PaperPlayRow>& rows) {
  HtmlTable t;
  t.caption = caption;
  t.header = {"Play", "weight", "Sel", "Sel %"};
  t.header_kinds = {CellKind::kText, CellKind::kNumber, CellKind::kNumber, CellKind::kNumber};
  for (const PaperPlayRow& r : rows) {
    t.rows.push_back({text_cell(r.play), number_cell(fixed_text(r.weight, 3)),
                      number_cell(fixed_text(r.selections, 1)),
                      number_cell(fixed_text(r.selection_percent, 1) + "%")});
  }
  return html_table(t);
}

std::string tables_9_10_section(const ReproductionPage& page) {
  std::string body = html_paragraph(page.tables_9_10_setup);
  body += play_table("Table 9 (the paper: ToinAlbatross, end of the first half)", paper_table_9());
  body +=
      play_table("Table 10 (the paper: Field Rangers, end of the first half)", paper_table_10());
  for (const OpponentPlayTable& o : page.tables_9_10)
    body +=
        play_table("The arena against " + o.opponent + " (mean over the runs, half time)", o.rows);
  if (!page.tables_9_10_note.empty()) body += html_paragraph(page.tables_9_10_note);
  return html_section("tables910", "Tables 9 and 10: play weights against two opponents", body);
}

}  // namespace

std::string reproduction_html(const ReproductionPage& page) {
  HtmlPage p;
  p.title = "The paper's results reproduced (STP, section 6)";
  p.command = page.command;
  p.facts = page.facts;
  p.contents.push_back({"overview", "Overview"});
  std::string body = html_section("overview", "Overview", claims_overview(page));
  for (std::size_t i = 0; i < page.claims.size(); ++i) {
    p.contents.push_back({page.claims[i].claim.id, page.claims[i].claim.title});
    body += claim_section(page.claims[i], i < page.frames.size() ? page.frames[i] : ClaimFrames{});
  }
  if (page.table_11) {
    p.contents.push_back({"table11", "Table 11"});
    body += table_11_section(page);
  }
  if (!page.tables_9_10.empty()) {
    p.contents.push_back({"tables910", "Tables 9 and 10"});
    body += tables_9_10_section(page);
  }
  p.body = std::move(body);
  return html_page(p);
}

}  // namespace arena
