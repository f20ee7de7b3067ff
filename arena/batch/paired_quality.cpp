// The paired game-quality figures of an A/B comparison (paired_quality.h).
#include "arena/batch/paired_quality.h"

#include <cstdio>
#include <map>

#include "sim/wire/random_stream.h"

namespace arena {

namespace {

constexpr int kResamples = 2000;  // as the totals: the second decimal of a 95 % interval

std::string name_at(const Json& e, const char* key) {
  return e.contains(key) && e.at(key).is_string() ? e.at(key).get<std::string>() : "";
}

// A's or B's figures in one line, under its pairing key "opponent|seed|colour".
struct Side {
  std::string opponent;
  std::string key;
  std::vector<MatchFigure> figures;
};

std::optional<Side> side_of(const Json& e, const std::string& team) {
  const std::string yellow = name_at(e, "yellow"), blue = name_at(e, "blue");
  if ((yellow != team && blue != team) || !e.contains("seed") || !e.at("seed").is_number())
    return std::nullopt;
  const std::string opponent = yellow == team ? blue : yellow;
  if (opponent == "A" || opponent == "B") return std::nullopt;  // A against B is no pair
  std::optional<std::vector<MatchFigure>> figures = match_figures(e, team);
  if (!figures) return std::nullopt;
  const std::string key = opponent + "|" + std::to_string(e.at("seed").get<std::uint64_t>()) + "|" +
                          (yellow == team ? "yellow" : "blue");
  return Side{opponent, key, std::move(*figures)};
}

// The pairs of one group, each as A's and B's figures.
using Pairs = std::vector<std::pair<const Side*, const Side*>>;

PairedQualityFigure compare_figure(const QualityFigure& kind, std::size_t i, const Pairs& pairs,
                                   const std::string& stream) {
  PairedQualityFigure f;
  f.figure = kind.figure;
  f.kind = kind.kind;
  f.target = kind.target;
  if (kind.kind == QualityFigureKind::kProportion) {
    double as = 0, at = 0, bs = 0, bt = 0;
    for (const auto& [a, b] : pairs) {
      as += a->figures[i].successes;
      at += a->figures[i].trials;
      bs += b->figures[i].successes;
      bt += b->figures[i].trials;
    }
    f.a_successes = static_cast<std::int64_t>(as);
    f.a_trials = static_cast<std::int64_t>(at);
    f.b_successes = static_cast<std::int64_t>(bs);
    f.b_trials = static_cast<std::int64_t>(bt);
    f.difference_ci =
        newcombe_difference_interval(f.a_successes, f.a_trials, f.b_successes, f.b_trials);
    return f;
  }
  std::vector<double> a, b;
  for (const auto& [pa, pb] : pairs) {
    a.push_back(pa->figures[i].value);
    b.push_back(pb->figures[i].value);
  }
  sim::wire::RandomStream rng(0, stream);
  f.paired = compare_paired(a, b, ComparisonConfig{0.05, 0.8, kResamples}, rng);
  return f;
}

PairedQuality compare_group(const std::string& name, const Pairs& pairs,
                            const std::string& digest) {
  PairedQuality q{name, static_cast<int>(pairs.size()), {}};
  const std::vector<QualityFigure> kinds = quality_figure_kinds();
  for (std::size_t i = 0; i < kinds.size(); ++i)
    q.figures.push_back(compare_figure(
        kinds[i], i, pairs, "ab quality/" + digest + "/" + name + "/" + kinds[i].figure));
  return q;
}

std::string format(const char* pattern, double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, v);
  return buffer;
}

double share(std::int64_t s, std::int64_t n) {
  return n > 0 ? static_cast<double>(s) / n : 0.0;
}

}  // namespace

std::vector<PairedQuality> paired_quality(const std::vector<Json>& entries,
                                          const std::vector<std::string>& opponents,
                                          const std::string& digest) {
  std::vector<Side> a_sides, b_sides;
  for (const Json& e : entries) {
    if (std::optional<Side> s = side_of(e, "A")) a_sides.push_back(std::move(*s));
    if (std::optional<Side> s = side_of(e, "B")) b_sides.push_back(std::move(*s));
  }
  std::map<std::string, const Side*> b_by_key;
  for (const Side& s : b_sides) b_by_key[s.key] = &s;
  std::map<std::string, Pairs> by_opponent;
  Pairs all;
  for (const Side& a : a_sides) {
    const auto b = b_by_key.find(a.key);
    if (b == b_by_key.end()) continue;
    by_opponent[a.opponent].emplace_back(&a, b->second);
    all.emplace_back(&a, b->second);
  }
  std::vector<PairedQuality> out;
  for (const std::string& o : opponents) out.push_back(compare_group(o, by_opponent[o], digest));
  out.push_back(compare_group("overall", all, digest));
  return out;
}

std::string paired_side_text(const PairedQualityFigure& f, bool b) {
  if (f.kind == QualityFigureKind::kProportion) {
    const std::int64_t s = b ? f.b_successes : f.a_successes, n = b ? f.b_trials : f.a_trials;
    if (n == 0) return "\u2013";
    return format("%.1f%%", 100 * share(s, n)) + " (" + std::to_string(s) + "/" +
           std::to_string(n) + ")";
  }
  const std::optional<double>& v = b ? f.paired.mean_b : f.paired.mean_a;
  if (!v) return "\u2013";
  return f.kind == QualityFigureKind::kShare ? format("%.1f%%", 100 * *v) : format("%.2f", *v);
}

std::string paired_difference_text(const PairedQualityFigure& f) {
  if (f.kind == QualityFigureKind::kProportion) {
    if (!f.difference_ci) return "\u2013";
    const double d = share(f.b_successes, f.b_trials) - share(f.a_successes, f.a_trials);
    return format("%+.1f%%", 100 * d) + " [" + format("%.1f%%", 100 * f.difference_ci->low) + ", " +
           format("%.1f%%", 100 * f.difference_ci->high) + "]";
  }
  const PairedComparison& p = f.paired;
  if (!p.mean_difference) return "\u2013";
  const double scale = f.kind == QualityFigureKind::kShare ? 100.0 : 1.0;
  const char* pattern = f.kind == QualityFigureKind::kShare ? "%.1f%%" : "%.2f";
  std::string s =
      format(f.kind == QualityFigureKind::kShare ? "%+.1f%%" : "%+.2f", scale * *p.mean_difference);
  if (p.difference_ci)
    s += std::string(" [") + format(pattern, scale * p.difference_ci->low) + ", " +
         format(pattern, scale * p.difference_ci->high) + "]";
  return s + format(" p=%.4f", p.wilcoxon.p_value);
}

bool paired_difference_clear(const PairedQualityFigure& f) {
  if (f.kind == QualityFigureKind::kProportion)
    return f.difference_ci && (f.difference_ci->low > 0 || f.difference_ci->high < 0);
  return f.paired.verdict != Verdict::kNoDifference;
}

Json to_json(const std::vector<PairedQuality>& quality) {
  Json groups = Json::array();
  for (const PairedQuality& q : quality) {
    Json figures = Json::array();
    for (const PairedQualityFigure& f : q.figures) {
      Json j = {{"figure", f.figure}, {"target", f.target}, {"clear", paired_difference_clear(f)}};
      const auto ci = [](const std::optional<Interval>& i) {
        return i ? Json::array({i->low, i->high}) : Json(nullptr);
      };
      if (f.kind == QualityFigureKind::kProportion) {
        j["kind"] = "proportion";
        j["a"] = {{"successes", f.a_successes}, {"trials", f.a_trials}};
        j["b"] = {{"successes", f.b_successes}, {"trials", f.b_trials}};
        j["difference_ci_95"] = ci(f.difference_ci);
        j["interval"] = "Newcombe hybrid score";
      } else {
        const PairedComparison& p = f.paired;
        const auto opt = [](const std::optional<double>& v) {
          return v ? Json(*v) : Json(nullptr);
        };
        j["kind"] = f.kind == QualityFigureKind::kShare ? "share" : "per_20_min";
        j["pairs"] = p.pairs;
        j["mean_a"] = opt(p.mean_a);
        j["mean_b"] = opt(p.mean_b);
        j["mean_difference_b_minus_a"] = opt(p.mean_difference);
        j["difference_ci_95"] = ci(p.difference_ci);
        j["wilcoxon_p"] = p.wilcoxon.p_value;
      }
      figures.push_back(std::move(j));
    }
    groups.push_back({{"opponent", q.opponent}, {"pairs", q.pairs}, {"figures", figures}});
  }
  return groups;
}

std::string paired_quality_text(const std::vector<PairedQuality>& quality) {
  std::string out =
      "game quality, B - A on the paired matches (95 % intervals; each figure its own test, not "
      "corrected over the figures; ! = the interval excludes 0)\n";
  for (const PairedQuality& q : quality) {
    out += "  " + q.opponent + ", " + std::to_string(q.pairs) + " pairs\n";
    for (const PairedQualityFigure& f : q.figures) {
      if (!f.target && f.figure.rfind("goals", 0) != 0 && f.figure.rfind("shots per", 0) != 0 &&
          f.figure.rfind("possession", 0) != 0)
        continue;
      char label[80];
      std::snprintf(label, sizeof label, "    %s %-58s", paired_difference_clear(f) ? "!" : " ",
                    f.figure.c_str());
      out += label + paired_side_text(f, false) + " -> " + paired_side_text(f, true) + "  B - A " +
             paired_difference_text(f) + "\n";
    }
  }
  return out;
}

}  // namespace arena
