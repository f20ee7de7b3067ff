// The adaptation regret report (regret.h).
#include "arena/regret.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "stp/plays/outcome_reward.h"
#include "stp/plays/play.h"

namespace arena {

namespace {

using stp::plays::Playbook;

bool requires_offense(const stp::plays::Conjunction& c) {
  return std::any_of(c.begin(), c.end(), [](const stp::plays::Literal& l) {
    return !l.negated && l.call.id == stp::world::PredicateId::kOffense;
  });
}

const Playbook& playbook_of(const SpecTeam& t) {
  return *t.as_yellow.setup.config.playbook;
}

Result<SpecTeam> variant(const std::filesystem::path& path, const std::string& name,
                         const MatchConfig& match,
                         const std::function<void(stp::TeamConfig&)>& change) {
  Result<SpecTeam> t = load_spec_team(name, path, match);
  if (!t.ok()) return t;
  change(t.value().as_yellow.setup.config);
  change(t.value().as_blue.setup.config);
  return t;
}

// The team's side of a journal line and the opponent, or nothing.
struct Side {
  std::string team, opponent, colour;
};
Side side_of(const Json& e, const std::set<std::string>& opponents) {
  const std::string y = e.at("yellow").get<std::string>();
  const std::string b = e.at("blue").get<std::string>();
  if (opponents.count(b) != 0 && opponents.count(y) == 0) return {y, b, "yellow"};
  if (opponents.count(y) != 0 && opponents.count(b) == 0) return {b, y, "blue"};
  return {};
}

double result_reward(const std::string& word) {
  const std::optional<stp::plays::PlayResult> r = stp::plays::play_result_from(word);
  return r ? stp::plays::outcome_reward(*r) : 0.0;
}

// The weights of the offensive entries from a record's "weights" (by playbook entry), or nothing
// when the record has none (a journal written before they were recorded).
std::optional<std::vector<double>> offensive_weights(const Json& record,
                                                     const std::vector<std::size_t>& entries) {
  if (!record.contains("weights") || !record.at("weights").is_array()) return std::nullopt;
  const Json& w = record.at("weights");
  std::vector<double> out;
  for (std::size_t k : entries) {
    if (k >= w.size() || !w[k].is_number()) return std::nullopt;
    out.push_back(w[k].get<double>());
  }
  return out;
}

// A run's selections and, when every offensive record has them, the offensive plays' weights
// after each offensive selection (in offensive_entries order; empty otherwise).
struct WeightedRun {
  SelectionRun selections;
  std::vector<std::vector<double>> weights;
};

WeightedRun run_of(const Json& plays, const std::set<std::string>& offensive,
                   const std::vector<std::size_t>& offensive_index) {
  WeightedRun run;
  if (!plays.contains("records")) return run;
  bool weighted = true;
  for (const Json& r : plays.at("records")) {
    const std::string name = r.at("play").get<std::string>();
    if (offensive.count(name) == 0) continue;
    run.selections.plays.push_back(name);
    run.selections.rewards.push_back(result_reward(r.at("result").get<std::string>()));
    std::optional<std::vector<double>> w = offensive_weights(r, offensive_index);
    weighted = weighted && w.has_value();
    if (weighted) run.weights.push_back(std::move(*w));
  }
  if (!weighted) run.weights.clear();
  return run;
}

// The mean trajectory of each offensive play over the runs (WeightTrajectory), up to the
// shortest run; empty when a run has no weights.
std::vector<WeightTrajectory> trajectories(const std::vector<WeightedRun>& runs,
                                           const std::vector<std::string>& offensive,
                                           const std::vector<double>& initial) {
  if (runs.empty()) return {};
  std::size_t k_max = runs.front().weights.size();
  for (const WeightedRun& r : runs) {
    if (r.weights.size() != r.selections.plays.size()) return {};
    k_max = std::min(k_max, r.weights.size());
  }
  std::vector<WeightTrajectory> out;
  for (std::size_t j = 0; j < offensive.size(); ++j) {
    WeightTrajectory t;
    t.play = offensive[j];
    t.mean.push_back(initial[j]);
    for (std::size_t k = 0; k < k_max; ++k) {
      double sum = 0.0;
      for (const WeightedRun& r : runs) sum += r.weights[k][j];
      t.mean.push_back(sum / static_cast<double>(runs.size()));
    }
    out.push_back(std::move(t));
  }
  return out;
}

std::vector<SelectionRun> selections_of(const std::vector<WeightedRun>& runs) {
  std::vector<SelectionRun> out;
  for (const WeightedRun& r : runs) out.push_back(r.selections);
  return out;
}

std::vector<TableRow> table(const std::vector<const Json*>& usages,
                            const std::vector<std::string>& offensive) {
  std::vector<TableRow> rows;
  double total = 0.0;
  for (const std::string& play : offensive) {
    TableRow row;
    row.play = play;
    int n = 0;
    for (const Json* u : usages) {
      if (u == nullptr || !u->is_array()) continue;
      for (const Json& r : *u) {
        if (r.at("play") != play) continue;
        row.weight += r.at("weight").get<double>();
        row.selections += r.at("selections").get<double>();
        ++n;
      }
    }
    if (n > 0) {
      row.weight /= n;
      row.selections /= n;
    }
    total += row.selections;
    rows.push_back(row);
  }
  for (TableRow& r : rows) r.selection_percent = total > 0 ? 100.0 * r.selections / total : 0.0;
  return rows;
}

Json curve_json(const RegretCurve& c) {
  return {{"runs", c.runs}, {"mean", c.mean}, {"low", c.low}, {"high", c.high}};
}

Json trajectories_json(const std::vector<WeightTrajectory>& trajectories) {
  Json j = Json::array();
  for (const WeightTrajectory& t : trajectories) j.push_back({{"play", t.play}, {"mean", t.mean}});
  return j;
}

Json table_json(const std::vector<TableRow>& rows) {
  Json j = Json::array();
  for (const TableRow& r : rows) {
    j.push_back({{"play", r.play},
                 {"weight", r.weight},
                 {"selections", r.selections},
                 {"selection_percent", r.selection_percent}});
  }
  return j;
}

std::string format_table(const std::vector<TableRow>& rows) {
  std::string out = "            Play                              weight    Sel    Sel %\n";
  char buffer[160];
  for (const TableRow& r : rows) {
    std::snprintf(buffer, sizeof buffer, "            %-32s %8.3f %6.1f %7.2f%%\n", r.play.c_str(),
                  r.weight, r.selections, r.selection_percent);
    out += buffer;
  }
  return out;
}

}  // namespace

std::vector<std::size_t> offensive_entries(const Playbook& book) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < book.entries.size(); ++i) {
    const auto& app = book.entries[i].play.applicable;
    if (!app.empty() && std::all_of(app.begin(), app.end(), requires_offense)) out.push_back(i);
  }
  return out;
}

std::vector<std::vector<double>> weights_after_each_record(
    const stp::plays::AdaptationConfig& adaptation, const Playbook& book,
    const std::vector<stp::plays::PlayRecord>& history) {
  if (adaptation.validate()) return {};
  std::vector<double> initial;
  for (const stp::plays::PlaybookEntry& e : book.entries) initial.push_back(e.weight);
  stp::plays::AdaptationRule rule(adaptation, initial);
  std::vector<std::vector<double>> out;
  for (const stp::plays::PlayRecord& r : history) {
    // A rejected update (a play out of range) changes nothing, as in the engine.
    if (r.credited && r.result) rule.update(r.play, *r.result, r.probability);
    if (r.late_result) rule.update(r.play, *r.late_result, r.probability);
    out.push_back(rule.weights());
  }
  return out;
}

RegretCurve regret_curve(const std::vector<SelectionRun>& runs, double best) {
  RegretCurve c;
  c.runs = static_cast<int>(runs.size());
  if (runs.empty()) return c;
  std::size_t k_max = runs.front().rewards.size();
  for (const SelectionRun& r : runs) k_max = std::min(k_max, r.rewards.size());
  std::vector<double> cumulative(runs.size(), 0.0);
  for (std::size_t k = 0; k < k_max; ++k) {
    std::vector<double> regret;
    for (std::size_t i = 0; i < runs.size(); ++i) {
      cumulative[i] += runs[i].rewards[k];
      regret.push_back(static_cast<double>(k + 1) * best - cumulative[i]);
    }
    const double m = *mean(regret);
    const double half =
        regret.size() > 1 ? 1.959964 * *sample_standard_deviation(regret) / std::sqrt(regret.size())
                          : 0.0;
    c.mean.push_back(m);
    c.low.push_back(m - half);
    c.high.push_back(m + half);
  }
  return c;
}

Result<TournamentSpec> regret_spec(const RegretSetup& s) {
  TournamentSpec spec;
  spec.name = "regret";
  spec.match = s.match;
  spec.match_json = s.match_json;
  spec.seeds = s.seeds;
  spec.journal_records = true;
  Result<SpecTeam> base = load_spec_team("team", s.team, s.match);
  if (!base.ok()) return InputError("--team: " + std::string(base.error().what()));
  const std::optional<Playbook>& book = base.value().as_yellow.setup.config.playbook;
  if (!book) return InputError("--team: " + s.team.string() + ": the team has no playbook");
  const std::vector<std::size_t> offensive = offensive_entries(*book);
  if (offensive.size() < 2)
    return InputError("--team: " + s.team.string() +
                      ": the playbook needs at least two offensive plays (APPLICABLE offense) to "
                      "compare");
  std::vector<stp::plays::RuleKind> rules = s.rules;
  if (rules.empty()) rules.push_back(base.value().as_yellow.setup.config.plays.adaptation.rule);
  for (stp::plays::RuleKind rule : rules) {
    Result<SpecTeam> t =
        variant(s.team, std::string("adaptive_") + stp::plays::to_string(rule), s.match,
                [&](stp::TeamConfig& c) { c.plays.adaptation.rule = rule; });
    if (!t.ok()) return t.error();
    spec.teams.push_back(t.value());
  }
  for (std::size_t k : offensive) {
    Result<SpecTeam> t =
        variant(s.team, "fixed" + std::to_string(k), s.match, [&](stp::TeamConfig& c) {
          Playbook& b = *c.playbook;
          std::vector<stp::plays::PlaybookEntry> kept;
          for (std::size_t i = 0; i < b.entries.size(); ++i) {
            const bool other_offense =
                i != k && std::find(offensive.begin(), offensive.end(), i) != offensive.end();
            if (!other_offense) kept.push_back(b.entries[i]);
          }
          b.entries = kept;
          c.plays.adaptation.rule = stp::plays::RuleKind::kFixed;
        });
    if (!t.ok()) return t.error();
    spec.teams.push_back(t.value());
  }
  const std::size_t players = spec.teams.size();
  if (s.opponents.empty()) return InputError("--opponent: name at least one opponent team config");
  for (const std::filesystem::path& o : s.opponents) {
    Result<SpecTeam> t = load_spec_team(o.stem().string(), o, s.match);
    if (!t.ok()) return InputError("--opponent: " + std::string(t.error().what()));
    for (const SpecTeam& other : spec.teams)
      if (other.name == t.value().name)
        return InputError("--opponent: the name '" + other.name + "' is taken; rename the file");
    spec.teams.push_back(t.value());
  }
  for (std::size_t o = players; o < spec.teams.size(); ++o)
    for (std::size_t p = 0; p < players; ++p) spec.pairings.emplace_back(p, o);
  seal(spec);
  return spec;
}

std::vector<OpponentRegret> regret_report(const TournamentSpec& spec,
                                          const std::vector<Json>& entries) {
  const Playbook& book = playbook_of(spec.teams.front());
  const std::vector<std::size_t> offensive_index = offensive_entries(book);
  std::vector<std::string> offensive;
  for (std::size_t k : offensive_index) offensive.push_back(book.entries[k].play.name);
  const std::set<std::string> offensive_set(offensive.begin(), offensive.end());
  std::set<std::string> opponents;
  std::vector<std::string> opponent_order;
  for (const SpecTeam& t : spec.teams) {
    if (t.name.rfind("adaptive_", 0) != 0 && t.name.rfind("fixed", 0) != 0) {
      opponents.insert(t.name);
      opponent_order.push_back(t.name);
    }
  }
  // By opponent and team: the runs, and the usage tables.
  std::map<std::string, std::map<std::string, std::vector<WeightedRun>>> runs;
  std::map<std::string, std::map<std::string, std::vector<const Json*>>> half, end;
  for (const Json& e : entries) {
    if (e.contains("error")) continue;
    const Side s = side_of(e, opponents);
    if (s.team.empty()) continue;
    const Json& plays = e.at("plays").at(s.colour);
    runs[s.opponent][s.team].push_back(run_of(plays, offensive_set, offensive_index));
    half[s.opponent][s.team].push_back(
        plays.contains("usage_half_time") ? &plays.at("usage_half_time") : nullptr);
    end[s.opponent][s.team].push_back(&plays.at("usage"));
  }
  std::vector<OpponentRegret> report;
  for (const std::string& opp : opponent_order) {
    OpponentRegret r;
    r.opponent = opp;
    for (std::size_t j = 0; j < offensive_index.size(); ++j) {
      PlayBaseline b;
      b.play = offensive[j];
      std::vector<double> rewards;
      for (const WeightedRun& w : runs[opp]["fixed" + std::to_string(offensive_index[j])]) {
        const SelectionRun& run = w.selections;
        for (std::size_t i = 0; i < run.plays.size(); ++i)
          if (run.plays[i] == b.play) rewards.push_back(run.rewards[i]);
      }
      b.selections = static_cast<int>(rewards.size());
      b.mean_reward = mean(rewards).value_or(0.0);
      sim::wire::RandomStream rng(0, "regret/" + spec.digest + "/" + opp + "/" + b.play);
      b.ci = bootstrap_mean_interval(rewards, 0.95, 2000, rng);
      r.baselines.push_back(b);
    }
    std::stable_sort(
        r.baselines.begin(), r.baselines.end(),
        [](const PlayBaseline& a, const PlayBaseline& b) { return a.mean_reward > b.mean_reward; });
    const double best = r.baselines.empty() ? 0.0 : r.baselines.front().mean_reward;
    for (const SpecTeam& t : spec.teams) {
      if (t.name.rfind("adaptive_", 0) != 0) continue;
      RuleResult rule;
      rule.rule = t.name.substr(9);
      const std::vector<WeightedRun>& weighted_runs = runs[opp][t.name];
      const std::vector<SelectionRun> team_runs = selections_of(weighted_runs);
      rule.regret = regret_curve(team_runs, best);
      std::vector<double> initial;
      for (std::size_t k : offensive_index) initial.push_back(playbook_of(t).entries[k].weight);
      rule.weights = trajectories(weighted_runs, offensive, initial);
      std::vector<double> all;
      for (const SelectionRun& run : team_runs)
        all.insert(all.end(), run.rewards.begin(), run.rewards.end());
      rule.mean_reward = mean(all).value_or(0.0);
      rule.half_time = table(half[opp][t.name], offensive);
      rule.end = table(end[opp][t.name], offensive);
      std::vector<TableRow> ranked = rule.end;
      std::stable_sort(ranked.begin(), ranked.end(),
                       [](const TableRow& a, const TableRow& b) { return a.weight > b.weight; });
      for (const TableRow& row : ranked) rule.ranking.push_back(row.play);
      r.rules.push_back(std::move(rule));
    }
    report.push_back(std::move(r));
  }
  return report;
}

Json to_json(const std::vector<OpponentRegret>& report) {
  Json out = Json::array();
  for (const OpponentRegret& r : report) {
    Json baselines = Json::array();
    for (const PlayBaseline& b : r.baselines) {
      baselines.push_back({{"play", b.play},
                           {"selections", b.selections},
                           {"mean_reward", b.mean_reward},
                           {"ci_95", b.ci ? Json{b.ci->low, b.ci->high} : Json(nullptr)}});
    }
    Json rules = Json::array();
    for (const RuleResult& rule : r.rules) {
      rules.push_back({{"rule", rule.rule},
                       {"mean_reward", rule.mean_reward},
                       {"regret", curve_json(rule.regret)},
                       {"final_regret",
                        rule.regret.mean.empty() ? Json(nullptr) : Json(rule.regret.mean.back())},
                       {"weight_trajectories", trajectories_json(rule.weights)},
                       {"table_half_time", table_json(rule.half_time)},
                       {"table_end", table_json(rule.end)},
                       {"ranking", rule.ranking}});
    }
    out.push_back({{"opponent", r.opponent}, {"baselines", baselines}, {"rules", rules}});
  }
  return out;
}

std::string format_regret(const std::vector<OpponentRegret>& report) {
  std::string out;
  char buffer[200];
  for (const OpponentRegret& r : report) {
    out += "against " + r.opponent + "\n  fixed plays (mean reward per selection, 95% CI):\n";
    for (const PlayBaseline& b : r.baselines) {
      std::snprintf(buffer, sizeof buffer, "    %-32s %5.3f [%5.3f, %5.3f]  n=%d\n", b.play.c_str(),
                    b.mean_reward, b.ci ? b.ci->low : 0.0, b.ci ? b.ci->high : 0.0, b.selections);
      out += buffer;
    }
    for (const RuleResult& rule : r.rules) {
      const RegretCurve& c = rule.regret;
      std::snprintf(buffer, sizeof buffer,
                    "  %s: mean reward %.3f per offensive selection; regret after %zu selections "
                    "%.2f [%.2f, %.2f] over %d runs\n",
                    rule.rule.c_str(), rule.mean_reward, c.mean.size(),
                    c.mean.empty() ? 0.0 : c.mean.back(), c.low.empty() ? 0.0 : c.low.back(),
                    c.high.empty() ? 0.0 : c.high.back(), c.runs);
      out += buffer;
      out += "    weights at half time (Tables 9 and 10):\n" + format_table(rule.half_time);
      out += "    at the end:\n" + format_table(rule.end);
      out += "    ranking by final weight: ";
      for (std::size_t i = 0; i < rule.ranking.size(); ++i)
        out += (i ? ", " : "") + rule.ranking[i];
      out += "\n";
    }
  }
  if (report.size() >= 2 && !report[0].rules.empty() && !report[1].rules.empty()) {
    const bool same = report[0].rules[0].ranking == report[1].rules[0].ranking;
    out += std::string("\nadaptation ranks the plays ") + (same ? "the same" : "differently") +
           " against " + report[0].opponent + " and " + report[1].opponent + " (" +
           report[0].rules[0].rule + ")\n";
  }
  return out;
}

}  // namespace arena
