// A parameter sweep by tournament; see sweep.h.
#include "arena/batch/sweep.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>

#include "arena/io/number_format.h"
#include "arena/io/team_parameters.h"

namespace arena {

namespace {

std::string candidate_name(std::size_t k, std::size_t count) {
  const int width = std::max(2, static_cast<int>(std::to_string(count).size()));
  const std::string digits = std::to_string(k + 1);
  std::string name(1, 'c');  // appended, not "c" + ...: GCC 12 warns falsely (-Wrestrict)
  name.append(static_cast<std::size_t>(width) - digits.size(), '0');
  name += digits;
  return name;
}

std::string values_text(const SweepSpec& spec, const std::vector<double>& values) {
  std::string out;
  for (std::size_t i = 0; i < values.size(); ++i)
    out += (i ? ", " : "") + spec.axes[i].key + " = " + format_number(values[i]);
  return out;
}

// The candidate's config: the base's with the swept parameters set, the pairs checked last (two
// swept ends of one hysteresis are set together).
std::optional<std::string> apply(stp::TeamConfig& config, const SweepSpec& spec,
                                 const std::vector<double>& values) {
  for (std::size_t i = 0; i < values.size(); ++i)
    find_team_parameter(spec.axes[i].key)->field(config) = values[i];
  return check_parameter_order(config);
}

Result<std::vector<SpecTeam>> load_opponents(const SweepSpec& spec,
                                             const std::vector<SpecTeam>& taken) {
  std::vector<SpecTeam> out;
  for (std::size_t i = 0; i < spec.opponents.size(); ++i) {
    const std::string key = spec.file + ": key 'opponents[" + std::to_string(i) + "]': ";
    const std::string name = spec.opponents[i].stem().string();
    const auto same = [&](const SpecTeam& t) { return t.name == name; };
    if (std::any_of(taken.begin(), taken.end(), same) || std::any_of(out.begin(), out.end(), same))
      return InputError(key + "the name '" + name +
                        "' (the file's stem) is taken by the sweep's teams or another opponent; "
                        "rename the file");
    Result<SpecTeam> t = load_spec_team(name, spec.opponents[i], spec.match);
    if (!t.ok()) return InputError(key + t.error().what());
    out.push_back(t.value());
  }
  return out;
}

// The journal lines of the base and one candidate, renamed A and B for ab_report.
std::vector<Json> pair_entries(const std::vector<Json>& entries, const std::string& name) {
  std::vector<Json> out;
  for (const Json& e : entries) {
    Json copy = e;
    bool ours = false;
    for (const char* side : {"yellow", "blue"}) {
      const std::string team = e.at(side).get<std::string>();
      if (team == kSweepBase || team == name) {
        copy[side] = team == name ? "B" : "A";
        ours = true;
      }
    }
    if (ours) out.push_back(std::move(copy));
  }
  return out;
}

AbComparison compare(const SweepPlan& plan, const std::vector<Json>& entries,
                     const std::string& name, int& missing) {
  TournamentSpec pair;
  pair.seeds = plan.tournament.seeds;
  pair.digest = plan.tournament.digest + "/" + name;
  for (const char* t : {"A", "B"}) pair.teams.push_back(SpecTeam{t, {}, {}, {}});
  const std::size_t first_opponent = 1 + plan.candidates.size();
  for (std::size_t k = first_opponent; k < plan.tournament.teams.size(); ++k)
    pair.teams.push_back(SpecTeam{plan.tournament.teams[k].name, {}, {}, {}});
  const AbReport r = ab_report(pair, pair_entries(entries, name));
  missing = std::max(missing, r.missing_pairs);
  return r.overall;
}

double ranked_value(const SweepResult& r) {
  return r.paired.paired.mean_difference.value_or(-INFINITY);
}

std::vector<QualityRanking> quality_rankings(const SweepReport& report) {
  std::vector<QualityRanking> out;
  for (std::size_t f = 0; f < report.base_quality.size(); ++f) {
    const QualityFigure& base = report.base_quality[f];
    if (!base.target) continue;
    QualityRanking q;
    q.figure = base.figure;
    // The per-20-min targets count bad things (stuck balls, fouls); the proportions good ones.
    q.lower_is_better = base.kind == QualityFigureKind::kPer20Min;
    q.order.emplace_back(std::string(kSweepBase), base);
    for (const SweepResult& c : report.candidates)
      if (f < c.quality.size()) q.order.emplace_back(c.name, c.quality[f]);
    const bool lower = q.lower_is_better;
    using Entry = std::pair<std::string, QualityFigure>;
    std::stable_sort(q.order.begin(), q.order.end(), [lower](const Entry& a, const Entry& b) {
      const std::optional<double>& x = a.second.value;
      const std::optional<double>& y = b.second.value;
      if (!x || !y) return x.has_value() && !y;
      return lower ? *x < *y : *x > *y;
    });
    out.push_back(std::move(q));
  }
  return out;
}

Json opt(const std::optional<double>& v) {
  return v ? Json(*v) : Json(nullptr);
}

Json ci_json(const std::optional<Interval>& ci) {
  return ci ? Json{ci->low, ci->high} : Json(nullptr);
}

const char* verdict_name(Verdict v) {
  return v == Verdict::kBBetter ? "better" : v == Verdict::kABetter ? "worse" : "no_difference";
}

Json figure_json(const QualityFigure& f) {
  return {{"value", opt(f.value)}, {"ci_95", ci_json(f.ci)}, {"n", f.n}};
}

Json candidate_json(const SweepReport& r, const SweepResult& c, int rank) {
  const PairedComparison& p = c.paired.paired;
  Json values = Json::object();
  for (std::size_t i = 0; i < r.keys.size(); ++i) values[r.keys[i]] = c.values[i];
  Json quality = Json::object();
  for (const QualityFigure& f : c.quality)
    if (f.target) quality[f.figure] = figure_json(f);
  return {{"name", c.name},
          {"rank", rank},
          {"values", std::move(values)},
          {"pairs", p.pairs},
          {"mean_goal_difference_base", opt(p.mean_a)},
          {"mean_goal_difference", opt(p.mean_b)},
          {"mean_difference", opt(p.mean_difference)},
          {"difference_ci_95", ci_json(p.difference_ci)},
          {"wilcoxon_p", p.wilcoxon.p_value},
          {"wilcoxon_p_holm", c.p_holm},
          {"verdict", verdict_name(c.verdict)},
          {"quality", std::move(quality)}};
}

std::string short_number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", v);
  return buffer;
}

std::string interval_cell(const std::optional<Interval>& ci) {
  if (!ci) return "-";
  std::string text(1, '[');  // appended: GCC 12 warns falsely on "[" + std::string (-Wrestrict)
  text += signed_fixed(ci->low, 2);
  text += ", ";
  text += signed_fixed(ci->high, 2);
  text += ']';
  return text;
}

}  // namespace

Result<SweepPlan> plan_sweep(const SweepSpec& spec, const std::filesystem::path& out_dir) {
  SweepPlan plan;
  plan.spec = spec;
  try {
    plan.base_json = parse_json_file(spec.team);
  } catch (const InputError& e) {
    return InputError(spec.file + ": key 'team': " + std::string(e.what()));
  }
  Result<SpecTeam> base = load_spec_team(std::string(kSweepBase), spec.team, spec.match);
  if (!base.ok())
    return InputError(spec.file + ": key 'team': " + std::string(base.error().what()));
  TournamentSpec& t = plan.tournament;
  t.name = spec.name.empty() ? "sweep" : spec.name;
  t.match = spec.match;
  t.match_json = spec.match_json;
  t.seeds = spec.seeds;
  t.teams.push_back(base.value());
  for (const SweepAxis& a : spec.axes)
    plan.base_values.push_back(
        parameter_value(base.value().as_yellow.setup.config, *find_team_parameter(a.key)));
  const std::vector<std::vector<double>> points = design_points(spec.design, spec.axes);
  for (std::size_t k = 0; k < points.size(); ++k) {
    SweepCandidate c{candidate_name(k, points.size()), points[k]};
    SpecTeam team = base.value();
    team.name = team.as_yellow.name = team.as_blue.name = c.name;
    team.path = out_dir / "candidates" / (c.name + ".json");
    for (MatchTeam* m : {&team.as_yellow, &team.as_blue}) {
      if (const std::optional<std::string> bad = apply(m->setup.config, spec, c.values))
        return InputError(spec.file + ": candidate " + c.name + " (" + values_text(spec, c.values) +
                          "): " + *bad);
    }
    t.teams.push_back(std::move(team));
    plan.candidates.push_back(std::move(c));
  }
  Result<std::vector<SpecTeam>> opponents = load_opponents(spec, t.teams);
  if (!opponents.ok()) return opponents.error();
  const std::size_t sweeping = t.teams.size();
  for (SpecTeam& o : opponents.value()) t.teams.push_back(std::move(o));
  for (std::size_t a = 0; a < sweeping; ++a)
    for (std::size_t o = sweeping; o < t.teams.size(); ++o) t.pairings.emplace_back(a, o);
  seal(t);
  return plan;
}

Json candidate_team_json(const SweepPlan& plan, std::optional<std::size_t> k,
                         const std::filesystem::path& folder) {
  Json j = plan.base_json;
  if (j.contains("playbook") && j.at("playbook").is_string()) {
    const std::filesystem::path book =
        std::filesystem::absolute(plan.spec.team.parent_path() /
                                  j.at("playbook").get<std::string>())
            .lexically_normal();
    j["playbook"] =
        std::filesystem::proximate(book, std::filesystem::absolute(folder)).generic_string();
  }
  if (!k) return j;
  Json params = j.contains("parameters") ? j.at("parameters") : Json::object();
  for (std::size_t i = 0; i < plan.spec.axes.size(); ++i)
    params[plan.spec.axes[i].key] = plan.candidates[*k].values[i];
  j["parameters"] = std::move(params);
  return j;
}

std::optional<InputError> write_candidate_files(const SweepPlan& plan,
                                                const std::filesystem::path& out_dir) {
  const std::filesystem::path folder = out_dir / "candidates";
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) return InputError(folder.string() + ": cannot create the folder: " + ec.message());
  for (std::size_t k = 0; k < plan.candidates.size(); ++k) {
    const std::filesystem::path path = folder / (plan.candidates[k].name + ".json");
    std::ofstream file(path, std::ios::binary | std::ios::trunc);
    file << candidate_team_json(plan, k, folder).dump(2) << "\n";
    if (!file) return InputError(path.string() + ": cannot write");
  }
  return std::nullopt;
}

SweepReport sweep_report(const SweepPlan& plan, const std::vector<Json>& entries) {
  SweepReport r;
  r.matches = static_cast<int>(entries.size());
  for (const SweepAxis& a : plan.spec.axes) r.keys.push_back(a.key);
  r.base_values = plan.base_values;
  std::vector<std::string> names = {std::string(kSweepBase)};
  for (const SweepCandidate& c : plan.candidates) names.push_back(c.name);
  std::map<std::string, std::vector<QualityFigure>> quality;
  for (QualityTotals& q : quality_totals(entries, names, false))
    quality[q.team] = std::move(q.figures);
  r.base_quality = quality[std::string(kSweepBase)];
  std::vector<double> raw;
  for (const SweepCandidate& c : plan.candidates) {
    SweepResult s;
    s.name = c.name;
    s.values = c.values;
    s.paired = compare(plan, entries, c.name, r.missing_pairs);
    s.quality = quality[c.name];
    raw.push_back(s.paired.paired.wilcoxon.p_value);
    r.candidates.push_back(std::move(s));
  }
  const std::vector<double> holm = holm_adjust(raw);
  const double alpha = ComparisonConfig{}.alpha;
  for (std::size_t k = 0; k < r.candidates.size(); ++k) {
    SweepResult& s = r.candidates[k];
    s.p_holm = holm[k];
    const WilcoxonResult& w = s.paired.paired.wilcoxon;
    if (s.p_holm < alpha && w.w_plus != w.w_minus)
      s.verdict = w.w_plus > w.w_minus ? Verdict::kBBetter : Verdict::kABetter;
    r.ranking.push_back(k);
  }
  std::stable_sort(r.ranking.begin(), r.ranking.end(), [&](std::size_t a, std::size_t b) {
    const SweepResult& x = r.candidates[a];
    const SweepResult& y = r.candidates[b];
    if (ranked_value(x) != ranked_value(y)) return ranked_value(x) > ranked_value(y);
    // Holm's step-down often ties the adjusted p-values; the raw ones order the same way.
    return x.paired.paired.wilcoxon.p_value < y.paired.paired.wilcoxon.p_value;
  });
  if (!r.ranking.empty() && ranked_value(r.candidates[r.ranking.front()]) > 0.0)
    r.best = r.ranking.front();
  r.quality_rankings = quality_rankings(r);
  return r;
}

Json to_json(const SweepReport& r) {
  Json parameters = Json::array();
  for (std::size_t i = 0; i < r.keys.size(); ++i) {
    const TeamParameter* p = find_team_parameter(r.keys[i]);
    parameters.push_back(
        {{"key", r.keys[i]}, {"unit", p ? std::string(p->unit) : ""}, {"base", r.base_values[i]}});
  }
  Json candidates = Json::array();
  for (std::size_t rank = 0; rank < r.ranking.size(); ++rank)
    candidates.push_back(
        candidate_json(r, r.candidates[r.ranking[rank]], static_cast<int>(rank) + 1));
  Json base_quality = Json::object();
  for (const QualityFigure& f : r.base_quality)
    if (f.target) base_quality[f.figure] = figure_json(f);
  Json rankings = Json::array();
  for (const QualityRanking& q : r.quality_rankings) {
    Json order = Json::array();
    for (const auto& [team, f] : q.order)
      order.push_back({{"team", team}, {"value", opt(f.value)}, {"ci_95", ci_json(f.ci)}});
    rankings.push_back({{"figure", q.figure},
                        {"lower_is_better", q.lower_is_better},
                        {"order", std::move(order)}});
  }
  return {{"parameters", std::move(parameters)},
          {"candidates", std::move(candidates)},
          {"base_quality", std::move(base_quality)},
          {"quality_rankings", std::move(rankings)},
          {"best", r.best ? r.candidates[*r.best].name : std::string(kSweepBase)},
          {"best_team", "best_team.json"},
          {"matches", r.matches},
          {"missing_pairs", r.missing_pairs},
          {"difference",
           "candidate minus base: goal difference of the candidate minus that of the unchanged "
           "config on the same seed, colour and opponent; positive means the candidate did "
           "better"},
          {"correction",
           "verdicts on Wilcoxon's signed-rank p after Holm's correction over the candidates"}};
}

std::string format_sweep(const SweepReport& r) {
  std::string out = "rank  name  ";
  for (const std::string& k : r.keys) out += k + "  ";
  out += "pairs   cand - base  [95% CI]          p    p(Holm)  verdict\n";
  for (std::size_t rank = 0; rank < r.ranking.size(); ++rank) {
    const SweepResult& c = r.candidates[r.ranking[rank]];
    const PairedComparison& p = c.paired.paired;
    char head[32];
    std::snprintf(head, sizeof head, "%4zu  %-4s  ", rank + 1, c.name.c_str());
    out += head;
    for (std::size_t i = 0; i < r.keys.size(); ++i) {
      std::string v = short_number(c.values[i]);
      out += v + std::string(r.keys[i].size() > v.size() ? r.keys[i].size() - v.size() : 0, ' ') +
             "  ";
    }
    char tail[160];
    std::snprintf(tail, sizeof tail, "%5d   %11s  %-16s %6.4f  %6.4f  %s\n", p.pairs,
                  p.mean_difference ? signed_fixed(*p.mean_difference, 2).c_str() : "-",
                  interval_cell(p.difference_ci).c_str(), p.wilcoxon.p_value, c.p_holm,
                  verdict_name(c.verdict));
    out += tail;
  }
  out += "\n";
  for (const QualityRanking& q : r.quality_rankings) {
    out += q.figure + (q.lower_is_better ? " (lower is better):" : " (higher is better):");
    for (std::size_t i = 0; i < q.order.size() && i < 5; ++i)
      out += " " + q.order[i].first + " " + quality_value_text(q.order[i].second) +
             (i + 1 < std::min<std::size_t>(5, q.order.size()) ? ";" : "");
    out += "\n";
  }
  out += "\nbase      ";
  for (std::size_t i = 0; i < r.keys.size(); ++i)
    out += (i ? ", " : "") + r.keys[i] + " = " + format_number(r.base_values[i]);
  out += "\nbest      ";
  if (r.best) {
    const SweepResult& b = r.candidates[*r.best];
    out += b.name + " (mean difference " + signed_fixed(*b.paired.paired.mean_difference, 2) +
           " goals, " + verdict_name(b.verdict) + " after Holm's correction over " +
           std::to_string(r.candidates.size()) + " candidates)\n";
  } else {
    out += "base: no candidate beat the unchanged config on average\n";
  }
  if (r.missing_pairs > 0)
    out += "warning   " + std::to_string(r.missing_pairs) +
           " matches have no partner (a failed or unplayed match); they are left out\n";
  return out;
}

}  // namespace arena
