// The adaptation regret report (regret.h).
#include "arena/batch/regret.h"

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

std::optional<stp::plays::PlayResult> result_of(const Json& j) {
  return j.is_string() ? stp::plays::play_result_from(j.get<std::string>()) : std::nullopt;
}

// One play record of a journal line, as the report reads it.
struct Record {
  std::size_t entry = 0;
  std::string play;
  double reward = 0.0;
  double end_s = 0.0;
  std::optional<std::vector<std::size_t>> applicable;
  std::optional<std::vector<double>> weights;  // every entry's, after the record
  ReplayRecord replay;
};

Record record_of(const Json& r) {
  Record out;
  out.entry = r.value("entry", std::size_t{0});
  out.play = r.at("play").get<std::string>();
  out.reward = result_reward(r.at("result").get<std::string>());
  out.end_s = r.value("end_t", r.value("t", 0.0));
  if (r.contains("applicable") && r.at("applicable").is_array())
    out.applicable = r.at("applicable").get<std::vector<std::size_t>>();
  if (r.contains("weights") && r.at("weights").is_array())
    out.weights = r.at("weights").get<std::vector<double>>();
  out.replay.entry = out.entry;
  out.replay.probability = r.value("p", 1.0);
  if (r.contains("updates")) {
    for (const Json& u : r.at("updates"))
      if (const auto res = result_of(u)) out.replay.updates.push_back(*res);
  } else if (r.value("credited", false)) {
    if (const auto res = result_of(r.at("result"))) out.replay.updates.push_back(*res);
  }
  return out;
}

// One match of a team against an opponent.
struct Run {
  std::uint64_t seed = 0;
  std::string colour;
  double goal_difference = 0.0;
  std::vector<Record> records;  // every play, offensive or not
  const Json* usage = nullptr;
  const Json* usage_half_time = nullptr;
};

Run run_of(const Json& e, const Side& s) {
  Run run;
  run.seed = e.at("seed").get<std::uint64_t>();
  run.colour = s.colour;
  if (e.contains("score")) {
    const int y = e.at("score").at("yellow").get<int>();
    const int b = e.at("score").at("blue").get<int>();
    run.goal_difference = s.colour == "yellow" ? y - b : b - y;
  }
  const Json& plays = e.at("plays").at(s.colour);
  if (plays.contains("records"))
    for (const Json& r : plays.at("records")) run.records.push_back(record_of(r));
  run.usage = plays.contains("usage") ? &plays.at("usage") : nullptr;
  run.usage_half_time = plays.contains("usage_half_time") ? &plays.at("usage_half_time") : nullptr;
  return run;
}

RunRate run_rate(const std::vector<double>& per_run) {
  RunRate r;
  r.runs = static_cast<int>(per_run.size());
  if (per_run.empty()) return r;
  r.mean = *mean(per_run);
  if (per_run.size() >= 2) {
    const double half = 1.959964 * *sample_standard_deviation(per_run) /
                        std::sqrt(static_cast<double>(per_run.size()));
    r.ci = Interval{r.mean - half, r.mean + half};
  }
  return r;
}

// The comparator of one selection: the best baseline value among the applicable offensive plays
// with a value, and which play that is; nothing without one.
std::optional<std::pair<double, std::size_t>> comparator(
    const Record& r, const std::vector<std::size_t>& offensive_index,
    const std::vector<std::optional<double>>& value) {
  if (!r.applicable) return std::nullopt;
  std::optional<std::pair<double, std::size_t>> best;
  for (std::size_t j = 0; j < offensive_index.size(); ++j) {
    if (std::find(r.applicable->begin(), r.applicable->end(), offensive_index[j]) ==
            r.applicable->end() ||
        !value[j])
      continue;
    if (!best || *value[j] > best->first) best = std::pair{*value[j], j};
  }
  return best;
}

std::optional<std::size_t> slot_of(const std::vector<std::size_t>& offensive_index,
                                   std::size_t entry) {
  const auto it = std::find(offensive_index.begin(), offensive_index.end(), entry);
  if (it == offensive_index.end()) return std::nullopt;
  return static_cast<std::size_t>(it - offensive_index.begin());
}

SelectionRun selections_of(const Run& run, const std::vector<std::size_t>& offensive_index,
                           const std::vector<std::string>& offensive,
                           const std::vector<std::optional<double>>& value) {
  SelectionRun s;
  for (const Record& r : run.records) {
    const std::optional<std::size_t> slot = slot_of(offensive_index, r.entry);
    if (!slot || offensive[*slot] != r.play) continue;
    const auto best = comparator(r, offensive_index, value);
    if (!best || !value[*slot]) {
      ++s.skipped;
      continue;
    }
    s.plays.push_back(r.play);
    s.rewards.push_back(r.reward);
    s.best.push_back(best->first);
    s.chosen.push_back(*value[*slot]);
  }
  return s;
}

// The sum of the rewards of a run's offensive selections, with a comparator or not.
double offensive_reward(const Run& run, const std::vector<std::size_t>& offensive_index,
                        const std::vector<std::string>& offensive) {
  double got = 0.0;
  for (const Record& rec : run.records) {
    const std::optional<std::size_t> slot = slot_of(offensive_index, rec.entry);
    if (slot && offensive[*slot] == rec.play) got += rec.reward;
  }
  return got;
}

// The weights of the offensive plays at each time: those after the last record that ended by
// then (the playbook's before the first).
std::vector<WeightTrajectory> trajectories(const std::vector<Run>& runs,
                                           const std::vector<std::size_t>& offensive_index,
                                           const std::vector<std::string>& offensive,
                                           const std::vector<double>& initial,
                                           const std::vector<double>& times) {
  std::vector<WeightTrajectory> out;
  for (const Run& r : runs)
    for (const Record& rec : r.records)
      if (!rec.weights) return out;  // a journal without weights
  if (runs.empty()) return out;
  for (std::size_t j = 0; j < offensive.size(); ++j) out.push_back({offensive[j], {}, {}, {}});
  for (double t : times) {
    std::vector<std::vector<double>> at(offensive.size());
    for (const Run& r : runs) {
      const std::vector<double>* w = nullptr;
      for (const Record& rec : r.records)
        if (rec.end_s <= t) w = &*rec.weights;
      for (std::size_t j = 0; j < offensive.size(); ++j) {
        const std::size_t e = offensive_index[j];
        at[j].push_back(w && e < w->size() ? (*w)[e] : initial[j]);
      }
    }
    for (std::size_t j = 0; j < offensive.size(); ++j) {
      out[j].mean.push_back(*mean(at[j]));
      out[j].low.push_back(*sample_quantile(at[j], 0.1));
      out[j].high.push_back(*sample_quantile(at[j], 0.9));
    }
  }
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

RegretCurve regret_curve(const std::vector<SelectionRun>& runs) {
  RegretCurve c;
  c.runs = static_cast<int>(runs.size());
  if (runs.empty()) return c;
  std::size_t k_max = runs.front().rewards.size();
  for (const SelectionRun& r : runs) k_max = std::min(k_max, r.rewards.size());
  std::vector<double> cumulative(runs.size(), 0.0);
  for (std::size_t k = 0; k < k_max; ++k) {
    std::vector<double> regret;
    for (std::size_t i = 0; i < runs.size(); ++i) {
      cumulative[i] += runs[i].best[k] - runs[i].chosen[k];
      regret.push_back(cumulative[i]);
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

namespace {

// A seed for the report's permutation tests from the spec's digest (its first 16 hex digits):
// the same journal gives the same p-values, a different spec a different stream.
std::uint64_t seed_of(const std::string& digest, const std::string& name) {
  std::uint64_t seed = 0;
  for (std::size_t i = 0; i < 16 && i < digest.size(); ++i) {
    const char ch = digest[i];
    const int v = ch >= '0' && ch <= '9' ? ch - '0' : (ch >= 'a' && ch <= 'f' ? ch - 'a' + 10 : 0);
    seed = seed * 16 + static_cast<std::uint64_t>(v);
  }
  for (char ch : name) seed = seed * 31 + static_cast<unsigned char>(ch);
  return seed;
}

constexpr int kPermutations = 9999;  // p resolution 1e-4
// Holm's first step over 8 plays needs p < 0.05 / 8; 1999 permutations resolve 5e-4.
constexpr int kMedianPermutations = 1999;
constexpr int kNullReplays = 999;      // p resolution 1e-3
constexpr int kTrajectoryPoints = 61;  // every 10 s of a 2 x 300 s match

std::string key_of(const Run& r) {
  return std::to_string(r.seed) + "|" + r.colour;
}

// `rule` against `none` on a per-match number, paired by (seed, colour); Holm is applied by the
// caller over the opponents.
VersusNone versus_none(const std::string& metric, const std::vector<Run>& none_runs,
                       const std::vector<double>& none_values, const std::vector<Run>& runs,
                       const std::vector<double>& values, const std::string& stream) {
  std::map<std::string, double> base;
  for (std::size_t i = 0; i < none_runs.size(); ++i) base[key_of(none_runs[i])] = none_values[i];
  std::vector<double> a, b;
  std::map<std::string, double> mine;
  for (std::size_t i = 0; i < runs.size(); ++i) mine[key_of(runs[i])] = values[i];
  for (const auto& [key, v] : mine) {
    const auto it = base.find(key);
    if (it == base.end()) continue;
    a.push_back(it->second);
    b.push_back(v);
  }
  VersusNone out;
  out.metric = metric;
  sim::wire::RandomStream rng(0, stream);
  out.paired = compare_paired(a, b, ComparisonConfig{}, rng);
  if (out.paired.seeds_needed) out.seeds_needed = (*out.paired.seeds_needed + 1) / 2;
  return out;
}

void decide(VersusNone& v, const std::string& rule, const std::string& opponent, int opponents) {
  TestVerdict& t = v.verdict;
  const PairedComparison& p = v.paired;
  t.test = "Wilcoxon signed-rank on " + v.metric + ", " + rule +
           " minus none, paired by seed and colour, Holm-corrected over " +
           std::to_string(opponents) + (opponents == 1 ? " opponent" : " opponents");
  t.statistic_name = "W+";
  t.statistic = p.wilcoxon.w_plus;
  t.p = v.p_holm;
  t.n = p.pairs;
  t.n_unit = "pairs (seed x colour)";
  if (p.pairs < 2) {
    t.tested = false;
    t.verdict =
        "not tested: " + rule + " and none have fewer than 2 matches in common against " + opponent;
    return;
  }
  const double d = p.mean_difference.value_or(0.0);
  t.significant = v.p_holm < t.alpha && p.wilcoxon.w_plus != p.wilcoxon.w_minus;
  char effect[96];
  std::snprintf(effect, sizeof effect, "mean difference %+.3f", d);
  if (t.significant) {
    t.verdict = rule + (p.wilcoxon.w_plus > p.wilcoxon.w_minus ? " beats" : " loses to") +
                " none against " + opponent + " on " + v.metric + " (" + effect + ")";
  } else {
    t.verdict = rule + " is not significantly different from none against " + opponent + " on " +
                v.metric + " (" + effect +
                (v.seeds_needed ? "; about " + std::to_string(*v.seeds_needed) +
                                      " seeds would be needed to detect it"
                                : std::string("; no seed count would detect it")) +
                ")";
  }
}

}  // namespace

RegretReport regret_report(const TournamentSpec& spec, const std::vector<Json>& entries) {
  const Playbook& book = playbook_of(spec.teams.front());
  const std::vector<std::size_t> offensive_index = offensive_entries(book);
  std::vector<std::string> offensive;
  for (std::size_t k : offensive_index) offensive.push_back(book.entries[k].play.name);
  std::set<std::string> opponents;
  std::vector<std::string> opponent_order;
  for (const SpecTeam& t : spec.teams) {
    if (t.name.rfind("adaptive_", 0) != 0 && t.name.rfind("fixed", 0) != 0) {
      opponents.insert(t.name);
      opponent_order.push_back(t.name);
    }
  }
  const double minutes = 2.0 * spec.match.world.referee.half_duration_s / 60.0;
  // By opponent and team: the runs, in journal order.
  std::map<std::string, std::map<std::string, std::vector<Run>>> runs;
  for (const Json& e : entries) {
    if (e.contains("error")) continue;
    const Side s = side_of(e, opponents);
    if (s.team.empty()) continue;
    runs[s.opponent][s.team].push_back(run_of(e, s));
  }
  RegretReport report;
  std::vector<OpponentSamples> samples;
  // The baselines' update lists by offensive play, all opponents together (the ranking null).
  std::vector<std::vector<std::vector<stp::plays::PlayResult>>> pool(offensive.size());
  for (const std::string& opp : opponent_order) {
    OpponentRegret r;
    r.opponent = opp;
    OpponentSamples sample{opp, {}};
    std::vector<std::optional<double>> value(offensive.size());
    for (std::size_t j = 0; j < offensive_index.size(); ++j) {
      PlayBaseline b;
      b.play = offensive[j];
      std::vector<double> rewards;
      for (const Run& run : runs[opp]["fixed" + std::to_string(offensive_index[j])]) {
        for (const Record& rec : run.records) {
          if (rec.play != b.play) continue;
          rewards.push_back(rec.reward);
          pool[j].push_back(rec.replay.updates);
        }
      }
      b.selections = static_cast<int>(rewards.size());
      b.mean_reward = mean(rewards).value_or(0.0);
      if (!rewards.empty()) value[j] = b.mean_reward;
      sim::wire::RandomStream rng(0, "regret/" + spec.digest + "/" + opp + "/" + b.play);
      b.ci = bootstrap_mean_interval(rewards, 0.95, 2000, rng);
      r.baselines.push_back(b);
      sample.plays.push_back({b.play, rewards});
    }
    r.median_test = median_play_test(sample.plays, kMedianPermutations,
                                     seed_of(spec.digest, "median/" + opp), report.alpha);
    samples.push_back(sample);
    std::stable_sort(
        r.baselines.begin(), r.baselines.end(),
        [](const PlayBaseline& a, const PlayBaseline& b) { return a.mean_reward > b.mean_reward; });
    // The match times of the weight trajectories: up to the last record's end in any run.
    double last_s = minutes * 60.0;
    for (const auto& [team, team_runs] : runs[opp])
      for (const Run& run : team_runs)
        for (const Record& rec : run.records) last_s = std::max(last_s, rec.end_s);
    for (int i = 0; i < kTrajectoryPoints; ++i)
      r.times_s.push_back(last_s * i / (kTrajectoryPoints - 1));
    std::map<std::vector<std::string>, ApplicabilityContext> contexts;
    std::vector<double> oracle_all, oracle_per_minute;
    for (const SpecTeam& t : spec.teams) {
      if (t.name.rfind("adaptive_", 0) != 0) continue;
      RuleResult rule;
      rule.rule = t.name.substr(9);
      const std::vector<Run>& team_runs = runs[opp][t.name];
      std::vector<SelectionRun> selection_runs;
      std::vector<double> count, per_selection, per_minute, gd, regret, realised;
      std::vector<double> all;
      for (const Run& run : team_runs) {
        SelectionRun s = selections_of(run, offensive_index, offensive, value);
        rule.skipped += s.skipped;
        const double k = static_cast<double>(s.rewards.size());
        double got = 0.0, pseudo = 0.0, real = 0.0, oracle = 0.0;
        for (std::size_t i = 0; i < s.rewards.size(); ++i) {
          got += s.rewards[i];
          pseudo += s.best[i] - s.chosen[i];
          real += s.best[i] - s.rewards[i];
          oracle += s.best[i];
          oracle_all.push_back(s.best[i]);
        }
        all.insert(all.end(), s.rewards.begin(), s.rewards.end());
        count.push_back(k);
        if (k > 0) {
          per_selection.push_back(got / k);
          regret.push_back(pseudo / k);
          realised.push_back(real / k);
        }
        per_minute.push_back(offensive_reward(run, offensive_index, offensive) / minutes);
        oracle_per_minute.push_back(oracle / minutes);
        gd.push_back(run.goal_difference);
        selection_runs.push_back(std::move(s));
        for (const Record& rec : run.records) {
          const std::optional<std::size_t> slot = slot_of(offensive_index, rec.entry);
          if (!slot || !rec.applicable) continue;
          const auto best = comparator(rec, offensive_index, value);
          if (!best) continue;
          std::vector<std::string> names;
          for (std::size_t j = 0; j < offensive_index.size(); ++j)
            if (std::find(rec.applicable->begin(), rec.applicable->end(), offensive_index[j]) !=
                rec.applicable->end())
              names.push_back(offensive[j]);
          ApplicabilityContext& c = contexts[names];
          c.plays = names;
          ++c.selections;
          c.best = offensive[best->second];
          c.value = best->first;
        }
      }
      rule.regret = regret_curve(selection_runs);
      rule.selections = run_rate(count);
      rule.reward_per_selection = run_rate(per_selection);
      rule.reward_per_minute = run_rate(per_minute);
      rule.goal_difference = run_rate(gd);
      rule.regret_per_selection = run_rate(regret);
      rule.realised_regret_per_selection = run_rate(realised);
      rule.mean_reward = mean(all).value_or(0.0);
      std::vector<double> initial;
      for (std::size_t k : offensive_index) initial.push_back(playbook_of(t).entries[k].weight);
      rule.weights = trajectories(team_runs, offensive_index, offensive, initial, r.times_s);
      std::vector<const Json*> half, end;
      for (const Run& run : team_runs) {
        half.push_back(run.usage_half_time);
        end.push_back(run.usage);
      }
      rule.half_time = table(half, offensive);
      rule.end = table(end, offensive);
      std::vector<TableRow> ranked = rule.end;
      std::stable_sort(ranked.begin(), ranked.end(),
                       [](const TableRow& a, const TableRow& b) { return a.weight > b.weight; });
      for (const TableRow& row : ranked) rule.ranking.push_back(row.play);
      r.rules.push_back(std::move(rule));
    }
    r.oracle.reward_per_selection = mean(oracle_all).value_or(0.0);
    r.oracle.reward_per_minute = run_rate(oracle_per_minute);
    for (const auto& [names, c] : contexts) r.oracle.contexts.push_back(c);
    std::stable_sort(r.oracle.contexts.begin(), r.oracle.contexts.end(),
                     [](const ApplicabilityContext& a, const ApplicabilityContext& b) {
                       return a.selections > b.selections;
                     });
    report.opponents.push_back(std::move(r));
  }
  // Each rule against none, Holm over the opponents, per metric.
  const int n_opp = static_cast<int>(opponent_order.size());
  for (const SpecTeam& t : spec.teams) {
    if (t.name.rfind("adaptive_", 0) != 0 || t.name == "adaptive_none") continue;
    if (!std::any_of(spec.teams.begin(), spec.teams.end(),
                     [](const SpecTeam& x) { return x.name == "adaptive_none"; }))
      break;
    const std::string rule = t.name.substr(9);
    for (const std::string metric : {"reward per minute", "goal difference per match"}) {
      std::vector<VersusNone*> family;
      for (std::size_t o = 0; o < opponent_order.size(); ++o) {
        const std::string& opp = opponent_order[o];
        const auto values = [&](const std::vector<Run>& rs) {
          std::vector<double> v;
          for (const Run& run : rs) {
            if (metric[0] == 'g') {
              v.push_back(run.goal_difference);
              continue;
            }
            v.push_back(offensive_reward(run, offensive_index, offensive) / minutes);
          }
          return v;
        };
        const std::vector<Run>& mine = runs[opp][t.name];
        const std::vector<Run>& none = runs[opp]["adaptive_none"];
        RuleResult* result = nullptr;
        for (RuleResult& rr : report.opponents[o].rules)
          if (rr.rule == rule) result = &rr;
        result->versus_none.push_back(
            versus_none(metric, none, values(none), mine, values(mine),
                        "regret/" + spec.digest + "/" + opp + "/" + rule + "/" + metric));
        family.push_back(&result->versus_none.back());
      }
      std::vector<double> raw;
      for (const VersusNone* v : family) raw.push_back(v->paired.wilcoxon.p_value);
      const std::vector<double> adjusted = holm_adjust(raw);
      for (std::size_t o = 0; o < family.size(); ++o) {
        family[o]->p_holm = adjusted[o];
        decide(*family[o], rule, opponent_order[o], n_opp);
      }
    }
  }
  report.best_play = best_play_permutation_test(samples, kPermutations,
                                                seed_of(spec.digest, "best-play"), report.alpha);
  // Tables 9 and 10 per rule: the rankings against the baseline-matched null.
  for (const SpecTeam& t : spec.teams) {
    if (t.name.rfind("adaptive_", 0) != 0) continue;
    std::vector<std::vector<ReplayRun>> replay_runs;
    std::vector<std::vector<std::vector<stp::plays::PlayResult>>> own(offensive.size());
    for (const std::string& opp : opponent_order) {
      std::vector<ReplayRun> rs;
      for (const Run& run : runs[opp][t.name]) {
        ReplayRun rr;
        for (const Record& rec : run.records) {
          rr.push_back(rec.replay);
          const std::optional<std::size_t> slot = slot_of(offensive_index, rec.entry);
          if (slot && offensive[*slot] == rec.play) own[*slot].push_back(rec.replay.updates);
        }
        rs.push_back(std::move(rr));
      }
      replay_runs.push_back(std::move(rs));
    }
    std::vector<double> initial;
    for (const stp::plays::PlaybookEntry& e : playbook_of(t).entries) initial.push_back(e.weight);
    const stp::plays::AdaptationConfig& rule = t.as_yellow.setup.config.plays.adaptation;
    RuleRanking ranking{t.name.substr(9), {}, {}};
    ranking.test = ranking_null_test(rule, initial, offensive_index, replay_runs, pool,
                                     kNullReplays, seed_of(spec.digest, t.name), report.alpha);
    ranking.own_results =
        ranking_null_test(rule, initial, offensive_index, replay_runs, own, kNullReplays,
                          seed_of(spec.digest, "own/" + t.name), report.alpha,
                          "this rule's own runs against all opponents pooled");
    report.rankings.push_back(std::move(ranking));
  }
  return report;
}

namespace {

Json interval_json(const std::optional<Interval>& i) {
  return i ? Json{i->low, i->high} : Json(nullptr);
}

Json rate_json(const RunRate& r) {
  return {{"mean", r.mean}, {"runs", r.runs}, {"ci_95", interval_json(r.ci)}};
}

Json curve_json(const RegretCurve& c) {
  return {{"runs", c.runs}, {"mean", c.mean}, {"low", c.low}, {"high", c.high}};
}

Json trajectories_json(const std::vector<WeightTrajectory>& trajectories) {
  Json j = Json::array();
  for (const WeightTrajectory& t : trajectories)
    j.push_back({{"play", t.play}, {"mean", t.mean}, {"p10", t.low}, {"p90", t.high}});
  return j;
}

Json median_json(const MedianTest& m) {
  Json rows = Json::array();
  for (const PlayVsMedian& r : m.rows) {
    rows.push_back({{"play", r.play},
                    {"mean_difference", r.welch.mean_difference},
                    {"t", std::isfinite(r.welch.t) ? Json(r.welch.t) : Json(nullptr)},
                    {"df", r.welch.df},
                    {"p_permutation", r.p_permutation},
                    {"p_holm", r.p_holm},
                    {"significant", r.significant}});
  }
  return {{"median_play", m.median_play},
          {"permutations", m.permutations},
          {"seed", m.seed},
          {"comparisons", rows},
          {"verdict", to_json(m.verdict)}};
}

Json versus_none_json(const VersusNone& v) {
  const PairedComparison& p = v.paired;
  return {{"metric", v.metric},
          {"pairs", p.pairs},
          {"mean_none", p.mean_a ? Json(*p.mean_a) : Json(nullptr)},
          {"mean_rule", p.mean_b ? Json(*p.mean_b) : Json(nullptr)},
          {"mean_difference", p.mean_difference ? Json(*p.mean_difference) : Json(nullptr)},
          {"difference_ci_95", interval_json(p.difference_ci)},
          {"wilcoxon_p", p.wilcoxon.p_value},
          {"p_holm", v.p_holm},
          {"sign_test_p", p.sign_test_p},
          {"seeds_needed", v.seeds_needed ? Json(*v.seeds_needed) : Json(nullptr)},
          {"verdict", to_json(v.verdict)}};
}

std::string rate_text(const RunRate& r, int digits) {
  char buffer[96];
  if (r.ci) {
    std::snprintf(buffer, sizeof buffer, "%.*f [%.*f, %.*f]", digits, r.mean, digits, r.ci->low,
                  digits, r.ci->high);
  } else {
    std::snprintf(buffer, sizeof buffer, "%.*f", digits, r.mean);
  }
  return buffer;
}

}  // namespace

Json to_json(const RegretReport& report) {
  Json opponents = Json::array();
  for (const OpponentRegret& r : report.opponents) {
    Json baselines = Json::array();
    for (const PlayBaseline& b : r.baselines) {
      baselines.push_back({{"play", b.play},
                           {"selections", b.selections},
                           {"mean_reward", b.mean_reward},
                           {"ci_95", interval_json(b.ci)}});
    }
    Json contexts = Json::array();
    for (const ApplicabilityContext& c : r.oracle.contexts) {
      contexts.push_back(
          {{"plays", c.plays}, {"selections", c.selections}, {"best", c.best}, {"value", c.value}});
    }
    Json rules = Json::array();
    for (const RuleResult& rule : r.rules) {
      Json versus = Json::array();
      for (const VersusNone& v : rule.versus_none) versus.push_back(versus_none_json(v));
      rules.push_back(
          {{"rule", rule.rule},
           {"mean_reward", rule.mean_reward},
           {"selections_per_match", rate_json(rule.selections)},
           {"reward_per_selection", rate_json(rule.reward_per_selection)},
           {"reward_per_minute", rate_json(rule.reward_per_minute)},
           {"goal_difference_per_match", rate_json(rule.goal_difference)},
           {"regret_per_selection", rate_json(rule.regret_per_selection)},
           {"realised_regret_per_selection", rate_json(rule.realised_regret_per_selection)},
           {"selections_without_comparator", rule.skipped},
           {"regret", curve_json(rule.regret)},
           {"versus_none", versus},
           {"weight_trajectories", trajectories_json(rule.weights)},
           {"table_half_time", table_json(rule.half_time)},
           {"table_end", table_json(rule.end)},
           {"ranking", rule.ranking}});
    }
    opponents.push_back({{"opponent", r.opponent},
                         {"baselines", baselines},
                         {"median_play_test", median_json(r.median_test)},
                         {"oracle",
                          {{"reward_per_selection", r.oracle.reward_per_selection},
                           {"reward_per_minute", rate_json(r.oracle.reward_per_minute)},
                           {"contexts", contexts}}},
                         {"weight_times_s", r.times_s},
                         {"rules", rules}});
  }
  Json rankings = Json::array();
  for (const RuleRanking& k : report.rankings) {
    rankings.push_back({{"rule", k.rule},
                        {"mean_final_weights", k.test.mean_final_weights},
                        {"null_mean", k.test.null_mean},
                        {"replays", k.test.replays},
                        {"seed", k.test.seed},
                        {"verdict", to_json(k.test.verdict)},
                        {"own_results_check",
                         {{"null_mean", k.own_results.null_mean},
                          {"seed", k.own_results.seed},
                          {"verdict", to_json(k.own_results.verdict)}}}});
  }
  const BestPlayTest& b = report.best_play;
  return {{"definition", "docs/regret.md"},
          {"alpha", report.alpha},
          {"opponents", opponents},
          {"best_play_between_opponents",
           {{"best", b.best},
            {"pooled_best", b.pooled_best},
            {"plays", b.plays},
            {"permutations", b.permutations},
            {"seed", b.seed},
            {"verdict", to_json(b.verdict)}}},
          {"ranking_between_opponents", rankings}};
}

std::string format_regret(const RegretReport& report) {
  std::string out;
  char buffer[240];
  for (const OpponentRegret& r : report.opponents) {
    out += "against " + r.opponent + "\n  fixed plays (mean reward per selection, 95% CI):\n";
    for (const PlayBaseline& b : r.baselines) {
      std::snprintf(buffer, sizeof buffer, "    %-32s %5.3f [%5.3f, %5.3f]  n=%d\n", b.play.c_str(),
                    b.mean_reward, b.ci ? b.ci->low : 0.0, b.ci ? b.ci->high : 0.0, b.selections);
      out += buffer;
    }
    out += "  verdict: " + verdict_line(r.median_test.verdict) + "\n";
    out +=
        "  per rule (mean over runs [95% CI]): selections/match; reward/selection; "
        "reward/minute; goal difference/match; contextual regret/selection\n";
    for (const RuleResult& rule : r.rules) {
      std::snprintf(
          buffer, sizeof buffer, "    %-10s %s; %s; %s; %s; %s\n", rule.rule.c_str(),
          rate_text(rule.selections, 1).c_str(), rate_text(rule.reward_per_selection, 3).c_str(),
          rate_text(rule.reward_per_minute, 3).c_str(), rate_text(rule.goal_difference, 2).c_str(),
          rate_text(rule.regret_per_selection, 3).c_str());
      out += buffer;
    }
    std::snprintf(buffer, sizeof buffer,
                  "    %-10s -; %.3f; %s; -; 0 (the best applicable fixed play at every "
                  "selection)\n",
                  "oracle", r.oracle.reward_per_selection,
                  rate_text(r.oracle.reward_per_minute, 3).c_str());
    out += buffer;
    for (const RuleResult& rule : r.rules) {
      if (rule.skipped > 0)
        out += "    " + rule.rule + ": " + std::to_string(rule.skipped) +
               " selections had no comparator (no applicable play with a baseline) and are left "
               "out\n";
      for (const VersusNone& v : rule.versus_none)
        out += "  verdict: " + verdict_line(v.verdict) + "\n";
    }
    for (const RuleResult& rule : r.rules) {
      out += "  " + rule.rule + ": weights at half time (Tables 9 and 10):\n" +
             format_table(rule.half_time);
      out += "    at the end:\n" + format_table(rule.end);
    }
  }
  out += "\nbetween the opponents\n";
  out += "  verdict: " + verdict_line(report.best_play.verdict) + "\n";
  for (const RuleRanking& k : report.rankings) {
    out += "  verdict (" + k.rule + ", Tables 9 and 10): " + verdict_line(k.test.verdict) + "\n";
    if (k.own_results.verdict.tested)
      out += "    check with the rule's own results: " + verdict_line(k.own_results.verdict) + "\n";
  }
  return out;
}

}  // namespace arena
