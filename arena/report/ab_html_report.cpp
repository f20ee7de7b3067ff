// The HTML report of an A/B comparison (ab_html_report.h).
#include "arena/report/ab_html_report.h"

#include <cmath>
#include <limits>

#include "arena/report/html_document.h"
#include "arena/report/svg_plot.h"

namespace arena {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<const AbComparison*> comparisons(const AbReport& r) {
  std::vector<const AbComparison*> all;
  for (const AbComparison& c : r.opponents) all.push_back(&c);
  all.push_back(&r.overall);
  return all;
}

std::string forest(const AbReport& r) {
  ForestPlot plot;
  plot.title = "B \u2212 A: mean goal difference per match, paired, with its 95% interval";
  plot.x_label = "goal difference of B minus that of A (positive: B better)";
  for (const AbComparison* c : comparisons(r)) {
    const PairedComparison& p = c->paired;
    ForestRow row;
    row.label = c->opponent == "overall" ? "overall" : "vs " + c->opponent;
    row.estimate = p.mean_difference.value_or(kNaN);
    row.low = p.difference_ci ? p.difference_ci->low : kNaN;
    row.high = p.difference_ci ? p.difference_ci->high : kNaN;
    plot.rows.push_back(row);
  }
  return html_figure(forest_plot_svg(plot),
                     "Each row pairs A's and B's matches on the same seed, colour and opponent; "
                     "an interval that does not cross the dashed zero line is a clear change.");
}

std::string rates_text(const Rates& r) {
  return std::to_string(r.wins) + "/" + std::to_string(r.draws) + "/" + std::to_string(r.losses);
}

std::string verdict_table(const AbReport& r) {
  HtmlTable t;
  t.caption = "Paired comparison per opponent and overall (W/D/L: wins, draws, losses)";
  t.header = {"opponent", "pairs",  "mean A",  "mean B",  "B \u2212 A",   "95% CI", "Wilcoxon p",
              "Holm p",   "sign p", "A W/D/L", "B W/D/L", "seeds needed", "verdict"};
  t.header_kinds = {CellKind::kText,   CellKind::kNumber, CellKind::kNumber, CellKind::kNumber,
                    CellKind::kNumber, CellKind::kNumber, CellKind::kNumber, CellKind::kNumber,
                    CellKind::kNumber, CellKind::kNumber, CellKind::kNumber, CellKind::kNumber,
                    CellKind::kText};
  for (const AbComparison* c : comparisons(r)) {
    const PairedComparison& p = c->paired;
    t.rows.push_back(
        {c->opponent == "overall" ? heading_cell("overall") : text_cell(c->opponent),
         number_cell(std::to_string(p.pairs)), number_cell(fixed_text(p.mean_a, 2)),
         number_cell(fixed_text(p.mean_b, 2)), number_cell(fixed_text(p.mean_difference, 2)),
         number_cell(interval_text(
             p.difference_ci ? std::optional(std::pair{p.difference_ci->low, p.difference_ci->high})
                             : std::nullopt,
             2)),
         number_cell(fixed_text(p.wilcoxon.p_value, 4)),
         number_cell(c->family > 1 ? fixed_text(c->p_corrected, 4) : "\u2013"),
         number_cell(fixed_text(p.sign_test_p, 4)), number_cell(rates_text(c->a)),
         number_cell(rates_text(c->b)),
         number_cell(c->seeds_needed ? std::to_string(*c->seeds_needed) : "\u2013"),
         text_cell(c->verdict_text)});
  }
  return html_table(t);
}

std::string paired_quality_html(const std::vector<PairedQuality>& quality) {
  std::string out = html_paragraph(
      "The game-quality figures of A and B on the same pairs of matches (definitions: "
      "docs/log-format.md, \"quality\"). Counts per 20 min and the possession share: means and "
      "the paired difference B \u2212 A with its bootstrap 95 % interval and Wilcoxon's p; rates: "
      "pooled proportions and the difference with Newcombe's 95 % interval. Each figure is its "
      "own test, not corrected over the figures; ! marks an interval that excludes 0. * marks the "
      "figures with a target. The verdicts above are on the goal difference.");
  for (const PairedQuality& q : quality) {
    HtmlTable t;
    t.caption = (q.opponent == "overall" ? std::string("All opponents") : "Against " + q.opponent) +
                ", " + std::to_string(q.pairs) + " pairs";
    t.header = {"figure", "A", "B", "B \u2212 A [95% CI]", ""};
    t.header_kinds = {CellKind::kText, CellKind::kNumber, CellKind::kNumber, CellKind::kNumber,
                      CellKind::kText};
    for (const PairedQualityFigure& f : q.figures)
      t.rows.push_back(
          {text_cell((f.target ? "* " : "") + f.figure), number_cell(paired_side_text(f, false)),
           number_cell(paired_side_text(f, true)), number_cell(paired_difference_text(f)),
           text_cell(paired_difference_clear(f) ? "!" : "")});
    out += html_table(t);
  }
  return out;
}

}  // namespace

std::string ab_html(const TournamentHtmlInput& in, const AbReport& r, bool gate) {
  HtmlSections s;
  std::string comparison = forest(r) + verdict_table(r);
  if (r.missing_pairs > 0) {
    comparison += html_paragraph(std::to_string(r.missing_pairs) +
                                 " matches have no partner (a failed match); they are left out.");
  }
  comparison += html_paragraph(
      "The verdict against each opponent is decided on Wilcoxon's p after Holm's correction over "
      "the " +
      std::to_string(r.opponents.size()) +
      " opponents (Holm p); the overall verdict is one test on all pairs. The gate decides on "
      "the corrected per-opponent verdicts: it fails when one of them is A better.");
  if (gate) {
    comparison += html_paragraph(
        r.gate_fails ? "Gate: FAILED (after Holm's correction, B is significantly worse than A "
                       "against at least one opponent)."
                     : "Gate: passed (no opponent's corrected verdict is A better).");
  }
  s.add("comparison", "A/B comparison", comparison);
  if (!r.quality.empty())
    s.add("paired-quality", "Game quality, B \u2212 A", paired_quality_html(r.quality));
  add_tournament_sections(in, s);
  return batch_page(in, s);
}

}  // namespace arena
