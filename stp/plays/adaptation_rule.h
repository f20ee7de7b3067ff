// Play-weight adaptation (paper, section 5.4): the rule that the team config selects
// ("adaptation": {"rule": ..., parameters}) and the object that keeps the play weights of one
// playbook under that rule. The rules, one file each:
//
//   none       fixed_rule.h      the playbook's weights, never changed
//   cmdragons  cmdragons_rule.h  x4 / x4/3 / x3/4 / x1/4 per result, within a floor and a
//                                ceiling (the default: DESIGN.md section 7)
//   exp3       exp3_rule.h       Exp3 (Auer et al. 2002) on rewards, gamma exploration
//   rwm        rwm_rule.h        randomized weighted majority (Littlestone and Warmuth 1994)
//                                on importance-weighted losses
//
// All of them map a play's result to a reward through the one table of outcome_reward.h
// (cmdragons through its own multipliers). The play engine uses a rule like this:
//
//   std::optional<PlaySelection> s = rule.select(applicable, decisions);   // play starts
//   ...                                                                    // play runs
//   rule.update(s->play, result, s->probability);                          // play ends
//
// passing the probability the play was chosen with (Exp3 and RWM importance-weight by it;
// the applicable set may have changed since, which is why it is remembered, not recomputed).
// Rule parameters are set by key, from the team config's JSON or from a "gamma=0.1,..." string
// (the bandit tool's --rule-params); every error names the key.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "sim/wire/random_stream.h"
#include "stp/plays/cmdragons_rule.h"
#include "stp/plays/exp3_rule.h"
#include "stp/plays/fixed_rule.h"
#include "stp/plays/play.h"
#include "stp/plays/play_selection.h"
#include "stp/plays/rwm_rule.h"

namespace stp::plays {

enum class RuleKind { kFixed, kCmdragons, kExp3, kRwm };
// "none", "cmdragons", "exp3", "rwm": the names of the team config and the CLI.
const char* to_string(RuleKind kind);
std::optional<RuleKind> rule_kind_from(std::string_view name);
// "none, cmdragons, exp3, rwm", for error messages.
std::string rule_kind_names();

struct AdaptationConfig {
  RuleKind rule = RuleKind::kCmdragons;
  // The parameters of each rule; only the selected rule's are used (and validated).
  CmdragonsConfig cmdragons;
  Exp3Config exp3;
  RwmConfig rwm;
  bool operator==(const AdaptationConfig&) const = default;

  // The selected rule's first bad parameter ("gamma must be in (0, 1], got 0"), or nothing.
  std::optional<std::string> validate() const;
};

// The parameter keys of a rule, in a fixed order (none has none):
//   cmdragons: success_factor, completion_factor, min_weight, max_weight
//   exp3: gamma          rwm: beta
std::vector<std::string_view> rule_param_keys(RuleKind kind);
// Sets one parameter of config.rule; an error naming the key when the rule has no such
// parameter ("unknown parameter 'eta' for rule exp3 (its parameters: gamma)"). Values are not
// range-checked here: validate() does that once all are set.
std::optional<std::string> set_rule_param(AdaptationConfig& config, std::string_view key,
                                          double value);
// The value of one parameter of config.rule, nothing for an unknown key.
std::optional<double> rule_param(const AdaptationConfig& config, std::string_view key);

struct RuleParamsParse {
  std::vector<std::string> keys;     // the keys set, in the order given
  std::optional<std::string> error;  // the first problem, naming the key; keys is then partial
};
// Sets parameters of config.rule from "key=value[,key=value...]" (spaces around keys, values
// and commas are allowed; "" sets nothing). Errors: an item without '=', a value that is not a
// number, an unknown key, a key given twice.
RuleParamsParse parse_rule_params(std::string_view text, AdaptationConfig& config);
// The selected rule's parameters as "key=value,..." (shortest exact decimal), "" for none.
std::string rule_params_text(const AdaptationConfig& config);

// The weights of a playbook's plays (by index, in the playbook's order) under one rule.
class AdaptationRule {
 public:
  // `config` must pass validate(); `initial` are the playbook's (positive) weights.
  AdaptationRule(const AdaptationConfig& config, const std::vector<double>& initial);

  RuleKind kind() const { return kind_; }
  std::size_t size() const { return size_; }
  // The current weights, in the playbook's units (for reports and the log).
  std::vector<double> weights() const;
  // The distribution the rule selects from over the applicable plays (0 for the others; all
  // zeros when none is applicable).
  std::vector<double> probabilities(const std::vector<bool>& applicable) const;
  // Draws one applicable play from probabilities() (play_selection.h: one uniform draw, none
  // when no play is applicable).
  std::optional<PlaySelection> select(const std::vector<bool>& applicable,
                                      sim::wire::RandomStream& decisions) const;
  // A play ended with `result`, having been chosen with `probability`. False (and no change)
  // for a play out of range, or a probability outside (0, 1] for the rules that divide by it.
  bool update(std::size_t play, PlayResult result, double probability);

 private:
  RuleKind kind_ = RuleKind::kFixed;
  std::variant<FixedRule, CmdragonsRule, Exp3Rule, RwmRule> rule_;
  std::size_t size_ = 0;
};

}  // namespace stp::plays
