// The statistics of tournaments and A/B comparisons; conventions and sources are in
// statistics.h.
#include "arena/batch/statistics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <vector>

#include <boost/math/distributions/binomial.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>

namespace arena {
namespace {

bool valid_level(double level) {
  return level > 0.0 && level < 1.0;
}

// Quantile h = (m - 1) p of sorted values, interpolated (type 7).
double sorted_quantile(const std::vector<double>& sorted, double p) {
  const double h = static_cast<double>(sorted.size() - 1) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  if (lo + 1 >= sorted.size()) return sorted.back();
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[lo + 1] - sorted[lo]);
}

std::string format_goals(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", x);
  return buffer;
}

std::string count_of_seeds(std::int64_t n) {
  return std::to_string(n) + (n == 1 ? " seed" : " seeds");
}

}  // namespace

double normal_cdf(double x) {
  if (std::isnan(x)) return x;
  return boost::math::cdf(boost::math::normal(), x);
}

double normal_quantile(double p) {
  if (std::isnan(p)) return p;
  if (p <= 0.0) return -std::numeric_limits<double>::infinity();
  if (p >= 1.0) return std::numeric_limits<double>::infinity();
  return boost::math::quantile(boost::math::normal(), p);
}

std::optional<double> mean(std::span<const double> sample) {
  if (sample.empty()) return std::nullopt;
  double sum = 0.0;
  for (double x : sample) sum += x;
  return sum / static_cast<double>(sample.size());
}

std::optional<double> sample_standard_deviation(std::span<const double> sample) {
  if (sample.size() < 2) return std::nullopt;
  const double m = *mean(sample);
  double squares = 0.0;  // two passes: no cancellation of sum x^2 - n m^2
  for (double x : sample) squares += (x - m) * (x - m);
  return std::sqrt(squares / static_cast<double>(sample.size() - 1));
}

std::optional<Interval> bootstrap_mean_interval(std::span<const double> sample, double level,
                                                int resamples, sim::wire::RandomStream& rng) {
  if (sample.empty() || resamples < 1 || !valid_level(level)) return std::nullopt;
  const std::size_t n = sample.size();
  std::vector<double> means(static_cast<std::size_t>(resamples));
  for (double& m : means) {
    double sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) sum += sample[rng.below(n)];
    m = sum / static_cast<double>(n);
  }
  std::sort(means.begin(), means.end());
  const double tail = 0.5 * (1.0 - level);
  return Interval{sorted_quantile(means, tail), sorted_quantile(means, 1.0 - tail)};
}

std::optional<Interval> paired_bootstrap_mean_interval(std::span<const double> a,
                                                       std::span<const double> b, double level,
                                                       int resamples,
                                                       sim::wire::RandomStream& rng) {
  const std::size_t pairs = std::min(a.size(), b.size());
  std::vector<double> differences(pairs);
  for (std::size_t i = 0; i < pairs; ++i) differences[i] = b[i] - a[i];
  return bootstrap_mean_interval(differences, level, resamples, rng);
}

std::optional<Interval> wilson_interval(std::int64_t successes, std::int64_t trials, double level) {
  if (trials < 1 || successes < 0 || successes > trials || !valid_level(level)) {
    return std::nullopt;
  }
  const double n = static_cast<double>(trials);
  const double p = static_cast<double>(successes) / n;
  const double z = normal_quantile(0.5 + 0.5 * level);
  const double z2 = z * z;
  const double denominator = 1.0 + z2 / n;
  const double centre = (p + z2 / (2.0 * n)) / denominator;
  const double half = z / denominator * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  // At 0 or n successes an end is exactly 0 or 1; rounding would miss it by an ulp.
  return Interval{successes == 0 ? 0.0 : std::max(0.0, centre - half),
                  successes == trials ? 1.0 : std::min(1.0, centre + half)};
}

std::optional<Interval> newcombe_difference_interval(std::int64_t successes_a,
                                                     std::int64_t trials_a,
                                                     std::int64_t successes_b,
                                                     std::int64_t trials_b, double level) {
  const std::optional<Interval> a = wilson_interval(successes_a, trials_a, level);
  const std::optional<Interval> b = wilson_interval(successes_b, trials_b, level);
  if (!a || !b) return std::nullopt;
  const double pa = static_cast<double>(successes_a) / static_cast<double>(trials_a);
  const double pb = static_cast<double>(successes_b) / static_cast<double>(trials_b);
  const double d = pb - pa;
  return Interval{d - std::hypot(pb - b->low, a->high - pa),
                  d + std::hypot(b->high - pb, pa - a->low)};
}

WilcoxonResult wilcoxon_signed_rank(std::span<const double> differences) {
  WilcoxonResult result;
  std::vector<double> nonzero;
  for (double d : differences) {
    if (d == 0.0) {
      ++result.zeros_dropped;
    } else {
      nonzero.push_back(d);
    }
  }
  result.n = static_cast<int>(nonzero.size());
  if (nonzero.empty()) return result;

  // Rank |d| from 1, ties sharing the mean of the ranks they span.
  std::sort(nonzero.begin(), nonzero.end(),
            [](double x, double y) { return std::abs(x) < std::abs(y); });
  const std::size_t n = nonzero.size();
  double tie_term = 0.0;  // sum over tie groups of t^3 - t
  for (std::size_t first = 0; first < n;) {
    std::size_t last = first;
    while (last + 1 < n && std::abs(nonzero[last + 1]) == std::abs(nonzero[first])) ++last;
    const double rank = 0.5 * static_cast<double>(first + last) + 1.0;
    for (std::size_t i = first; i <= last; ++i) {
      (nonzero[i] > 0.0 ? result.w_plus : result.w_minus) += rank;
    }
    const double t = static_cast<double>(last - first + 1);
    tie_term += t * t * t - t;
    first = last + 1;
  }

  const double nd = static_cast<double>(n);
  if (n <= 30 && tie_term == 0.0) {
    // Exact: under the null each rank is positive with probability 1/2 independently, so
    // P(W+ = w) = (subsets of {1..n} summing to w) / 2^n; count them by dynamic programming.
    // Counts stay below 2^30, exact in a double.
    const std::size_t max_sum = n * (n + 1) / 2;
    std::vector<double> count(max_sum + 1, 0.0);
    count[0] = 1.0;
    for (std::size_t r = 1; r <= n; ++r) {
      for (std::size_t s = max_sum; s >= r; --s) count[s] += count[s - r];
    }
    const auto w = static_cast<std::size_t>(result.w_plus);  // an integer without ties
    double at_most = 0.0;
    double at_least = 0.0;
    for (std::size_t s = 0; s <= max_sum; ++s) {
      if (s <= w) at_most += count[s];
      if (s >= w) at_least += count[s];
    }
    const double total = std::ldexp(1.0, static_cast<int>(n));
    result.p_value = std::min(1.0, 2.0 * std::min(at_most, at_least) / total);
    result.method = WilcoxonMethod::kExact;
    return result;
  }

  const double expected = nd * (nd + 1.0) / 4.0;
  const double variance = nd * (nd + 1.0) * (2.0 * nd + 1.0) / 24.0 - tie_term / 48.0;
  const double z = std::max(0.0, std::abs(result.w_plus - expected) - 0.5) / std::sqrt(variance);
  result.p_value = std::min(1.0, 2.0 * normal_cdf(-z));
  result.method = WilcoxonMethod::kNormalApproximation;
  return result;
}

double sign_test_p_value(std::int64_t positives, std::int64_t negatives) {
  if (positives < 0 || negatives < 0) return 1.0;
  const std::int64_t n = positives + negatives;
  if (n == 0) return 1.0;
  const std::int64_t k = std::min(positives, negatives);
  const boost::math::binomial split(static_cast<double>(n), 0.5);
  return std::min(1.0, 2.0 * boost::math::cdf(split, static_cast<double>(k)));
}

std::optional<std::int64_t> paired_sample_size(double effect, double sd, double alpha,
                                               double power) {
  if (!std::isfinite(effect) || !std::isfinite(sd) || effect == 0.0 || sd < 0.0 ||
      !valid_level(alpha) || !valid_level(power)) {
    return std::nullopt;
  }
  const double z = normal_quantile(1.0 - 0.5 * alpha) + normal_quantile(power);
  const double ratio = z * sd / effect;
  const double n = ratio * ratio;
  if (!(n < 9.0e18)) return std::nullopt;  // past int64 (and catches overflow to inf)
  // A hair of tolerance so that a value that is an integer up to rounding is not bumped up.
  const double rounded = std::ceil(n * (1.0 - 1e-12));
  return std::max<std::int64_t>(1, static_cast<std::int64_t>(rounded));
}

PairedComparison compare_paired(std::span<const double> a, std::span<const double> b,
                                const ComparisonConfig& config, sim::wire::RandomStream& rng) {
  PairedComparison c;
  const std::size_t pairs = std::min(a.size(), b.size());
  c.pairs = static_cast<int>(pairs);
  c.unpaired = static_cast<int>(std::max(a.size(), b.size()) - pairs);
  a = a.first(pairs);
  b = b.first(pairs);

  std::vector<double> differences(pairs);
  for (std::size_t i = 0; i < pairs; ++i) {
    differences[i] = b[i] - a[i];
    if (differences[i] > 0.0) {
      ++c.b_better_pairs;
    } else if (differences[i] < 0.0) {
      ++c.a_better_pairs;
    } else {
      ++c.tied_pairs;
    }
  }
  c.mean_a = mean(a);
  c.mean_b = mean(b);
  c.mean_difference = mean(differences);
  c.difference_sd = sample_standard_deviation(differences);
  c.difference_ci =
      bootstrap_mean_interval(differences, 1.0 - config.alpha, config.bootstrap_resamples, rng);
  c.wilcoxon = wilcoxon_signed_rank(differences);
  c.sign_test_p = sign_test_p_value(c.b_better_pairs, c.a_better_pairs);
  if (c.mean_difference && c.difference_sd) {
    c.seeds_needed =
        paired_sample_size(*c.mean_difference, *c.difference_sd, config.alpha, config.power);
  }

  const bool significant =
      c.wilcoxon.p_value < config.alpha && c.difference_ci && !c.difference_ci->contains(0.0);
  if (significant) {
    c.verdict = c.difference_ci->low > 0.0 ? Verdict::kBBetter : Verdict::kABetter;
    c.verdict_text = c.verdict == Verdict::kBBetter ? "B better" : "A better";
    return c;
  }
  c.verdict = Verdict::kNoDifference;
  c.verdict_text = "no significant difference at this sample size (";
  const double effect = c.mean_difference ? std::abs(*c.mean_difference) : 0.0;
  if (pairs < 2) {
    c.verdict_text += "at least 2 pairs are needed to estimate the spread of the differences)";
  } else if (effect == 0.0) {
    c.verdict_text += "the observed effect is 0 goals: no number of seeds would detect it)";
  } else if (!c.seeds_needed) {
    c.verdict_text += "the observed effect of " + format_goals(effect) +
                      " goals is too small for any feasible number of seeds)";
  } else if (*c.seeds_needed > c.pairs) {
    c.verdict_text += "about " + std::to_string(*c.seeds_needed) +
                      " seeds would be needed to detect the observed effect of " +
                      format_goals(effect) + " goals)";
  } else {
    // The normal approximation behind the formula is optimistic for few or tied pairs (a
    // constant difference has sd 0): the rank test, not the formula, has the last word.
    c.verdict_text += "the observed effect of " + format_goals(effect) +
                      " goals would need about " + count_of_seeds(*c.seeds_needed) +
                      " by the normal approximation, but the tests on " + count_of_seeds(c.pairs) +
                      " are not significant: run more seeds)";
  }
  return c;
}

bool gate_fails(const PairedComparison& comparison) {
  return comparison.verdict == Verdict::kABetter;
}

std::vector<double> holm_adjust(std::span<const double> p_values) {
  const std::size_t m = p_values.size();
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t i, std::size_t j) { return p_values[i] < p_values[j]; });
  std::vector<double> adjusted(m, 1.0);
  double running = 0.0;  // the step-down maximum keeps the adjusted p-values monotone
  for (std::size_t rank = 0; rank < m; ++rank) {
    const double p = p_values[order[rank]];
    const double scaled = std::isnan(p) ? 1.0 : std::min(1.0, static_cast<double>(m - rank) * p);
    running = std::max(running, scaled);
    adjusted[order[rank]] = running;
  }
  return adjusted;
}

std::optional<WelchResult> welch_t_test(std::span<const double> a, std::span<const double> b) {
  if (a.size() < 2 || b.size() < 2) return std::nullopt;
  WelchResult r;
  r.n_a = static_cast<int>(a.size());
  r.n_b = static_cast<int>(b.size());
  const double sa = *sample_standard_deviation(a);
  const double sb = *sample_standard_deviation(b);
  const double va = sa * sa / static_cast<double>(a.size());
  const double vb = sb * sb / static_cast<double>(b.size());
  r.mean_difference = *mean(a) - *mean(b);
  const double se = std::sqrt(va + vb);
  if (se == 0.0) {
    r.df = static_cast<double>(a.size() + b.size() - 2);
    if (r.mean_difference == 0.0) {
      r.p_greater = 0.5;
      return r;
    }
    r.t = r.mean_difference > 0.0 ? std::numeric_limits<double>::infinity()
                                  : -std::numeric_limits<double>::infinity();
    r.p_two_sided = 0.0;
    r.p_greater = r.mean_difference > 0.0 ? 0.0 : 1.0;
    return r;
  }
  r.t = r.mean_difference / se;
  // Welch-Satterthwaite; a sample without spread contributes nothing to the sum below.
  const double tail_a = a.size() > 1 ? va * va / static_cast<double>(a.size() - 1) : 0.0;
  const double tail_b = b.size() > 1 ? vb * vb / static_cast<double>(b.size() - 1) : 0.0;
  r.df = (va + vb) * (va + vb) / (tail_a + tail_b);
  const boost::math::students_t dist(r.df);
  r.p_greater = boost::math::cdf(boost::math::complement(dist, r.t));
  r.p_two_sided =
      std::min(1.0, 2.0 * boost::math::cdf(boost::math::complement(dist, std::abs(r.t))));
  return r;
}

std::optional<double> kendall_distance(std::span<const double> x, std::span<const double> y) {
  if (x.size() != y.size() || x.size() < 2) return std::nullopt;
  const auto sign = [](double v) { return v > 0.0 ? 1 : (v < 0.0 ? -1 : 0); };
  double discordant = 0.0;
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    for (std::size_t j = i + 1; j < x.size(); ++j) {
      const int sx = sign(x[i] - x[j]);
      const int sy = sign(y[i] - y[j]);
      if (sx * sy < 0) {
        discordant += 1.0;
      } else if ((sx == 0) != (sy == 0)) {
        discordant += 0.5;
      }
      ++pairs;
    }
  }
  return discordant / static_cast<double>(pairs);
}

std::optional<double> sample_quantile(std::span<const double> sample, double p) {
  if (sample.empty() || !(p >= 0.0 && p <= 1.0)) return std::nullopt;
  std::vector<double> sorted(sample.begin(), sample.end());
  std::sort(sorted.begin(), sorted.end());
  return sorted_quantile(sorted, p);
}

}  // namespace arena
