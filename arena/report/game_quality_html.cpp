// The game-quality figures as HTML (game_quality_html.h).
#include "arena/report/game_quality_html.h"

#include <functional>

#include "arena/report/html_document.h"

namespace arena {

namespace {

using sim::wire::TeamColour;

std::string share_text(int part, int whole) {
  return std::to_string(part) + " / " + std::to_string(whole) +
         (whole > 0 ? " (" + percent_text(static_cast<double>(part) / whole, 0) + ")" : "");
}

// A table per team: its blocks are consecutive (quality_totals' order).
std::string team_tables(const std::vector<QualityTotals>& totals) {
  std::string out;
  for (std::size_t begin = 0; begin < totals.size();) {
    std::size_t end = begin;
    while (end < totals.size() && totals[end].team == totals[begin].team) ++end;
    HtmlTable t;
    t.caption = "Game quality of " + totals[begin].team;
    t.header = {"figure"};
    t.header_kinds = {CellKind::kText};
    for (std::size_t i = begin; i < end; ++i) {
      t.header.push_back((totals[i].opponent.empty() ? "all" : "vs " + totals[i].opponent) + " (" +
                         std::to_string(totals[i].matches) + ")");
      t.header_kinds.push_back(CellKind::kNumber);
    }
    for (std::size_t f = 0; f < totals[begin].figures.size(); ++f) {
      const QualityFigure& first = totals[begin].figures[f];
      std::vector<HtmlCell> cells = {first.target ? heading_cell("* " + first.figure)
                                                  : text_cell(first.figure)};
      for (std::size_t i = begin; i < end; ++i) {
        const QualityFigure& x = totals[i].figures[f];
        cells.push_back(number_cell(quality_value_text(x) + " n=" + std::to_string(x.n)));
      }
      t.rows.push_back(std::move(cells));
    }
    out += html_table(t);
    begin = end;
  }
  return out;
}

}  // namespace

std::string match_quality_html(const GameQuality& q, const std::string& yellow,
                               const std::string& blue) {
  HtmlTable t;
  t.caption = "Game quality, judged from the truth (definitions: docs/log-format.md, \"quality\")";
  t.header = {"figure", yellow, blue};
  t.header_kinds = {CellKind::kText, CellKind::kNumber, CellKind::kNumber};
  const auto row = [&](const std::string& name,
                       const std::function<std::string(const TeamQuality&)>& f) {
    t.rows.push_back({text_cell(name), number_cell(f(q.of(TeamColour::kYellow))),
                      number_cell(f(q.of(TeamColour::kBlue)))});
  };
  row("possession (of the time in play)", [&](const TeamQuality& x) {
    return percent_text(q.in_play_s > 0 ? x.possession_s / q.in_play_s : 0.0, 1);
  });
  row("shots (on target)", [](const TeamQuality& x) {
    return std::to_string(x.shots) + " (" + std::to_string(x.shots_on_target) + ")";
  });
  row("on-target shots blocked by a field robot",
      [](const TeamQuality& x) { return std::to_string(x.shots_blocked); });
  row("saves by the goalie", [](const TeamQuality& x) { return std::to_string(x.saves); });
  row("goals: open play / restart / deflection / opponent's own goal", [](const TeamQuality& x) {
    return std::to_string(x.goals.open_play) + " / " + std::to_string(x.goals.restart) + " / " +
           std::to_string(x.goals.deflection) + " / " + std::to_string(x.goals.own_goal);
  });
  row("passes completed / tried",
      [](const TeamQuality& x) { return share_text(x.passes.completed, x.passes.tried); });
  row("passes to the receiver / intercepted", [](const TeamQuality& x) {
    return std::to_string(x.passes.to_receiver) + " / " + std::to_string(x.passes.intercepted);
  });
  row("kickoffs and penalties: robots placed in time",
      [](const TeamQuality& x) { return share_text(x.restarts.placed, x.restarts.prepared); });
  row("free kicks taken in time", [](const TeamQuality& x) {
    return share_text(x.restarts.free_kicks_taken, x.restarts.free_kicks);
  });
  row("defense-area fouls",
      [](const TeamQuality& x) { return std::to_string(x.defense_area_fouls); });
  std::string out = html_table(t);
  out += html_paragraph("In play " + fixed_text(q.in_play_s, 1) + " s of " +
                        fixed_text(q.game_time_s, 1) + " s of game time (ball loose " +
                        percent_text(q.in_play_s > 0 ? q.loose_s / q.in_play_s : 0.0, 1) +
                        ", contested " +
                        percent_text(q.in_play_s > 0 ? q.contested_s / q.in_play_s : 0.0, 1) +
                        "); free kicks for a stuck ball: " + std::to_string(q.stuck_at_wall) +
                        " at a wall, " + std::to_string(q.stuck_between_robots) +
                        " between robots; kickoffs and penalties with every robot placed: " +
                        share_text(q.ready_placed, q.ready_restarts) + ".");
  return out;
}

std::string quality_totals_html(const std::vector<QualityTotals>& totals) {
  std::string out = html_paragraph(
      "Judged from the truth of each match (definitions: docs/log-format.md, \"quality\"). Counts "
      "are means per 20 min of game time with the bootstrap 95 % interval over the matches; "
      "rates are pooled proportions with Wilson's 95 % interval over the trials; n is matches or "
      "trials. * marks the figures with a target (stuck-ball free kicks, restarts ready in time, "
      "defense-area fouls, pass completion).");
  std::vector<QualityTotals> shown;  // journals written before the figures have none
  for (const QualityTotals& t : totals)
    if (t.matches > 0) shown.push_back(t);
  if (shown.empty()) return out + html_paragraph("No matches with game-quality figures.");
  return out + team_tables(shown);
}

}  // namespace arena
