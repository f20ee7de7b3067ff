// The synthetic-bandit experiment; see bandit.h.
#include "arena/batch/bandit.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>
#include <sstream>
#include <system_error>

#include "arena/io/bounds.h"
#include "arena/io/number_format.h"
#include "sim/wire/random_stream.h"

namespace arena {

namespace {

using stp::plays::AdaptationConfig;
using stp::plays::AdaptationRule;
using stp::plays::PlayResult;
using stp::plays::RuleKind;

// Sizes beyond these are typing mistakes, not experiments (1e9 rounds would run for hours).
constexpr std::size_t kMaxArms = 1000;
constexpr std::int64_t kMaxRounds = 1'000'000'000;
constexpr auto kMaxSeeds = static_cast<std::int64_t>(bounds::kMaxSeeds);  // arena/io/bounds.h

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

template <typename T>
std::optional<T> parse_number(std::string_view text) {
  text = trim(text);
  T value{};
  const char* last = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), last, value);
  if (text.empty() || ec != std::errc() || ptr != last) return std::nullopt;
  return value;
}

// Shortest text that reads back as the same double ("0.1", "0.04381").
std::string shortest(double v) {
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  return ec == std::errc() ? std::string(buffer, end) : format_number(v);
}

Result<std::vector<double>> parse_arms(std::string_view text) {
  std::vector<double> arms;
  if (trim(text).empty()) return InputError("--arms: expected at least one arm probability");
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = text.find(',', start);
    const std::string_view item =
        text.substr(start, comma == std::string_view::npos ? text.size() - start : comma - start);
    start = comma == std::string_view::npos ? text.size() + 1 : comma + 1;
    const std::optional<double> p = parse_number<double>(item);
    if (!p || !std::isfinite(*p) || *p < 0.0 || *p > 1.0) {
      return InputError("--arms: expected comma-separated probabilities in [0, 1], got '" +
                        std::string(trim(item)) + "' (arm " + std::to_string(arms.size()) + ")");
    }
    arms.push_back(*p);
  }
  return arms;
}

}  // namespace

Result<BanditSchedule> parse_bandit_schedule(std::string_view text) {
  const std::string_view t = trim(text);
  if (t.empty() || t == "stationary") return BanditSchedule{};
  constexpr std::string_view kSwitch = "switch:";
  if (t.substr(0, kSwitch.size()) == kSwitch) {
    const std::optional<std::int64_t> period = parse_number<std::int64_t>(t.substr(kSwitch.size()));
    if (period && *period > 0) return BanditSchedule{*period};
  }
  return InputError(
      "expected 'stationary' or 'switch:N' with N a positive number of rounds, got '" +
      std::string(t) + "'");
}

std::string to_string(const BanditSchedule& schedule) {
  return schedule.switch_period > 0 ? "switch:" + std::to_string(schedule.switch_period)
                                    : std::string("stationary");
}

double arm_mean(const std::vector<double>& p, const BanditSchedule& schedule, std::size_t arm,
                std::int64_t t) {
  if (p.empty()) return 0.0;
  const std::size_t k = p.size();
  if (schedule.switch_period <= 0) return p[arm % k];
  const auto block = static_cast<std::uint64_t>(t / schedule.switch_period);
  return p[(arm + block % k) % k];
}

std::optional<std::string> validate(const BanditConfig& config) {
  if (auto bad = config.adaptation.validate()) return "rule parameters: " + *bad;
  if (config.arms.empty()) return "arms: expected at least one arm";
  if (config.arms.size() > kMaxArms) {
    return "arms: at most " + std::to_string(kMaxArms) + " arms, got " +
           std::to_string(config.arms.size());
  }
  for (std::size_t i = 0; i < config.arms.size(); ++i) {
    const double p = config.arms[i];
    if (!std::isfinite(p) || p < 0.0 || p > 1.0) {
      return "arms: arm " + std::to_string(i) + " must be a probability in [0, 1], got " +
             format_number(p);
    }
  }
  if (config.schedule.switch_period < 0) return "schedule: the switch period must be > 0";
  if (config.rounds < 1 || config.rounds > kMaxRounds) {
    return "rounds: expected 1 to " + std::to_string(kMaxRounds) + ", got " +
           std::to_string(config.rounds);
  }
  if (config.seeds < 1 || config.seeds > kMaxSeeds) {
    return "seeds: expected 1 to " + std::to_string(kMaxSeeds) + ", got " +
           std::to_string(config.seeds);
  }
  return std::nullopt;
}

Result<BanditConfig> bandit_config_from_flags(const BanditFlags& flags) {
  BanditConfig config;
  const std::optional<RuleKind> kind = stp::plays::rule_kind_from(trim(flags.rule));
  if (!kind) {
    return InputError("--rule: expected one of " + stp::plays::rule_kind_names() + ", got '" +
                      flags.rule + "'");
  }
  config.adaptation.rule = *kind;
  const stp::plays::RuleParamsParse params =
      stp::plays::parse_rule_params(flags.rule_params, config.adaptation);
  if (params.error) return InputError("--rule-params: " + *params.error);

  Result<std::vector<double>> arms = parse_arms(flags.arms);
  if (!arms.ok()) return arms.error();
  config.arms = std::move(arms.value());

  Result<BanditSchedule> schedule = parse_bandit_schedule(flags.adversarial);
  if (!schedule.ok()) return InputError(std::string("--adversarial: ") + schedule.error().what());
  config.schedule = schedule.value();

  const std::optional<std::int64_t> rounds = parse_number<std::int64_t>(flags.rounds);
  if (!rounds || *rounds < 1 || *rounds > kMaxRounds) {
    return InputError("--rounds: expected an integer from 1 to " + std::to_string(kMaxRounds) +
                      ", got '" + flags.rounds + "'");
  }
  config.rounds = *rounds;
  const std::optional<std::int64_t> seeds = parse_number<std::int64_t>(flags.seeds);
  if (!seeds || *seeds < 1 || *seeds > kMaxSeeds) {
    return InputError("--seeds: expected an integer from 1 to " + std::to_string(kMaxSeeds) +
                      ", got '" + flags.seeds + "'");
  }
  config.seeds = *seeds;
  const std::optional<std::uint64_t> first = parse_number<std::uint64_t>(flags.first_seed);
  if (!first) {
    return InputError("--first-seed: expected an integer from 0 to 18446744073709551615, got '" +
                      flags.first_seed + "'");
  }
  config.first_seed = *first;

  // The learning rate the user did not give is tuned to this K and T (bandit.h).
  const auto given = [&](std::string_view key) {
    return std::find(params.keys.begin(), params.keys.end(), key) != params.keys.end();
  };
  const double t = static_cast<double>(config.rounds);
  if (*kind == RuleKind::kExp3 && !given("gamma")) {
    config.adaptation.exp3.gamma = stp::plays::exp3_tuned_gamma(config.arms.size(), t);
    config.tuned.push_back("gamma");
  }
  if (*kind == RuleKind::kRwm && !given("beta")) {
    config.adaptation.rwm.beta = stp::plays::rwm_tuned_beta(config.arms.size(), t);
    config.tuned.push_back("beta");
  }
  if (auto bad = config.adaptation.validate()) return InputError("--rule-params: " + *bad);
  if (auto bad = validate(config)) return InputError(*bad);
  return config;
}

SeedStats seed_stats(const std::vector<double>& values) {
  SeedStats s;
  s.n = static_cast<std::int64_t>(values.size());
  if (values.empty()) return s;
  double sum = 0.0;
  for (double v : values) sum += v;
  s.mean = sum / static_cast<double>(s.n);
  if (s.n < 2) return s;
  double sq = 0.0;
  for (double v : values) sq += (v - s.mean) * (v - s.mean);
  s.std_dev = std::sqrt(sq / static_cast<double>(s.n - 1));
  s.ci95_half_width = 1.96 * s.std_dev / std::sqrt(static_cast<double>(s.n));
  return s;
}

std::optional<RegretBound> regret_bound(const AdaptationConfig& adaptation, std::size_t arms,
                                        std::int64_t rounds) {
  const double k = static_cast<double>(arms);
  const double t = static_cast<double>(rounds);
  const double ln_k = arms >= 2 ? std::log(k) : 0.0;
  switch (adaptation.rule) {
    case RuleKind::kExp3: {
      const double gamma = adaptation.exp3.gamma;
      const double tuned = stp::plays::exp3_tuned_gamma(arms, t);
      RegretBound b;
      b.value = (std::numbers::e - 1.0) * gamma * t + k * ln_k / gamma;
      if (gamma == tuned && gamma < 1.0) {
        b.formula = "2 sqrt(e-1) sqrt(g K ln K), g = T";
        b.source = "Auer et al. 2002, Corollary 3.2";
      } else {
        b.formula = "(e-1) gamma g + K ln K / gamma, g = T; the tuned gamma " + shortest(tuned) +
                    " gives " + fixed(2.0 * std::sqrt((std::numbers::e - 1.0) * t * k * ln_k), 2);
        b.source = "Auer et al. 2002, Theorem 3.1";
      }
      return b;
    }
    case RuleKind::kRwm: {
      const double eta = -std::log(adaptation.rwm.beta);
      const double tuned = stp::plays::rwm_tuned_beta(arms, t);
      RegretBound b;
      b.value = ln_k / eta + eta * t * k / 2.0;
      if (adaptation.rwm.beta == tuned && arms >= 2) {
        b.formula = "sqrt(2 T K ln K)";
        b.source = "Bubeck and Cesa-Bianchi 2012, Theorem 3.1";
      } else {
        b.formula = "ln K / eta + eta T K / 2, eta = ln(1/beta) = " + shortest(eta) +
                    "; the tuned beta " + shortest(tuned) + " gives " +
                    fixed(std::sqrt(2.0 * t * k * ln_k), 2);
        b.source = "Bubeck and Cesa-Bianchi 2012, Theorem 3.1";
      }
      return b;
    }
    case RuleKind::kFixed:
    case RuleKind::kCmdragons:
      return std::nullopt;
  }
  return std::nullopt;
}

BanditResult run_bandit(const BanditConfig& config) {
  BanditResult out;
  out.config = config;
  if (validate(config)) return out;  // the precondition: an empty result, not a crash
  const std::size_t k = config.arms.size();
  const std::int64_t t_max = config.rounds;

  // The best fixed arm by expected total, summed in round order as the rule's expected
  // reward is below (so that a rule that always picks it has a pseudo-regret of exactly 0).
  std::vector<double> expected_total(k, 0.0);
  for (std::size_t i = 0; i < k; ++i) {
    for (std::int64_t t = 0; t < t_max; ++t) {
      expected_total[i] += arm_mean(config.arms, config.schedule, i, t);
    }
  }
  out.best_arm = static_cast<std::size_t>(
      std::max_element(expected_total.begin(), expected_total.end()) - expected_total.begin());
  out.best_expected_total = expected_total[out.best_arm];

  const std::vector<bool> all(k, true);
  const std::vector<double> equal(k, 1.0);
  std::vector<std::int64_t> pulls(k, 0);
  std::vector<double> reward(k, 0.0);
  std::vector<double> mean(k, 0.0);
  std::vector<double> drawn_total(k, 0.0);
  for (std::int64_t s = 0; s < config.seeds; ++s) {
    const std::uint64_t seed = config.first_seed + static_cast<std::uint64_t>(s);
    const sim::wire::RandomStream base(seed, "bandit");
    sim::wire::RandomStream rewards = base.child("rewards");
    sim::wire::RandomStream decisions = base.child("decisions");
    AdaptationRule rule(config.adaptation, equal);
    std::fill(drawn_total.begin(), drawn_total.end(), 0.0);
    double got = 0.0;
    double expected = 0.0;
    for (std::int64_t t = 0; t < t_max; ++t) {
      for (std::size_t i = 0; i < k; ++i) {
        mean[i] = arm_mean(config.arms, config.schedule, i, t);
        reward[i] = rewards.bernoulli(mean[i]) ? 1.0 : 0.0;
        drawn_total[i] += reward[i];
      }
      const std::optional<stp::plays::PlaySelection> chosen = rule.select(all, decisions);
      const std::size_t j = chosen ? chosen->play : 0;  // always chosen: every arm applies
      got += reward[j];
      expected += mean[j];
      ++pulls[j];
      const PlayResult result = reward[j] > 0.0 ? PlayResult::kSucceeded : PlayResult::kFailed;
      if (!chosen || !rule.update(j, result, chosen->probability)) ++out.rejected_updates;
    }
    out.pseudo_regret.push_back(out.best_expected_total - expected);
    out.realised_regret.push_back(*std::max_element(drawn_total.begin(), drawn_total.end()) - got);
    out.total_reward.push_back(got);
  }
  out.pseudo = seed_stats(out.pseudo_regret);
  out.realised = seed_stats(out.realised_regret);
  out.reward = seed_stats(out.total_reward);
  const double all_rounds = static_cast<double>(config.seeds) * static_cast<double>(t_max);
  for (std::int64_t n : pulls) out.pull_share.push_back(static_cast<double>(n) / all_rounds);
  out.bound = regret_bound(config.adaptation, k, t_max);
  return out;
}

namespace {

std::string with_interval(const SeedStats& s) {
  std::string text = fixed(s.mean, 2);
  if (s.ci95_half_width) {
    text += ", 95 % CI [" + fixed(s.mean - *s.ci95_half_width, 2) + ", " +
            fixed(s.mean + *s.ci95_half_width, 2) + "]";
  } else {
    text += " (one seed: no interval)";
  }
  return text;
}

Json stats_json(const SeedStats& s) {
  Json j = Json::object();
  j["mean"] = s.mean;
  j["std_dev"] = s.std_dev;
  j["n"] = s.n;
  if (s.ci95_half_width) {
    j["ci95"] = Json::array({s.mean - *s.ci95_half_width, s.mean + *s.ci95_half_width});
  } else {
    j["ci95"] = nullptr;
  }
  return j;
}

}  // namespace

std::string bandit_text(const BanditResult& r) {
  const BanditConfig& c = r.config;
  std::ostringstream out;
  const std::string params = stp::plays::rule_params_text(c.adaptation);
  out << "bandit    " << stp::plays::to_string(c.adaptation.rule);
  if (!params.empty()) out << ", " << params;
  if (!c.tuned.empty()) {
    out << " (";
    for (std::size_t i = 0; i < c.tuned.size(); ++i) out << (i ? ", " : "") << c.tuned[i];
    out << " tuned for K and T)";
  }
  out << "\n";
  out << "arms      K = " << c.arms.size() << " Bernoulli:";
  for (double p : c.arms) out << " " << shortest(p);
  out << ", " << to_string(c.schedule) << "\n";
  out << "runs      T = " << c.rounds << " rounds x N = " << c.seeds << " seeds (" << c.first_seed
      << " to " << c.first_seed + static_cast<std::uint64_t>(c.seeds - 1) << ")\n";
  out << "best arm  " << r.best_arm << ", expected total reward " << fixed(r.best_expected_total, 2)
      << " per seed\n";
  out << "regret    " << with_interval(r.pseudo)
      << "  pseudo-regret: the best fixed arm's expected reward - the chosen arms'\n";
  out << "realised  " << with_interval(r.realised)
      << "  the best fixed arm's drawn rewards - the rewards got\n";
  if (r.bound) {
    out << "bound     " << fixed(r.bound->value, 2) << " = " << r.bound->formula << " ("
        << r.bound->source << ")\n";
  } else {
    out << "bound     none known for this rule (its regret can grow linearly in T)\n";
  }
  out << "reward    " << fixed(r.reward.mean, 2) << " per seed ("
      << fixed(r.reward.mean / static_cast<double>(c.rounds), 4) << " per round)\n";
  out << "pulls    ";
  for (std::size_t i = 0; i < r.pull_share.size(); ++i) {
    if (i > 0 && i % 6 == 0) out << "\n         ";
    out << " arm " << i << " " << fixed(100.0 * r.pull_share[i], 1) << " %"
        << (i + 1 < r.pull_share.size() ? "," : "");
  }
  out << "\n";
  if (r.rejected_updates > 0) out << "warning   " << r.rejected_updates << " updates rejected\n";
  return out.str();
}

Json bandit_json(const BanditResult& r) {
  const BanditConfig& c = r.config;
  Json j = Json::object();
  j["rule"] = stp::plays::to_string(c.adaptation.rule);
  Json params = Json::object();
  for (std::string_view key : stp::plays::rule_param_keys(c.adaptation.rule)) {
    params[std::string(key)] = stp::plays::rule_param(c.adaptation, key).value_or(0.0);
  }
  j["params"] = params;
  j["tuned"] = c.tuned;
  j["arms"] = c.arms;
  j["schedule"] = to_string(c.schedule);
  j["rounds"] = c.rounds;
  j["seeds"] = c.seeds;
  j["first_seed"] = c.first_seed;
  j["best_arm"] = r.best_arm;
  j["best_expected_total"] = r.best_expected_total;
  j["pseudo_regret"] = stats_json(r.pseudo);
  j["realised_regret"] = stats_json(r.realised);
  j["reward"] = stats_json(r.reward);
  j["pull_share"] = r.pull_share;
  if (r.bound) {
    j["bound"] = {
        {"value", r.bound->value}, {"formula", r.bound->formula}, {"source", r.bound->source}};
  } else {
    j["bound"] = nullptr;
  }
  j["rejected_updates"] = r.rejected_updates;
  return j;
}

}  // namespace arena
