// The tested verdicts of the regret report (regret_verdicts.h).
#include "arena/batch/regret_verdicts.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <span>

#include "arena/io/number_format.h"
#include "sim/wire/random_stream.h"

namespace arena {

namespace {

// Fisher-Yates with the stream: every permutation equally likely.
void shuffle(std::vector<double>& v, sim::wire::RandomStream& rng) {
  for (std::size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[rng.below(i)]);
}

// T = sum_o [max_j m_o(j) - m_o(j*)] for means[o][j] and the pooled best j*.
double gain_statistic(const std::vector<std::vector<double>>& means, std::size_t pooled_best) {
  double t = 0.0;
  for (const std::vector<double>& m : means)
    t += *std::max_element(m.begin(), m.end()) - m[pooled_best];
  return t;
}

// The mean Kendall distance between the opponents' orderings, over all pairs of opponents.
double mean_kendall(const std::vector<std::vector<double>>& weights) {
  double sum = 0.0;
  int pairs = 0;
  for (std::size_t a = 0; a < weights.size(); ++a) {
    for (std::size_t b = a + 1; b < weights.size(); ++b) {
      sum += kendall_distance(weights[a], weights[b]).value_or(0.0);
      ++pairs;
    }
  }
  return pairs > 0 ? sum / pairs : 0.0;
}

std::vector<double> mean_over_runs(const std::vector<std::vector<double>>& finals,
                                   std::size_t size) {
  std::vector<double> m(size, 0.0);
  for (const std::vector<double>& f : finals)
    for (std::size_t j = 0; j < size; ++j) m[j] += f[j];
  if (!finals.empty())
    for (double& x : m) x /= static_cast<double>(finals.size());
  return m;
}

}  // namespace

std::string p_text(double p) {
  if (!(p >= 0.0)) return "-";
  char buffer[32];
  if (p < 0.001) {
    std::snprintf(buffer, sizeof buffer, "%.1e", p);
  } else if (p < 0.01) {
    std::snprintf(buffer, sizeof buffer, "%.4f", p);
  } else {
    std::snprintf(buffer, sizeof buffer, "%.3f", p);
  }
  return buffer;
}

Json to_json(const TestVerdict& v) {
  return {{"test", v.test},
          {"statistic_name", v.statistic_name},
          {"statistic", v.tested && std::isfinite(v.statistic) ? Json(v.statistic) : Json(nullptr)},
          {"p", v.tested ? Json(v.p) : Json(nullptr)},
          {"tested", v.tested},
          {"n", v.n},
          {"n_unit", v.n_unit},
          {"alpha", v.alpha},
          {"significant", v.significant},
          {"verdict", v.verdict}};
}

std::string verdict_line(const TestVerdict& v) {
  if (!v.tested) return v.verdict;
  return v.verdict + " (" + v.test + "; " + v.statistic_name + " = " +
         (std::isfinite(v.statistic) ? fixed(v.statistic, 3) : std::string("inf")) +
         ", p = " + p_text(v.p) + ", n = " + std::to_string(v.n) + " " + v.n_unit + ")";
}

namespace {

// Welch's t of every play against the median play, by rank (best mean first), for samples of
// the given sizes taken in order from `values`; the median is the (floor(K / 2) + 1)-th best.
std::vector<double> t_by_rank(const std::vector<double>& values,
                              const std::vector<std::size_t>& sizes) {
  std::vector<std::span<const double>> parts;
  std::size_t start = 0;
  for (std::size_t n : sizes) {
    parts.emplace_back(values.data() + start, n);
    start += n;
  }
  std::vector<std::size_t> order(parts.size());
  std::iota(order.begin(), order.end(), 0);
  std::vector<double> m(parts.size());
  for (std::size_t i = 0; i < parts.size(); ++i) m[i] = *mean(parts[i]);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t x, std::size_t y) { return m[x] > m[y]; });
  const std::size_t median = order[order.size() / 2];
  std::vector<double> t;
  for (std::size_t r = 0; r < order.size(); ++r) {
    if (r == order.size() / 2) continue;
    t.push_back(welch_t_test(parts[order[r]], parts[median])->t);
  }
  return t;
}

}  // namespace

MedianTest median_play_test(const std::vector<PlaySample>& plays, int permutations,
                            std::uint64_t seed, double alpha) {
  MedianTest out;
  out.permutations = permutations;
  out.seed = seed;
  out.verdict.alpha = alpha;
  out.verdict.statistic_name = "t";
  out.verdict.n_unit = "selections";
  std::vector<const PlaySample*> tested;
  for (const PlaySample& p : plays)
    if (p.rewards.size() >= 2) tested.push_back(&p);
  std::stable_sort(tested.begin(), tested.end(), [](const PlaySample* a, const PlaySample* b) {
    return *mean(a->rewards) > *mean(b->rewards);
  });
  for (const PlaySample* p : tested) out.verdict.n += static_cast<int>(p->rewards.size());
  if (tested.size() < 2 || permutations < 1) {
    out.verdict.test = "none: fewer than 2 plays with 2 or more selections";
    out.verdict.tested = false;
    out.verdict.verdict = "not tested: too few plays were selected at least twice";
    return out;
  }
  const PlaySample& median = *tested[tested.size() / 2];
  out.median_play = median.play;
  std::vector<double> pooled;
  std::vector<std::size_t> sizes;
  for (const PlaySample* p : tested) {
    pooled.insert(pooled.end(), p->rewards.begin(), p->rewards.end());
    sizes.push_back(p->rewards.size());
    if (p == &median) continue;
    PlayVsMedian row;
    row.play = p->play;
    row.welch = *welch_t_test(p->rewards, median.rewards);
    out.rows.push_back(row);
  }
  // The rank-calibrated null: the play labels shuffled over all selections (sizes kept), the
  // median chosen again in each permutation, and the t of the play of each rank compared with
  // the observed t of that rank, so that the best of K noisy plays is not taken for a better one.
  const std::vector<double> observed = t_by_rank(pooled, sizes);
  std::vector<int> at_least(observed.size(), 0);
  sim::wire::RandomStream rng(seed, "regret/median-play-permutation");
  std::vector<double> shuffled = pooled;
  for (int i = 0; i < permutations; ++i) {
    shuffle(shuffled, rng);
    const std::vector<double> t = t_by_rank(shuffled, sizes);
    for (std::size_t r = 0; r < t.size(); ++r)
      if (t[r] >= observed[r] - 1e-12) ++at_least[r];
  }
  std::vector<double> raw;
  for (std::size_t r = 0; r < observed.size(); ++r) {
    out.rows[r].p_permutation =
        static_cast<double>(1 + at_least[r]) / static_cast<double>(1 + permutations);
    raw.push_back(out.rows[r].p_permutation);
  }
  const std::vector<double> adjusted = holm_adjust(raw);
  std::size_t best = 0;
  for (std::size_t i = 0; i < out.rows.size(); ++i) {
    out.rows[i].p_holm = adjusted[i];
    out.rows[i].significant = adjusted[i] < alpha;
    if (adjusted[i] < adjusted[best]) best = i;
  }
  const PlayVsMedian& b = out.rows[best];
  out.verdict.test = "Welch t of each play against the median play " + median.play +
                     ", one-sided, p from " + std::to_string(permutations) +
                     " permutations of the play labels calibrated for the play's rank (seed " +
                     std::to_string(seed) + "), Holm-corrected over " +
                     std::to_string(out.rows.size()) + " plays";
  out.verdict.statistic = b.welch.t;
  out.verdict.p = b.p_holm;
  out.verdict.significant = b.significant;
  out.verdict.verdict =
      b.significant ? b.play + " is significantly better than the median play " + median.play
                    : "no play is significantly better than the median play " + median.play +
                          " (the smallest corrected p is " + b.play + "'s)";
  return out;
}

BestPlayTest best_play_permutation_test(const std::vector<OpponentSamples>& opponents,
                                        int permutations, std::uint64_t seed, double alpha) {
  BestPlayTest out;
  out.permutations = permutations;
  out.seed = seed;
  TestVerdict& v = out.verdict;
  v.alpha = alpha;
  v.statistic_name = "T";
  v.n_unit = "selections";
  v.test = "permutation test of the opponents' labels within each play (" +
           std::to_string(permutations) + " permutations, seed " + std::to_string(seed) +
           "); T = sum over opponents of (best play's mean - the pooled best play's mean)";
  if (opponents.size() < 2 || permutations < 1) {
    v.tested = false;
    v.verdict = "not tested: needs two opponents";
    return out;
  }
  // The plays with a selection under every opponent.
  std::vector<std::size_t> columns;
  for (std::size_t j = 0; j < opponents.front().plays.size(); ++j) {
    bool everywhere = true;
    for (const OpponentSamples& o : opponents)
      everywhere = everywhere && j < o.plays.size() && !o.plays[j].rewards.empty();
    if (everywhere) columns.push_back(j);
  }
  if (columns.size() < 2) {
    v.tested = false;
    v.verdict = "not tested: fewer than 2 plays were selected against every opponent";
    return out;
  }
  for (std::size_t j : columns) out.plays.push_back(opponents.front().plays[j].play);
  const std::size_t k = columns.size();
  std::vector<std::vector<double>> means(opponents.size(), std::vector<double>(k));
  std::vector<std::vector<double>> pooled(k);
  std::vector<std::vector<std::size_t>> sizes(k);
  for (std::size_t o = 0; o < opponents.size(); ++o) {
    for (std::size_t c = 0; c < k; ++c) {
      const std::vector<double>& r = opponents[o].plays[columns[c]].rewards;
      means[o][c] = *mean(r);
      pooled[c].insert(pooled[c].end(), r.begin(), r.end());
      sizes[c].push_back(r.size());
      v.n += static_cast<int>(r.size());
    }
  }
  std::size_t pooled_best = 0;
  std::vector<double> pooled_mean(k);
  for (std::size_t c = 0; c < k; ++c) {
    pooled_mean[c] = *mean(pooled[c]);
    if (pooled_mean[c] > pooled_mean[pooled_best]) pooled_best = c;
  }
  out.pooled_best = out.plays[pooled_best];
  for (std::size_t o = 0; o < opponents.size(); ++o) {
    const auto it = std::max_element(means[o].begin(), means[o].end());
    out.best.push_back(out.plays[static_cast<std::size_t>(it - means[o].begin())]);
  }
  const double observed = gain_statistic(means, pooled_best);
  v.statistic = observed;
  sim::wire::RandomStream rng(seed, "regret/best-play-permutation");
  int at_least = 0;
  std::vector<std::vector<double>> permuted = means;
  std::vector<double> shuffled;
  for (int i = 0; i < permutations; ++i) {
    for (std::size_t c = 0; c < k; ++c) {
      shuffled = pooled[c];
      shuffle(shuffled, rng);
      std::size_t start = 0;
      for (std::size_t o = 0; o < opponents.size(); ++o) {
        double sum = 0.0;
        for (std::size_t s = 0; s < sizes[c][o]; ++s) sum += shuffled[start + s];
        permuted[o][c] = sum / static_cast<double>(sizes[c][o]);
        start += sizes[c][o];
      }
    }
    // The pooled means, so j*, do not change under the permutation. A hair of tolerance so that
    // rounding in the sums does not decide ties.
    if (gain_statistic(permuted, pooled_best) >= observed - 1e-12) ++at_least;
  }
  v.p = static_cast<double>(1 + at_least) / static_cast<double>(1 + permutations);
  bool differ = false;
  for (const std::string& b : out.best) differ = differ || b != out.best.front();
  v.significant = differ && v.p < alpha;
  std::string bests;
  for (std::size_t o = 0; o < opponents.size(); ++o)
    bests += (o ? ", " : "") + opponents[o].opponent + ": " + out.best[o];
  if (!differ) {
    v.verdict = "the best play is the same against every opponent (" + bests + ")";
  } else if (v.significant) {
    v.verdict = "the best play differs between the opponents (" + bests + ")";
  } else {
    v.verdict = "the best plays (" + bests +
                ") are not significantly different from one best play for all opponents";
  }
  return out;
}

std::vector<double> replay_final_weights(const stp::plays::AdaptationConfig& adaptation,
                                         const std::vector<double>& initial, const ReplayRun& run) {
  stp::plays::AdaptationRule rule(adaptation, initial);
  for (const ReplayRecord& r : run)
    for (stp::plays::PlayResult result : r.updates) rule.update(r.entry, result, r.probability);
  return rule.weights();
}

RankingTest ranking_null_test(
    const stp::plays::AdaptationConfig& adaptation, const std::vector<double>& initial,
    const std::vector<std::size_t>& offensive, const std::vector<std::vector<ReplayRun>>& runs,
    const std::vector<std::vector<std::vector<stp::plays::PlayResult>>>& pool, int replays,
    std::uint64_t seed, double alpha, const std::string& pool_source) {
  RankingTest out;
  out.replays = replays;
  out.seed = seed;
  TestVerdict& v = out.verdict;
  v.alpha = alpha;
  v.statistic_name = "mean Kendall distance";
  v.n_unit = "runs";
  v.test = "null of " + std::to_string(replays) +
           " baseline-matched replays (each run's own selections, results drawn from " +
           pool_source + "; seed " + std::to_string(seed) + ")";
  for (const std::vector<ReplayRun>& o : runs) v.n += static_cast<int>(o.size());
  bool every = runs.size() >= 2 && offensive.size() >= 2 && !adaptation.validate();
  for (const std::vector<ReplayRun>& o : runs) every = every && !o.empty();
  if (!every) {
    v.tested = false;
    v.verdict = "not tested: needs two opponents with runs and two offensive plays";
    return out;
  }
  if (adaptation.rule == stp::plays::RuleKind::kFixed) {
    v.test = "none: the rule never changes the weights";
    v.tested = false;
    v.verdict =
        "not tested: under none the final weights are the playbook's against every "
        "opponent";
    return out;
  }
  const auto offensive_of = [&](const std::vector<double>& w) {
    std::vector<double> x;
    for (std::size_t e : offensive) x.push_back(w[e]);
    return x;
  };
  const auto slot_of = [&](std::size_t entry) -> std::optional<std::size_t> {
    const auto it = std::find(offensive.begin(), offensive.end(), entry);
    if (it == offensive.end()) return std::nullopt;
    return static_cast<std::size_t>(it - offensive.begin());
  };
  for (const std::vector<ReplayRun>& o : runs) {
    std::vector<std::vector<double>> finals;
    for (const ReplayRun& r : o)
      finals.push_back(offensive_of(replay_final_weights(adaptation, initial, r)));
    out.mean_final_weights.push_back(mean_over_runs(finals, offensive.size()));
  }
  const double observed = mean_kendall(out.mean_final_weights);
  v.statistic = observed;
  sim::wire::RandomStream rng(seed, "regret/ranking-null");
  int at_least = 0;
  double null_sum = 0.0;
  for (int i = 0; i < replays; ++i) {
    std::vector<std::vector<double>> means;
    for (const std::vector<ReplayRun>& o : runs) {
      std::vector<std::vector<double>> finals;
      for (const ReplayRun& r : o) {
        ReplayRun drawn = r;
        for (ReplayRecord& rec : drawn) {
          const std::optional<std::size_t> slot = slot_of(rec.entry);
          if (!slot || *slot >= pool.size() || pool[*slot].empty()) continue;
          rec.updates = pool[*slot][rng.below(pool[*slot].size())];
        }
        finals.push_back(offensive_of(replay_final_weights(adaptation, initial, drawn)));
      }
      means.push_back(mean_over_runs(finals, offensive.size()));
    }
    const double t = mean_kendall(means);
    null_sum += t;
    if (t >= observed - 1e-12) ++at_least;
  }
  out.null_mean = replays > 0 ? null_sum / replays : 0.0;
  v.p = static_cast<double>(1 + at_least) / static_cast<double>(1 + replays);
  v.significant = v.p < alpha;
  v.verdict = v.significant
                  ? "the final weights rank the plays differently between the opponents beyond "
                    "what the selection counts explain (a difference in the opponents' overall "
                    "level of reward counts too; which play is best is the best-play test's "
                    "question)"
                  : "the final weights' rankings differ between the opponents no more than the "
                    "selection counts alone would make them (null mean " +
                        fixed(out.null_mean, 3) + ")";
  return out;
}

}  // namespace arena
