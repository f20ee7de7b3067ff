// The A/B comparison (ab.h).
#include "arena/batch/ab.h"

#include <cmath>
#include <cstdio>
#include <map>

#include "arena/io/number_format.h"

namespace arena {

namespace {

// Goal difference of `team` in a journal line.
std::optional<double> goal_difference_of(const Json& e, const std::string& team) {
  if (e.contains("error") || !e.contains("score")) return std::nullopt;
  const int y = e.at("score").at("yellow").get<int>();
  const int b = e.at("score").at("blue").get<int>();
  if (e.at("yellow") == team) return y - b;
  if (e.at("blue") == team) return b - y;
  return std::nullopt;
}

std::string opponent_of(const Json& e) {
  const std::string y = e.at("yellow").get<std::string>();
  return y == "A" || y == "B" ? e.at("blue").get<std::string>() : y;
}

void count(Rates& r, double gd) {
  if (gd > 0) {
    ++r.wins;
  } else if (gd < 0) {
    ++r.losses;
  } else {
    ++r.draws;
  }
}

// The pairs of one group: A's and B's goal differences on the same (opponent, seed, colour).
struct Pairs {
  std::vector<double> a, b;
  Rates ra, rb;
};

AbComparison compare(const std::string& name, const Pairs& p, int opponents,
                     const std::string& digest) {
  AbComparison c;
  c.opponent = name;
  c.a = p.ra;
  c.b = p.rb;
  sim::wire::RandomStream rng(0, "ab/" + digest + "/" + name);
  c.paired = compare_paired(p.a, p.b, ComparisonConfig{}, rng);
  c.p_corrected = c.paired.wilcoxon.p_value;
  if (c.paired.seeds_needed) {
    const std::int64_t per_seed = 2 * std::max(1, opponents);
    c.seeds_needed = (*c.paired.seeds_needed + per_seed - 1) / per_seed;
  }
  return c;
}

std::string p_text(double p) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, p < 0.001 ? "%.1e" : "%.4f", p);
  return buffer;
}

// The verdict on the corrected p: significant below alpha, B better when its signed ranks
// outweigh A's.
void decide(AbComparison& c, int seeds_run) {
  const PairedComparison& p = c.paired;
  const double alpha = ComparisonConfig{}.alpha;
  const bool significant = c.p_corrected < alpha && p.wilcoxon.w_plus != p.wilcoxon.w_minus;
  std::string test =
      "Wilcoxon signed-rank on B - A, W+ = " + signed_fixed(p.wilcoxon.w_plus, 1).substr(1) +
      ", p = " + p_text(p.wilcoxon.p_value);
  if (c.family > 1)
    test += ", Holm-corrected over " + std::to_string(c.family) +
            " opponents p = " + p_text(c.p_corrected);
  test += ", n = " + std::to_string(p.pairs) + " pairs";
  if (significant) {
    c.verdict = p.wilcoxon.w_plus > p.wilcoxon.w_minus ? Verdict::kBBetter : Verdict::kABetter;
    c.verdict_text =
        std::string(c.verdict == Verdict::kBBetter ? "B better" : "A better") + " (" + test + ")";
    return;
  }
  c.verdict = Verdict::kNoDifference;
  c.verdict_text = "no significant difference at this sample size";
  const double effect = p.mean_difference ? std::abs(*p.mean_difference) : 0.0;
  if (!c.seeds_needed || effect == 0.0) {
    c.verdict_text += " (no effect observed";
  } else if (*c.seeds_needed <= seeds_run) {
    c.verdict_text += " (the observed effect of " + signed_fixed(effect, 2).substr(1) +
                      " goals is within the noise; run more seeds";
  } else {
    c.verdict_text += " (about " + std::to_string(*c.seeds_needed) +
                      " seeds would be needed to detect the observed effect of " +
                      signed_fixed(effect, 2).substr(1) + " goals";
  }
  c.verdict_text += "; " + test + ")";
}

Json rates_json(const Rates& r) {
  const double n = std::max(1, r.played());
  return {{"wins", r.wins},         {"draws", r.draws},         {"losses", r.losses},
          {"win_rate", r.wins / n}, {"draw_rate", r.draws / n}, {"loss_rate", r.losses / n}};
}

Json opt(const std::optional<double>& v) {
  return v ? Json(*v) : Json(nullptr);
}

Json comparison_json(const AbComparison& c) {
  const PairedComparison& p = c.paired;
  Json j = {{"opponent", c.opponent},
            {"pairs", p.pairs},
            {"mean_goal_difference_a", opt(p.mean_a)},
            {"mean_goal_difference_b", opt(p.mean_b)},
            {"mean_difference_b_minus_a", opt(p.mean_difference)},
            {"difference_ci_95",
             p.difference_ci ? Json{p.difference_ci->low, p.difference_ci->high} : Json(nullptr)},
            {"wilcoxon_p", p.wilcoxon.p_value},
            {"sign_test_p", p.sign_test_p},
            {"a", rates_json(c.a)},
            {"b", rates_json(c.b)},
            {"wilcoxon_w_plus", p.wilcoxon.w_plus},
            {"wilcoxon_p_corrected", c.p_corrected},
            {"corrected_over", c.family},
            {"verdict", c.verdict == Verdict::kABetter   ? "a_better"
                        : c.verdict == Verdict::kBBetter ? "b_better"
                                                         : "no_difference"},
            {"verdict_text", c.verdict_text}};
  j["seeds_needed"] = c.seeds_needed ? Json(*c.seeds_needed) : Json(nullptr);
  return j;
}

std::string row(const AbComparison& c) {
  const PairedComparison& p = c.paired;
  char buffer[256];
  std::snprintf(
      buffer, sizeof buffer, "%-14s %5d %8s %8s %8s  [%6s, %6s] %7.4f %7.4f  %d/%d/%d  %d/%d/%d\n",
      c.opponent.c_str(), p.pairs, p.mean_a ? signed_fixed(*p.mean_a, 2).c_str() : "-",
      p.mean_b ? signed_fixed(*p.mean_b, 2).c_str() : "-",
      p.mean_difference ? signed_fixed(*p.mean_difference, 2).c_str() : "-",
      p.difference_ci ? signed_fixed(p.difference_ci->low, 2).c_str() : "-",
      p.difference_ci ? signed_fixed(p.difference_ci->high, 2).c_str() : "-", p.wilcoxon.p_value,
      p.sign_test_p, c.a.wins, c.a.draws, c.a.losses, c.b.wins, c.b.draws, c.b.losses);
  return buffer;
}

}  // namespace

Result<TournamentSpec> ab_spec(const AbSetup& s) {
  TournamentSpec spec;
  spec.name = "ab";
  spec.match = s.match;
  spec.match_json = s.match_json;
  spec.seeds = s.seeds;
  for (const auto& [name, path] : {std::pair{"A", s.a}, std::pair{"B", s.b}}) {
    Result<SpecTeam> t = load_spec_team(name, path, s.match);
    if (!t.ok())
      return InputError(std::string("--") + (name[0] == 'A' ? "a" : "b") + ": " + t.error().what());
    spec.teams.push_back(t.value());
  }
  if (s.opponents.empty()) return InputError("--opponents: name at least one opponent team config");
  for (const std::filesystem::path& o : s.opponents) {
    const std::string name = o.stem().string();
    for (const SpecTeam& t : spec.teams) {
      if (t.name == name)
        return InputError("--opponents: " + o.string() + ": the name '" + name +
                          "' (the file's stem) is taken; rename the file");
    }
    Result<SpecTeam> t = load_spec_team(name, o, s.match);
    if (!t.ok()) return InputError("--opponents: " + std::string(t.error().what()));
    spec.teams.push_back(t.value());
  }
  for (std::size_t k = 2; k < spec.teams.size(); ++k) {
    spec.pairings.emplace_back(0, k);
    spec.pairings.emplace_back(1, k);
  }
  seal(spec);
  return spec;
}

AbReport ab_report(const TournamentSpec& spec, const std::vector<Json>& entries) {
  // Partners: the same opponent, seed and colour of A and of B.
  std::map<std::string, std::map<std::string, double>> gd_of;  // team -> "opp|seed|colour" -> gd
  for (const Json& e : entries) {
    const std::string opponent = opponent_of(e);
    for (const char* team : {"A", "B"}) {
      const std::optional<double> gd = goal_difference_of(e, team);
      if (!gd) continue;
      const std::string colour = e.at("yellow") == team ? "yellow" : "blue";
      gd_of[team][opponent + "|" + std::to_string(e.at("seed").get<std::uint64_t>()) + "|" +
                  colour] = *gd;
    }
  }
  AbReport report;
  std::map<std::string, Pairs> by_opponent;
  Pairs all;
  for (const auto& [key, a_gd] : gd_of["A"]) {
    const auto b = gd_of["B"].find(key);
    if (b == gd_of["B"].end()) {
      ++report.missing_pairs;
      continue;
    }
    Pairs& p = by_opponent[key.substr(0, key.find('|'))];
    for (Pairs* q : {&p, &all}) {
      q->a.push_back(a_gd);
      q->b.push_back(b->second);
      count(q->ra, a_gd);
      count(q->rb, b->second);
    }
  }
  for (const auto& [key, b_gd] : gd_of["B"])
    if (gd_of["A"].find(key) == gd_of["A"].end()) ++report.missing_pairs;
  const int opponents = static_cast<int>(spec.teams.size()) - 2;
  const int seeds = static_cast<int>(spec.seeds.size());
  std::vector<double> raw;
  for (std::size_t k = 2; k < spec.teams.size(); ++k) {
    const std::string& name = spec.teams[k].name;
    report.opponents.push_back(compare(name, by_opponent[name], 1, spec.digest));
    raw.push_back(report.opponents.back().paired.wilcoxon.p_value);
  }
  const std::vector<double> corrected = holm_adjust(raw);
  for (std::size_t i = 0; i < report.opponents.size(); ++i) {
    AbComparison& c = report.opponents[i];
    c.p_corrected = corrected[i];
    c.family = opponents;
    decide(c, seeds);
    report.gate_fails = report.gate_fails || c.verdict == Verdict::kABetter;
  }
  report.overall = compare("overall", all, opponents, spec.digest);
  decide(report.overall, seeds);
  std::vector<std::string> names;
  for (std::size_t k = 2; k < spec.teams.size(); ++k) names.push_back(spec.teams[k].name);
  report.quality = paired_quality(entries, names, spec.digest);
  return report;
}

Json to_json(const AbReport& r) {
  Json opponents = Json::array();
  for (const AbComparison& c : r.opponents) opponents.push_back(comparison_json(c));
  return {{"opponents", std::move(opponents)},
          {"overall", comparison_json(r.overall)},
          {"missing_pairs", r.missing_pairs},
          {"gate_fails", r.gate_fails},
          {"gate",
           "fails when any opponent's verdict is a_better after Holm's correction of the "
           "Wilcoxon p-values over the opponents"},
          {"difference",
           "b_minus_a: goal difference of B minus that of A on the same seed, "
           "colour and opponent; positive means B did better"},
          {"quality", to_json(r.quality)}};
}

std::string format_ab(const AbReport& r) {
  std::string out =
      "opponent       pairs   mean A   mean B   B - A   [95% CI]          wilcox    sign  A W/D/L  "
      "B W/D/L\n";
  for (const AbComparison& c : r.opponents) out += row(c);
  out += row(r.overall);
  out += "\n";
  for (const AbComparison& c : r.opponents)
    out += "verdict   " + c.opponent + ": " + c.verdict_text + "\n";
  out += "verdict   overall: " + r.overall.verdict_text + "\n";
  out += "          per-opponent verdicts are decided after Holm's correction over the " +
         std::to_string(r.opponents.size()) +
         " opponents; the gate fails when one of them is A better\n";
  if (r.missing_pairs > 0)
    out += "warning   " + std::to_string(r.missing_pairs) +
           " matches have no partner (a failed match); they are left out\n";
  if (!r.quality.empty()) out += "\n" + paired_quality_text(r.quality);
  return out;
}

}  // namespace arena
