// Game-quality figures over a journal's matches (game_quality_totals.h).
#include "arena/batch/game_quality_totals.h"

#include <algorithm>
#include <cstdio>
#include <initializer_list>
#include <tuple>
#include <utility>

#include "sim/wire/random_stream.h"

namespace arena {

namespace {

constexpr double kLevel = 0.95;
constexpr int kResamples = 2000;  // enough for the second decimal of a 95 % percentile interval
constexpr double kPer20MinS = 1200.0;

// One match seen from one team: its quality object, its side's and the other side's.
struct SideView {
  const Json* quality = nullptr;
  const Json* team = nullptr;
  const Json* other = nullptr;
};

double at(const Json* j, std::initializer_list<const char*> path) {
  for (const char* key : path) {
    if (j == nullptr || !j->is_object() || !j->contains(key)) return 0.0;
    j = &j->at(key);
  }
  return j != nullptr && j->is_number() ? j->get<double>() : 0.0;
}

using Count = double (*)(const SideView&);
using Ratio = std::pair<double, double> (*)(const SideView&);

struct Spec {
  const char* figure;
  QualityFigureKind kind;
  bool target;
  Count count;  // per match (kPer20Min, kShare)
  Ratio ratio;  // successes, trials (kProportion)
};

double goals(const SideView& s) {
  return at(s.team, {"goals", "open_play"}) + at(s.team, {"goals", "restart"}) +
         at(s.team, {"goals", "deflection"}) + at(s.team, {"goals", "own_goal"});
}

// The figures, the four game-quality targets first.
const Spec kSpecs[] = {
    {"stuck-ball free kicks per 20 min", QualityFigureKind::kPer20Min, true,
     [](const SideView& s) {
       return at(s.quality, {"stuck_free_kicks", "at_wall"}) +
              at(s.quality, {"stuck_free_kicks", "between_robots"});
     },
     nullptr},
    {"restarts ready in time (own placement, free kicks taken)", QualityFigureKind::kProportion,
     true, nullptr,
     [](const SideView& s) {
       return std::pair{
           at(s.team, {"restarts", "placed"}) + at(s.team, {"restarts", "free_kicks_taken"}),
           at(s.team, {"restarts", "prepared"}) + at(s.team, {"restarts", "free_kicks"})};
     }},
    {"defense-area fouls per 20 min", QualityFigureKind::kPer20Min, true,
     [](const SideView& s) { return at(s.team, {"defense_area_fouls"}); }, nullptr},
    {"pass completion", QualityFigureKind::kProportion, true, nullptr,
     [](const SideView& s) {
       return std::pair{at(s.team, {"passes", "completed"}), at(s.team, {"passes", "tried"})};
     }},
    {"passes to the receiver", QualityFigureKind::kProportion, false, nullptr,
     [](const SideView& s) {
       return std::pair{at(s.team, {"passes", "to_receiver"}), at(s.team, {"passes", "tried"})};
     }},
    {"passes tried per 20 min", QualityFigureKind::kPer20Min, false,
     [](const SideView& s) {
       return at(s.team, {"passes", "tried"});
     },
     nullptr},
    {"possession share (of the time in play)", QualityFigureKind::kShare, false,
     [](const SideView& s) { return at(s.team, {"possession_share"}); }, nullptr},
    {"shots per 20 min", QualityFigureKind::kPer20Min, false,
     [](const SideView& s) { return at(s.team, {"shots"}); }, nullptr},
    {"shots on target per 20 min", QualityFigureKind::kPer20Min, false,
     [](const SideView& s) { return at(s.team, {"shots_on_target"}); }, nullptr},
    {"shots on target (of shots)", QualityFigureKind::kProportion, false, nullptr,
     [](const SideView& s) {
       return std::pair{at(s.team, {"shots_on_target"}), at(s.team, {"shots"})};
     }},
    {"saves per 20 min", QualityFigureKind::kPer20Min, false,
     [](const SideView& s) { return at(s.team, {"saves"}); }, nullptr},
    {"saves (of the opponent's shots on target)", QualityFigureKind::kProportion, false, nullptr,
     [](const SideView& s) {
       return std::pair{at(s.team, {"saves"}), at(s.other, {"shots_on_target"})};
     }},
    {"goals per 20 min", QualityFigureKind::kPer20Min, false, goals, nullptr},
    {"goals conceded per 20 min", QualityFigureKind::kPer20Min, false,
     [](const SideView& s) {
       return goals({s.quality, s.other, s.team});
     },
     nullptr},
    {"goals from open play per 20 min", QualityFigureKind::kPer20Min, false,
     [](const SideView& s) {
       return at(s.team, {"goals", "open_play"});
     },
     nullptr},
    {"goals from restarts per 20 min", QualityFigureKind::kPer20Min, false,
     [](const SideView& s) {
       return at(s.team, {"goals", "restart"});
     },
     nullptr},
    {"goals from deflections per 20 min", QualityFigureKind::kPer20Min, false,
     [](const SideView& s) {
       return at(s.team, {"goals", "deflection"});
     },
     nullptr},
    {"opponent's own goals per 20 min", QualityFigureKind::kPer20Min, false,
     [](const SideView& s) {
       return at(s.team, {"goals", "own_goal"});
     },
     nullptr},
    {"stuck at a wall per 20 min", QualityFigureKind::kPer20Min, false,
     [](const SideView& s) {
       return at(s.quality, {"stuck_free_kicks", "at_wall"});
     },
     nullptr},
    {"stuck between robots per 20 min", QualityFigureKind::kPer20Min, false,
     [](const SideView& s) {
       return at(s.quality, {"stuck_free_kicks", "between_robots"});
     },
     nullptr},
    {"kickoffs and penalties: own robots placed", QualityFigureKind::kProportion, false, nullptr,
     [](const SideView& s) {
       return std::pair{at(s.team, {"restarts", "placed"}), at(s.team, {"restarts", "prepared"})};
     }},
    {"free kicks taken before the timeout", QualityFigureKind::kProportion, false, nullptr,
     [](const SideView& s) {
       return std::pair{at(s.team, {"restarts", "free_kicks_taken"}),
                        at(s.team, {"restarts", "free_kicks"})};
     }},
    {"kickoffs and penalties: every robot placed", QualityFigureKind::kProportion, false, nullptr,
     [](const SideView& s) {
       return std::pair{at(s.quality, {"ready", "placed"}), at(s.quality, {"ready", "restarts"})};
     }},
};

std::string name_at(const Json& e, const char* key) {
  return e.contains(key) && e.at(key).is_string() ? e.at(key).get<std::string>() : "";
}

struct Match {
  SideView view;
  double game_time_s = 0.0;
};

// `team`'s sides of one line (against `opponent`, or anyone when empty): none, one, or two for
// a mirror match.
void add_sides(const Json& e, const std::string& team, const std::string& opponent,
               std::vector<Match>& out) {
  if (e.contains("error") || !e.contains("quality") || !e.at("quality").is_object()) return;
  const Json& q = e.at("quality");
  if (!q.contains("teams") || !q.at("teams").is_object()) return;
  for (const auto& [side, other] : {std::pair{"yellow", "blue"}, std::pair{"blue", "yellow"}}) {
    if (name_at(e, side) != team) continue;
    if (!opponent.empty() && name_at(e, other) != opponent) continue;
    const Json& teams = q.at("teams");
    if (!teams.contains(side) || !teams.contains(other)) continue;
    out.push_back({{&q, &teams.at(side), &teams.at(other)}, at(&q, {"game_time_s"})});
  }
}

// The matches of `team` (against `opponent`, or anyone when empty), each side once.
std::vector<Match> matches_of(const std::vector<Json>& entries, const std::string& team,
                              const std::string& opponent) {
  std::vector<Match> out;
  for (const Json& e : entries) add_sides(e, team, opponent, out);
  return out;
}

QualityFigure figure_of(const Spec& spec, const std::vector<Match>& matches,
                        const std::string& stream_name) {
  QualityFigure f{spec.figure, spec.kind, spec.target, 0, std::nullopt, std::nullopt, 0};
  if (spec.kind == QualityFigureKind::kProportion) {
    double successes = 0.0, trials = 0.0;
    for (const Match& m : matches) {
      const auto [s, t] = spec.ratio(m.view);
      successes += s;
      trials += t;
    }
    f.successes = static_cast<std::int64_t>(successes);
    f.n = static_cast<int>(trials);
    if (f.n > 0) {
      f.value = successes / trials;
      f.ci = wilson_interval(f.successes, f.n, kLevel);
    }
    return f;
  }
  std::vector<double> sample;
  for (const Match& m : matches) {
    const double v = spec.count(m.view);
    if (spec.kind == QualityFigureKind::kShare) {
      sample.push_back(v);
    } else if (m.game_time_s > 0) {
      sample.push_back(v * kPer20MinS / m.game_time_s);
    }
  }
  std::sort(sample.begin(), sample.end());
  f.n = static_cast<int>(sample.size());
  f.value = mean(sample);
  sim::wire::RandomStream rng(0, stream_name);
  f.ci = bootstrap_mean_interval(sample, kLevel, kResamples, rng);
  return f;
}

QualityTotals block(const std::vector<Json>& entries, const std::string& team,
                    const std::string& opponent) {
  const std::vector<Match> matches = matches_of(entries, team, opponent);
  QualityTotals t{team, opponent, static_cast<int>(matches.size()), {}};
  for (const Spec& spec : kSpecs)
    t.figures.push_back(
        figure_of(spec, matches, "game quality/" + team + "/" + opponent + "/" + spec.figure));
  return t;
}

std::string format_number(const char* pattern, double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, v);
  return buffer;
}

}  // namespace

std::vector<QualityTotals> quality_totals(const std::vector<Json>& entries,
                                          const std::vector<std::string>& teams,
                                          bool per_opponent) {
  std::vector<QualityTotals> out;
  for (const std::string& team : teams) {
    if (per_opponent) {
      std::vector<std::string> opponents;
      for (const Json& e : entries) {
        if (!e.contains("quality")) continue;
        for (const auto& [side, other] :
             {std::pair{"yellow", "blue"}, std::pair{"blue", "yellow"}}) {
          const std::string o = name_at(e, other);
          if (name_at(e, side) == team && !o.empty() &&
              std::find(opponents.begin(), opponents.end(), o) == opponents.end())
            opponents.push_back(o);
        }
      }
      for (const std::string& o : opponents) out.push_back(block(entries, team, o));
    }
    out.push_back(block(entries, team, ""));
  }
  return out;
}

std::vector<QualityFigure> quality_figure_kinds() {
  std::vector<QualityFigure> out;
  for (const Spec& spec : kSpecs)
    out.push_back({spec.figure, spec.kind, spec.target, 0, std::nullopt, std::nullopt, 0});
  return out;
}

std::optional<std::vector<MatchFigure>> match_figures(const Json& entry, const std::string& team) {
  std::vector<Match> sides;
  add_sides(entry, team, "", sides);
  if (sides.empty() || sides.front().game_time_s <= 0) return std::nullopt;
  const Match& m = sides.front();
  std::vector<MatchFigure> out;
  for (const Spec& spec : kSpecs) {
    MatchFigure f;
    if (spec.kind == QualityFigureKind::kProportion) {
      std::tie(f.successes, f.trials) = spec.ratio(m.view);
    } else {
      f.value = spec.count(m.view);
      if (spec.kind == QualityFigureKind::kPer20Min) f.value *= kPer20MinS / m.game_time_s;
    }
    out.push_back(f);
  }
  return out;
}

std::string quality_value_text(const QualityFigure& f) {
  if (!f.value) return "\u2013";
  if (f.kind == QualityFigureKind::kPer20Min) {
    std::string s = format_number("%.2f", *f.value);
    if (f.ci)
      s += " [" + format_number("%.2f", f.ci->low) + ", " + format_number("%.2f", f.ci->high) + "]";
    return s;
  }
  std::string s = format_number("%.1f%%", *f.value * 100);
  if (f.ci)
    s += " [" + format_number("%.1f%%", f.ci->low * 100) + ", " +
         format_number("%.1f%%", f.ci->high * 100) + "]";
  if (f.kind == QualityFigureKind::kProportion)
    s += " (" + std::to_string(f.successes) + "/" + std::to_string(f.n) + ")";
  return s;
}

std::string quality_totals_text(const std::vector<QualityTotals>& totals) {
  std::string out;
  for (const QualityTotals& t : totals) {
    out += t.team + (t.opponent.empty() ? " against everyone" : " against " + t.opponent) + ", " +
           std::to_string(t.matches) + " matches (95 % intervals; n = matches, or trials)\n";
    for (const QualityFigure& f : t.figures) {
      char label[72];
      std::snprintf(label, sizeof label, "  %s %-60s", f.target ? "*" : " ", f.figure.c_str());
      out += label + quality_value_text(f) + "  n=" + std::to_string(f.n) + "\n";
    }
    out += "\n";
  }
  return out;
}

Json to_json(const std::vector<QualityTotals>& totals) {
  Json rows = Json::array();
  for (const QualityTotals& t : totals) {
    Json figures = Json::array();
    for (const QualityFigure& f : t.figures) {
      Json j = {{"figure", f.figure},
                {"kind", f.kind == QualityFigureKind::kPer20Min ? "per_20_min"
                         : f.kind == QualityFigureKind::kShare  ? "share"
                                                                : "proportion"},
                {"target", f.target},
                {"n", f.n},
                {"value", f.value ? Json(*f.value) : Json(nullptr)},
                {"ci", f.ci ? Json::array({f.ci->low, f.ci->high}) : Json(nullptr)}};
      if (f.kind == QualityFigureKind::kProportion) j["successes"] = f.successes;
      figures.push_back(std::move(j));
    }
    rows.push_back({{"team", t.team},
                    {"opponent", t.opponent.empty() ? Json(nullptr) : Json(t.opponent)},
                    {"matches", t.matches},
                    {"figures", std::move(figures)}});
  }
  return rows;
}

}  // namespace arena
