// The synthetic-bandit experiment behind `arena bandit`: the play-weight
// adaptation rules of stp/plays/adaptation_rule.h run on bandits whose arms are synthetic
// plays, so that a user can compare rules in seconds before spending hours of matches.
//
// Arms are Bernoulli: each round, arm i pays reward 1 with probability mu_i(t) and 0 otherwise,
// and the rule sees the chosen arm's reward as a play result, 1 -> succeeded and 0 -> failed
// (their rewards in the table of outcome_reward.h). Every arm is applicable every round, and
// all rules start from equal weights (1 per arm), as the bounds assume.
//
// The schedule of the means (--adversarial SCHEDULE):
//
//   SCHEDULE := "stationary"            mu_i(t) = p_i, the stochastic bandit (the default)
//             | "switch:" PERIOD        PERIOD a positive integer: in round t (from 0) arm i has
//                                       mean p_((i + b) mod K), b = floor(t / PERIOD); the means
//                                       rotate by one arm every PERIOD rounds, so the best arm
//                                       changes (cycling through the arms) every PERIOD rounds
//
// Rounds and seeds: seed s (first_seed, first_seed + 1, ...) runs T rounds with its own streams
// (DESIGN.md section 4), RandomStream(s, "bandit") and its children "rewards" and "decisions".
// Each round draws every arm's reward (K uniforms, in arm order) before the rule chooses, so
// the rewards are an oblivious adversary, fixed by the seed whatever the rule does: two rules
// run on the same seeds meet the same rewards.
//
// Regret, per seed, against the best fixed arm:
//   pseudo-regret   max_i sum_t mu_i(t) - sum_t mu_{I_t}(t): the expected reward of the best
//                   fixed arm (for a stationary bandit T * mu*) minus the expected reward of the
//                   arms chosen; the primary number (lower variance than the realised one).
//   realised regret max_i sum_t x_i(t) - sum_t x_{I_t}(t): the best fixed arm in hindsight on
//                   the rewards actually drawn, minus the rewards the rule got.
// Both are reported as a mean over seeds with a 95 % confidence interval by the normal
// approximation, mean +- 1.96 s / sqrt(N) (s the sample standard deviation over N seeds; no
// interval for N = 1). Either can be negative when the schedule switches: a rule that follows
// the best arm beats every fixed arm.
//
// Bounds (on the expected regret, which bounds both means above, for any schedule since the
// rewards do not depend on the rule's choices), with g = T the largest possible total reward:
//   exp3  (e - 1) gamma g + K ln K / gamma   (Auer et al. 2002, Theorem 3.1), which is
//         2 sqrt(e - 1) sqrt(g K ln K) at the tuned gamma (Corollary 3.2; gamma < 1 needed)
//   rwm   ln K / eta + eta T K / 2, eta = ln(1 / beta) (Bubeck and Cesa-Bianchi 2012,
//         Theorem 3.1), which is sqrt(2 T K ln K) at the tuned eta
//   none, cmdragons: no bound (their regret can grow linearly in T).
// A bound above T says nothing (the regret never exceeds T) and is reported as it is.
// When --rule-params does not give exp3's gamma or rwm's beta, the tool uses the tuned value
// for its K and T and says so.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "arena/io/json_reader.h"
#include "stp/plays/adaptation_rule.h"

namespace arena {

struct BanditSchedule {
  std::int64_t switch_period = 0;  // 0: stationary; N > 0: "switch:N"
  bool operator==(const BanditSchedule&) const = default;
};

// The grammar of the header; the error says what was expected.
Result<BanditSchedule> parse_bandit_schedule(std::string_view text);
std::string to_string(const BanditSchedule& schedule);  // "stationary" or "switch:N"
// mu_arm(t) for the arms' probabilities `p` (t from 0).
double arm_mean(const std::vector<double>& p, const BanditSchedule& schedule, std::size_t arm,
                std::int64_t t);

struct BanditConfig {
  stp::plays::AdaptationConfig adaptation;  // the rule and its parameters, as run
  std::vector<std::string> tuned;           // parameters set to their tuned value ("gamma")
  std::vector<double> arms;                 // Bernoulli probabilities p_i, in [0, 1]
  BanditSchedule schedule;
  std::int64_t rounds = 1000;    // T per seed
  std::int64_t seeds = 100;      // N
  std::uint64_t first_seed = 1;  // seeds first_seed .. first_seed + N - 1
  bool operator==(const BanditConfig&) const = default;
};

// The first problem with a config ("arms: ..."), or nothing.
std::optional<std::string> validate(const BanditConfig& config);

// The flags of `arena bandit`, as typed.
struct BanditFlags {
  std::string rule;         // --rule: none, cmdragons, exp3, rwm
  std::string rule_params;  // --rule-params "gamma=0.1,..."; may be empty
  std::string arms;         // --arms "0.2,0.5,0.8"
  std::string adversarial;  // --adversarial SCHEDULE; empty: stationary
  std::string rounds = "1000";
  std::string seeds = "100";
  std::string first_seed = "1";
};
// Parses and validates the flags, and tunes exp3's gamma or rwm's beta to K and T when the
// parameters do not name it. The error names the flag: "--arms: expected ...".
Result<BanditConfig> bandit_config_from_flags(const BanditFlags& flags);

// A number measured once per seed: its mean, sample standard deviation and 95 % interval.
struct SeedStats {
  std::int64_t n = 0;
  double mean = 0.0;
  double std_dev = 0.0;                   // 0 for n < 2
  std::optional<double> ci95_half_width;  // 1.96 std_dev / sqrt(n), for n >= 2
};
SeedStats seed_stats(const std::vector<double>& values);

struct RegretBound {
  double value = 0.0;
  std::string formula;  // with the numbers put in
  std::string source;   // the theorem
};
// The bound of the header for a rule on K arms and T rounds; nothing for none and cmdragons.
std::optional<RegretBound> regret_bound(const stp::plays::AdaptationConfig& adaptation,
                                        std::size_t arms, std::int64_t rounds);

struct BanditResult {
  BanditConfig config;
  std::size_t best_arm = 0;             // the best fixed arm by expected total reward
  double best_expected_total = 0.0;     // max_i sum_t mu_i(t)
  std::vector<double> pseudo_regret;    // per seed, in seed order
  std::vector<double> realised_regret;  // per seed
  std::vector<double> total_reward;     // per seed: the rewards the rule got
  SeedStats pseudo;
  SeedStats realised;
  SeedStats reward;
  std::vector<double> pull_share;     // per arm: the fraction of all rounds it was chosen
  std::int64_t rejected_updates = 0;  // updates the rule refused (a bug if not 0)
  std::optional<RegretBound> bound;
};

// Runs the experiment; deterministic from the config. A config that fails validate() gives an
// empty result (no seeds run).
BanditResult run_bandit(const BanditConfig& config);

// One screen of text, every line labelled; and the same numbers as JSON.
std::string bandit_text(const BanditResult& result);
Json bandit_json(const BanditResult& result);

}  // namespace arena
