// Tests for the synthetic-bandit experiment (arena/batch/bandit.cpp): the schedule grammar and its
// rotating means, flag errors that name the flag, tuning of the learning rate, known regrets
// (uniform play on two arms, equal arms, one arm, a switching adversary), Exp3 and RWM under
// their bounds on a stochastic bandit, determinism and paired rewards across rules, and the
// text and JSON renderings.
#include "arena/batch/bandit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>

namespace arena {
namespace {

using stp::plays::RuleKind;

BanditConfig config_of(const BanditFlags& flags) {
  const Result<BanditConfig> c = bandit_config_from_flags(flags);
  EXPECT_TRUE(c.ok()) << (c.ok() ? "" : c.error().what());
  return c.ok() ? c.value() : BanditConfig{};
}

std::string flag_error(BanditFlags flags) {
  const Result<BanditConfig> c = bandit_config_from_flags(flags);
  EXPECT_FALSE(c.ok());
  return c.ok() ? "no error" : c.error().what();
}

BanditFlags flags(std::string rule, std::string arms, std::string rounds = "1000",
                  std::string seeds = "100") {
  BanditFlags f;
  f.rule = std::move(rule);
  f.arms = std::move(arms);
  f.rounds = std::move(rounds);
  f.seeds = std::move(seeds);
  return f;
}

TEST(BanditTest, ScheduleGrammar) {
  EXPECT_EQ(parse_bandit_schedule("").value(), BanditSchedule{});
  EXPECT_EQ(parse_bandit_schedule("stationary").value(), BanditSchedule{});
  EXPECT_EQ(parse_bandit_schedule(" switch:500 ").value(), BanditSchedule{500});
  for (const char* bad : {"switch:0", "switch:-3", "switch:", "switch:1.5", "flip:3", "500"}) {
    const Result<BanditSchedule> s = parse_bandit_schedule(bad);
    ASSERT_FALSE(s.ok()) << bad;
    EXPECT_NE(std::string(s.error().what()).find("'stationary' or 'switch:N'"), std::string::npos);
  }
  EXPECT_EQ(to_string(BanditSchedule{}), "stationary");
  EXPECT_EQ(to_string(BanditSchedule{500}), "switch:500");
}

// Arms 0.1, 0.5, 0.9 rotating every 10 rounds: the best mean (0.9) sits on arm 2, then arm 1,
// then arm 0, then arm 2 again.
TEST(BanditTest, SwitchScheduleRotatesTheMeans) {
  const std::vector<double> p = {0.1, 0.5, 0.9};
  const BanditSchedule s{10};
  EXPECT_EQ(arm_mean(p, s, 0, 0), 0.1);
  EXPECT_EQ(arm_mean(p, s, 2, 9), 0.9);
  EXPECT_EQ(arm_mean(p, s, 0, 10), 0.5);
  EXPECT_EQ(arm_mean(p, s, 1, 10), 0.9);
  EXPECT_EQ(arm_mean(p, s, 2, 10), 0.1);
  EXPECT_EQ(arm_mean(p, s, 0, 25), 0.9);
  EXPECT_EQ(arm_mean(p, s, 2, 30), 0.9);
  EXPECT_EQ(arm_mean(p, BanditSchedule{}, 1, 123456), 0.5);
}

TEST(BanditTest, FlagErrorsNameTheFlag) {
  EXPECT_EQ(flag_error(flags("ucb", "0.5")),
            "--rule: expected one of none, cmdragons, exp3, rwm, got 'ucb'");
  EXPECT_EQ(flag_error(flags("exp3", "0.5,1.5")),
            "--arms: expected comma-separated probabilities in [0, 1], got '1.5' (arm 1)");
  EXPECT_EQ(flag_error(flags("exp3", "0.5,,0.2")),
            "--arms: expected comma-separated probabilities in [0, 1], got '' (arm 1)");
  EXPECT_EQ(flag_error(flags("exp3", "")), "--arms: expected at least one arm probability");
  EXPECT_EQ(flag_error(flags("exp3", "0.5", "0")),
            "--rounds: expected an integer from 1 to 1000000000, got '0'");
  EXPECT_EQ(flag_error(flags("exp3", "0.5", "100", "-2")),
            "--seeds: expected an integer from 1 to 1000000, got '-2'");
  BanditFlags f = flags("exp3", "0.5");
  f.rule_params = "eta=0.1";
  EXPECT_EQ(flag_error(f),
            "--rule-params: unknown parameter 'eta' for rule exp3 (its parameters: gamma)");
  f.rule_params = "gamma=2";
  EXPECT_EQ(flag_error(f), "--rule-params: gamma must be in (0, 1], got 2");
  f = flags("none", "0.5");
  f.adversarial = "switch:0";
  EXPECT_EQ(std::string(flag_error(f)).rfind("--adversarial: expected", 0), 0u);
  f = flags("none", "0.5");
  f.first_seed = "x";
  EXPECT_EQ(flag_error(f).rfind("--first-seed:", 0), 0u);
}

// Without gamma (beta) in --rule-params, Exp3 (RWM) is tuned to K and T; with it, not.
TEST(BanditTest, TunesTheLearningRateUnlessGiven) {
  const BanditConfig e = config_of(flags("exp3", "0.2,0.5,0.8", "1000"));
  EXPECT_EQ(e.tuned, (std::vector<std::string>{"gamma"}));
  EXPECT_DOUBLE_EQ(e.adaptation.exp3.gamma,
                   std::sqrt(3 * std::log(3.0) / ((std::numbers::e - 1) * 1000)));
  BanditFlags f = flags("exp3", "0.2,0.5,0.8");
  f.rule_params = "gamma=0.3";
  EXPECT_TRUE(config_of(f).tuned.empty());
  EXPECT_EQ(config_of(f).adaptation.exp3.gamma, 0.3);

  const BanditConfig r = config_of(flags("rwm", "0.2,0.5,0.8", "1000"));
  EXPECT_EQ(r.tuned, (std::vector<std::string>{"beta"}));
  EXPECT_DOUBLE_EQ(r.adaptation.rwm.beta, std::exp(-std::sqrt(2 * std::log(3.0) / 3000)));
  EXPECT_TRUE(config_of(flags("cmdragons", "0.5")).tuned.empty());
}

// Hand-computed bounds: Exp3 at the tuned gamma, 2 sqrt(e-1) sqrt(1000 * 3 ln 3) = 150.51;
// RWM at the tuned beta, sqrt(2 * 1000 * 3 ln 3) = 81.19; Exp3 at gamma = 0.1,
// (e-1) 0.1 * 1000 + 3 ln 3 / 0.1 = 171.83 + 32.96 = 204.79; none for none and cmdragons.
TEST(BanditTest, BoundsOfTheRules) {
  const auto bound = [](BanditFlags f) {
    const BanditConfig c = config_of(f);
    return regret_bound(c.adaptation, c.arms.size(), c.rounds);
  };
  const std::optional<RegretBound> e = bound(flags("exp3", "0.2,0.5,0.8"));
  ASSERT_TRUE(e.has_value());
  EXPECT_NEAR(e->value, 150.51, 0.01);
  EXPECT_NE(e->formula.find("2 sqrt(e-1) sqrt(g K ln K)"), std::string::npos);
  const std::optional<RegretBound> r = bound(flags("rwm", "0.2,0.5,0.8"));
  ASSERT_TRUE(r.has_value());
  EXPECT_NEAR(r->value, 81.19, 0.01);
  BanditFlags f = flags("exp3", "0.2,0.5,0.8");
  f.rule_params = "gamma=0.1";
  ASSERT_TRUE(bound(f).has_value());
  EXPECT_NEAR(bound(f)->value, 204.79, 0.01);
  EXPECT_FALSE(bound(flags("none", "0.2,0.5")).has_value());
  EXPECT_FALSE(bound(flags("cmdragons", "0.2,0.5")).has_value());
}

TEST(BanditTest, SeedStatsByHand) {
  const SeedStats s = seed_stats({1, 2, 3, 4});
  EXPECT_EQ(s.n, 4);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.std_dev, std::sqrt(5.0 / 3.0));
  ASSERT_TRUE(s.ci95_half_width.has_value());
  EXPECT_DOUBLE_EQ(*s.ci95_half_width, 1.96 * std::sqrt(5.0 / 3.0) / 2.0);
  EXPECT_FALSE(seed_stats({7}).ci95_half_width.has_value());
}

// The known case: `none` picks each of the arms 0.2 and 0.8 with probability 1/2, so its
// expected pseudo-regret over T = 1000 rounds is 1000 * (0.8 - 0.5) = 300; per seed the chosen
// means vary with variance 1000 * 0.09, a standard deviation of 9.49, so over 200 seeds the
// mean lies within 300 +- 3 (4.5 standard errors) and the sample deviation near 9.49.
TEST(BanditTest, UniformPlayOnTwoArmsHasTheExpectedRegret) {
  const BanditResult r = run_bandit(config_of(flags("none", "0.2,0.8", "1000", "200")));
  EXPECT_EQ(r.best_arm, 1u);
  EXPECT_NEAR(r.best_expected_total, 800.0, 1e-9);  // 1000 additions of 0.8
  EXPECT_EQ(r.pseudo_regret.size(), 200u);
  EXPECT_NEAR(r.pseudo.mean, 300.0, 3.0);
  EXPECT_NEAR(r.pseudo.std_dev, std::sqrt(90.0), 1.5);
  ASSERT_TRUE(r.pseudo.ci95_half_width.has_value());
  EXPECT_DOUBLE_EQ(*r.pseudo.ci95_half_width, 1.96 * r.pseudo.std_dev / std::sqrt(200.0));
  // Realised: the best arm's drawn total (about 800) minus the rewards got (about 500).
  EXPECT_NEAR(r.realised.mean, 300.0, 8.0);
  EXPECT_NEAR(r.reward.mean, 500.0, 5.0);
  EXPECT_NEAR(r.pull_share[0], 0.5, 0.01);
  EXPECT_DOUBLE_EQ(r.pull_share[0] + r.pull_share[1], 1.0);
  EXPECT_EQ(r.rejected_updates, 0);
  EXPECT_FALSE(r.bound.has_value());
}

// A config that fails validate() runs nothing instead of reading past an empty list of arms.
TEST(BanditTest, InvalidConfigRunsNothing) {
  BanditConfig c;
  EXPECT_EQ(validate(c).value_or(""), "arms: expected at least one arm");
  EXPECT_TRUE(run_bandit(c).pseudo_regret.empty());
  c.arms = {0.5};
  c.rounds = 0;
  EXPECT_EQ(validate(c).value_or(""), "rounds: expected 1 to 1000000000, got 0");
  EXPECT_TRUE(run_bandit(c).pseudo_regret.empty());
}

// Every arm has the same mean: whatever a rule picks, its pseudo-regret is exactly 0. One arm:
// both regrets are exactly 0 and it is always pulled.
TEST(BanditTest, EqualArmsAndOneArmHaveNoRegret) {
  for (const char* rule : {"exp3", "cmdragons", "rwm"}) {
    const BanditResult r = run_bandit(config_of(flags(rule, "0.4,0.4,0.4", "500", "10")));
    for (double x : r.pseudo_regret) EXPECT_EQ(x, 0.0) << rule;
    EXPECT_EQ(r.rejected_updates, 0) << rule;
  }
  const BanditResult one = run_bandit(config_of(flags("exp3", "0.7", "300", "5")));
  for (double x : one.pseudo_regret) EXPECT_EQ(x, 0.0);
  for (double x : one.realised_regret) EXPECT_EQ(x, 0.0);
  EXPECT_EQ(one.pull_share, (std::vector<double>{1.0}));
}

// Arms 0.2 and 0.8 swapping every 100 rounds over 1000 rounds: both arms have an expected
// total of 500, the best fixed arm's; uniform play also expects 500, a pseudo-regret near 0
// (per-seed deviation 9.49, 100 seeds: within 0 +- 3). The CMDragons rule follows the switches
// (a dozen failures drive the old best arm from the ceiling to the floor, a few successes lift
// the new one) and beats every fixed arm: its pseudo-regret is negative, by more than 100
// (about -180 on these seeds: it collects about 680 of the 800 a perfect follower would).
TEST(BanditTest, SwitchingAdversary) {
  BanditFlags f = flags("none", "0.2,0.8", "1000", "100");
  f.adversarial = "switch:100";
  const BanditResult none = run_bandit(config_of(f));
  EXPECT_NEAR(none.best_expected_total, 500.0, 1e-9);
  EXPECT_NEAR(none.pseudo.mean, 0.0, 3.0);

  f.rule = "cmdragons";
  const BanditResult cmd = run_bandit(config_of(f));
  EXPECT_LT(cmd.pseudo.mean, -100.0);
  EXPECT_LT(cmd.realised.mean, -100.0);
}

// Exp3 tuned for K = 3, T = 2000: its bound is 2 sqrt(e-1) sqrt(2000 * 3 ln 3) = 212.85. The
// mean pseudo-regret over 50 seeds, and the top of its 95 % interval, stay under it, as does
// the realised regret. RWM likewise under sqrt(2 * 2000 * 3 ln 3) = 114.8.
TEST(BanditTest, Exp3AndRwmStayUnderTheirBounds) {
  for (const char* rule : {"exp3", "rwm"}) {
    const BanditResult r = run_bandit(config_of(flags(rule, "0.3,0.5,0.7", "2000", "50")));
    ASSERT_TRUE(r.bound.has_value());
    ASSERT_TRUE(r.pseudo.ci95_half_width.has_value());
    EXPECT_LT(r.pseudo.mean + *r.pseudo.ci95_half_width, r.bound->value) << rule;
    EXPECT_LT(r.realised.mean, r.bound->value) << rule;
    // It learns: well below uniform play's 2000 * (0.7 - 0.5) = 400.
    EXPECT_LT(r.pseudo.mean, 0.5 * 400.0) << rule;
    EXPECT_GT(r.pull_share[2], 0.5) << rule;
    EXPECT_EQ(r.rejected_updates, 0) << rule;
  }
  EXPECT_NEAR(run_bandit(config_of(flags("exp3", "0.3,0.5,0.7", "2000", "1"))).bound->value, 212.85,
              0.01);
}

// Same config, same numbers; other seeds, other numbers. The rewards depend on the seed alone:
// two rules on the same seed see the same best-arm totals (realised regret + reward).
TEST(BanditTest, DeterministicAndPairedAcrossRules) {
  const BanditConfig c = config_of(flags("exp3", "0.3,0.6", "400", "20"));
  const BanditResult a = run_bandit(c);
  const BanditResult b = run_bandit(c);
  EXPECT_EQ(a.pseudo_regret, b.pseudo_regret);
  EXPECT_EQ(a.realised_regret, b.realised_regret);
  BanditConfig shifted = c;
  shifted.first_seed = 1000;
  EXPECT_NE(run_bandit(shifted).pseudo_regret, a.pseudo_regret);

  const BanditResult other = run_bandit(config_of(flags("cmdragons", "0.3,0.6", "400", "20")));
  EXPECT_NE(other.total_reward, a.total_reward);
  for (std::size_t s = 0; s < a.total_reward.size(); ++s) {
    EXPECT_EQ(a.realised_regret[s] + a.total_reward[s],
              other.realised_regret[s] + other.total_reward[s])
        << "seed " << s;
  }
}

TEST(BanditTest, TextAndJsonCarryTheSameNumbers) {
  const BanditResult r = run_bandit(config_of(flags("exp3", "0.2,0.5,0.8", "200", "10")));
  const Json j = bandit_json(r);
  EXPECT_EQ(j["rule"], "exp3");
  EXPECT_EQ(j["params"]["gamma"].get<double>(), r.config.adaptation.exp3.gamma);
  EXPECT_EQ(j["tuned"], Json::array({"gamma"}));
  EXPECT_EQ(j["arms"].size(), 3u);
  EXPECT_EQ(j["schedule"], "stationary");
  EXPECT_EQ(j["rounds"], 200);
  EXPECT_EQ(j["seeds"], 10);
  EXPECT_EQ(j["first_seed"], 1);
  EXPECT_EQ(j["best_arm"], 2);
  EXPECT_EQ(j["pseudo_regret"]["mean"].get<double>(), r.pseudo.mean);
  EXPECT_EQ(j["pseudo_regret"]["ci95"][0].get<double>(), r.pseudo.mean - *r.pseudo.ci95_half_width);
  EXPECT_EQ(j["realised_regret"]["n"], 10);
  EXPECT_EQ(j["bound"]["value"].get<double>(), r.bound->value);
  EXPECT_EQ(j["pull_share"].size(), 3u);
  EXPECT_EQ(j["rejected_updates"], 0);

  const std::string text = bandit_text(r);
  for (const char* label :
       {"bandit    exp3, gamma=", "arms      K = 3 Bernoulli: 0.2 0.5 0.8, stationary",
        "runs      T = 200 rounds x N = 10 seeds (1 to 10)", "best arm  2", "regret    ",
        "realised  ", "bound     ", "reward    ", "pulls     arm 0"}) {
    EXPECT_NE(text.find(label), std::string::npos) << label << "\n" << text;
  }
  std::ostringstream mean;
  mean << std::fixed << std::setprecision(2) << r.pseudo.mean;
  EXPECT_NE(text.find("regret    " + mean.str() + ", 95 % CI ["), std::string::npos) << text;

  const BanditResult none = run_bandit(config_of(flags("none", "0.5", "10", "1")));
  EXPECT_TRUE(bandit_json(none)["bound"].is_null());
  EXPECT_TRUE(bandit_json(none)["pseudo_regret"]["ci95"].is_null());
  EXPECT_NE(bandit_text(none).find("bound     none known"), std::string::npos);
  EXPECT_NE(bandit_text(none).find("(one seed: no interval)"), std::string::npos);
}

}  // namespace
}  // namespace arena
