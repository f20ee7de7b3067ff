// Tests for the adaptation rule of the team config (stp/plays/adaptation_rule.cpp): rule names,
// the default (cmdragons, DESIGN.md section 7), parameters by key and from "k=v,..." strings
// with errors that name the key, validation of the selected rule only, and the rule object
// dispatching to the chosen rule.
#include "stp/plays/adaptation_rule.h"

#include <gtest/gtest.h>

namespace stp::plays {
namespace {

AdaptationConfig with_rule(RuleKind kind) {
  AdaptationConfig c;
  c.rule = kind;
  return c;
}

std::string parse_error(RuleKind kind, std::string_view text) {
  AdaptationConfig c = with_rule(kind);
  const RuleParamsParse p = parse_rule_params(text, c);
  EXPECT_TRUE(p.error.has_value()) << text;
  return p.error.value_or("no error");
}

TEST(AdaptationRuleTest, RuleNamesRoundTrip) {
  for (RuleKind k : {RuleKind::kFixed, RuleKind::kCmdragons, RuleKind::kExp3, RuleKind::kRwm}) {
    EXPECT_EQ(rule_kind_from(to_string(k)), k);
  }
  EXPECT_EQ(rule_kind_from("none"), RuleKind::kFixed);
  EXPECT_FALSE(rule_kind_from("fixed").has_value());
  EXPECT_FALSE(rule_kind_from("EXP3").has_value());
  EXPECT_EQ(rule_kind_names(), "none, cmdragons, exp3, rwm");
}

TEST(AdaptationRuleTest, DefaultIsTheCmdragonsRule) {
  const AdaptationConfig c;
  EXPECT_EQ(c.rule, RuleKind::kCmdragons);
  EXPECT_EQ(c.cmdragons.success_factor, 4.0);
  EXPECT_EQ(c.cmdragons.completion_factor, 4.0 / 3.0);
  EXPECT_FALSE(c.validate().has_value());
}

TEST(AdaptationRuleTest, ParsesParametersOfTheSelectedRule) {
  AdaptationConfig c = with_rule(RuleKind::kExp3);
  const RuleParamsParse p = parse_rule_params(" gamma = 0.05 ", c);
  EXPECT_FALSE(p.error.has_value());
  EXPECT_EQ(p.keys, (std::vector<std::string>{"gamma"}));
  EXPECT_EQ(c.exp3.gamma, 0.05);

  c = with_rule(RuleKind::kCmdragons);
  const RuleParamsParse q = parse_rule_params("min_weight=0.001,success_factor=2", c);
  EXPECT_FALSE(q.error.has_value());
  EXPECT_EQ(q.keys, (std::vector<std::string>{"min_weight", "success_factor"}));
  EXPECT_EQ(c.cmdragons.min_weight, 0.001);
  EXPECT_EQ(c.cmdragons.success_factor, 2.0);
  EXPECT_EQ(c.cmdragons.completion_factor, 4.0 / 3.0);  // untouched

  c = with_rule(RuleKind::kRwm);
  EXPECT_TRUE(parse_rule_params("", c).keys.empty());
  EXPECT_FALSE(parse_rule_params("", c).error.has_value());
  EXPECT_EQ(c, with_rule(RuleKind::kRwm));
}

TEST(AdaptationRuleTest, ParameterErrorsNameTheKey) {
  EXPECT_EQ(parse_error(RuleKind::kExp3, "eta=0.5"),
            "unknown parameter 'eta' for rule exp3 (its parameters: gamma)");
  EXPECT_EQ(parse_error(RuleKind::kFixed, "gamma=0.1"),
            "unknown parameter 'gamma' for rule none (it has no parameters)");
  EXPECT_EQ(parse_error(RuleKind::kExp3, "gamma=abc"),
            "parameter 'gamma': expected a number, got 'abc'");
  EXPECT_EQ(parse_error(RuleKind::kExp3, "gamma=0.1x"),
            "parameter 'gamma': expected a number, got '0.1x'");
  EXPECT_EQ(parse_error(RuleKind::kExp3, "gamma"), "expected key=value, got 'gamma'");
  EXPECT_EQ(parse_error(RuleKind::kExp3, "gamma=0.1,gamma=0.2"), "parameter 'gamma' given twice");
  EXPECT_EQ(parse_error(RuleKind::kExp3, "=0.1"), "expected a key before '=' in '=0.1'");
  EXPECT_EQ(parse_error(RuleKind::kExp3, "gamma=0.1,"),
            "empty parameter (a stray comma?) in 'gamma=0.1,'");
  EXPECT_EQ(parse_error(RuleKind::kRwm, "beta="), "parameter 'beta': expected a number, got ''");
}

TEST(AdaptationRuleTest, ValidatesOnlyTheSelectedRule) {
  AdaptationConfig c = with_rule(RuleKind::kExp3);
  c.exp3.gamma = 0.0;
  EXPECT_EQ(c.validate().value_or(""), "gamma must be in (0, 1], got 0");
  c.rule = RuleKind::kFixed;  // exp3's bad gamma is not used
  EXPECT_FALSE(c.validate().has_value());
  c.rule = RuleKind::kRwm;
  c.rwm.beta = 1.5;
  EXPECT_EQ(c.validate().value_or(""), "beta must be in (0, 1), got 1.5");
}

TEST(AdaptationRuleTest, ParamsTextRoundTrips) {
  const AdaptationConfig c;
  const std::string text = rule_params_text(c);
  EXPECT_EQ(text,
            "success_factor=4,completion_factor=1.3333333333333333,min_weight=0.01,"
            "max_weight=16");
  AdaptationConfig back;
  back.cmdragons = CmdragonsConfig{2, 2, 2, 2};
  EXPECT_FALSE(parse_rule_params(text, back).error.has_value());
  EXPECT_EQ(back, c);
  EXPECT_EQ(rule_params_text(with_rule(RuleKind::kFixed)), "");
  EXPECT_EQ(rule_param(c, "min_weight"), 0.01);
  EXPECT_FALSE(rule_param(c, "gamma").has_value());
  EXPECT_EQ(rule_param_keys(RuleKind::kRwm), (std::vector<std::string_view>{"beta"}));
}

TEST(AdaptationRuleTest, DispatchesToTheConfiguredRule) {
  AdaptationRule cmd(AdaptationConfig{}, {1, 1});
  EXPECT_EQ(cmd.kind(), RuleKind::kCmdragons);
  EXPECT_EQ(cmd.size(), 2u);
  EXPECT_TRUE(cmd.update(0, PlayResult::kSucceeded, 0.5));
  EXPECT_EQ(cmd.weights(), (std::vector<double>{4, 1}));
  EXPECT_DOUBLE_EQ(cmd.probabilities({true, true})[0], 0.8);

  AdaptationRule none(with_rule(RuleKind::kFixed), {1, 1});
  EXPECT_TRUE(none.update(0, PlayResult::kSucceeded, 0.5));
  EXPECT_EQ(none.weights(), (std::vector<double>{1, 1}));

  AdaptationConfig exp3 = with_rule(RuleKind::kExp3);
  exp3.exp3.gamma = 0.5;
  AdaptationRule e(exp3, {1, 1});
  EXPECT_FALSE(e.update(0, PlayResult::kSucceeded, 0.0));  // Exp3 divides by the probability
  EXPECT_TRUE(e.update(0, PlayResult::kSucceeded, 0.5));
  EXPECT_GT(e.weights()[0], e.weights()[1]);

  AdaptationRule r(with_rule(RuleKind::kRwm), {1, 1});
  EXPECT_TRUE(r.update(0, PlayResult::kFailed, 0.5));
  EXPECT_LT(r.weights()[0], r.weights()[1]);
}

// The engine's cycle: select among the applicable plays, then update with the probability the
// play was chosen with. Plays outside the mask are never chosen; no applicable play, no draw.
TEST(AdaptationRuleTest, SelectStaysInsideTheMask) {
  AdaptationConfig config = with_rule(RuleKind::kExp3);
  AdaptationRule rule(config, {1, 1, 1, 1});
  sim::wire::RandomStream rng(5, "adaptation-test");
  const std::vector<bool> mask = {false, true, false, true};
  for (int i = 0; i < 200; ++i) {
    const std::optional<PlaySelection> s = rule.select(mask, rng);
    ASSERT_TRUE(s.has_value());
    EXPECT_TRUE(mask[s->play]);
    EXPECT_TRUE(rule.update(s->play, s->play == 1 ? PlayResult::kSucceeded : PlayResult::kFailed,
                            s->probability));
  }
  EXPECT_GT(rule.weights()[1], rule.weights()[3]);
  EXPECT_EQ(rule.weights()[0], rule.weights()[2]);  // never ran: unchanged relative to each other
  sim::wire::RandomStream twin = rng;
  EXPECT_FALSE(rule.select({false, false, false, false}, rng).has_value());
  EXPECT_EQ(rng.next_u64(), twin.next_u64());
}

}  // namespace
}  // namespace stp::plays
