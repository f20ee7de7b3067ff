// The adaptation rule chosen by the team config; see adaptation_rule.h.
#include "stp/plays/adaptation_rule.h"

#include <array>
#include <charconv>
#include <system_error>

namespace stp::plays {

namespace {

constexpr std::array<std::pair<RuleKind, const char*>, 4> kRuleNames = {{
    {RuleKind::kFixed, "none"},
    {RuleKind::kCmdragons, "cmdragons"},
    {RuleKind::kExp3, "exp3"},
    {RuleKind::kRwm, "rwm"},
}};

struct ParamRef {
  std::string_view key;
  double* value;
};

// The selected rule's parameters as (key, field) pairs, in rule_param_keys() order.
std::vector<ParamRef> params_of(AdaptationConfig& c) {
  switch (c.rule) {
    case RuleKind::kFixed:
      return {};
    case RuleKind::kCmdragons:
      return {{"success_factor", &c.cmdragons.success_factor},
              {"completion_factor", &c.cmdragons.completion_factor},
              {"min_weight", &c.cmdragons.min_weight},
              {"max_weight", &c.cmdragons.max_weight}};
    case RuleKind::kExp3:
      return {{"gamma", &c.exp3.gamma}};
    case RuleKind::kRwm:
      return {{"beta", &c.rwm.beta}};
  }
  return {};
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

std::string shortest(double v) {
  std::array<char, 64> buffer{};
  const auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), v);
  return ec == std::errc() ? std::string(buffer.data(), end) : std::string("?");
}

std::variant<FixedRule, CmdragonsRule, Exp3Rule, RwmRule> make_rule(
    const AdaptationConfig& config, const std::vector<double>& initial) {
  switch (config.rule) {
    case RuleKind::kFixed:
      return FixedRule(initial);
    case RuleKind::kCmdragons:
      return CmdragonsRule(config.cmdragons, initial);
    case RuleKind::kExp3:
      return Exp3Rule(config.exp3, initial);
    case RuleKind::kRwm:
      return RwmRule(config.rwm, initial);
  }
  return FixedRule(initial);
}

}  // namespace

const char* to_string(RuleKind kind) {
  for (const auto& [k, name] : kRuleNames) {
    if (k == kind) return name;
  }
  return "?";
}

std::optional<RuleKind> rule_kind_from(std::string_view name) {
  for (const auto& [k, n] : kRuleNames) {
    if (name == n) return k;
  }
  return std::nullopt;
}

std::string rule_kind_names() {
  std::string out;
  for (const auto& [k, name] : kRuleNames) {
    if (!out.empty()) out += ", ";
    out += name;
  }
  return out;
}

std::optional<std::string> AdaptationConfig::validate() const {
  switch (rule) {
    case RuleKind::kFixed:
      return std::nullopt;
    case RuleKind::kCmdragons:
      return cmdragons.validate();
    case RuleKind::kExp3:
      return exp3.validate();
    case RuleKind::kRwm:
      return rwm.validate();
  }
  return std::nullopt;
}

std::vector<std::string_view> rule_param_keys(RuleKind kind) {
  AdaptationConfig c;
  c.rule = kind;
  std::vector<std::string_view> keys;
  for (const ParamRef& p : params_of(c)) keys.push_back(p.key);
  return keys;
}

std::optional<std::string> set_rule_param(AdaptationConfig& config, std::string_view key,
                                          double value) {
  for (const ParamRef& p : params_of(config)) {
    if (p.key == key) {
      *p.value = value;
      return std::nullopt;
    }
  }
  std::string known;
  for (std::string_view k : rule_param_keys(config.rule)) {
    if (!known.empty()) known += ", ";
    known += k;
  }
  return "unknown parameter '" + std::string(key) + "' for rule " + to_string(config.rule) +
         (known.empty() ? " (it has no parameters)" : " (its parameters: " + known + ")");
}

std::optional<double> rule_param(const AdaptationConfig& config, std::string_view key) {
  AdaptationConfig copy = config;
  for (const ParamRef& p : params_of(copy)) {
    if (p.key == key) return *p.value;
  }
  return std::nullopt;
}

RuleParamsParse parse_rule_params(std::string_view text, AdaptationConfig& config) {
  RuleParamsParse out;
  if (trim(text).empty()) return out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = text.find(',', start);
    const std::string_view item = trim(
        text.substr(start, comma == std::string_view::npos ? text.size() - start : comma - start));
    start = comma == std::string_view::npos ? text.size() + 1 : comma + 1;
    if (item.empty()) {
      out.error = "empty parameter (a stray comma?) in '" + std::string(trim(text)) + "'";
      return out;
    }
    const std::size_t eq = item.find('=');
    if (eq == std::string_view::npos) {
      out.error = "expected key=value, got '" + std::string(item) + "'";
      return out;
    }
    const std::string_view key = trim(item.substr(0, eq));
    const std::string_view value_text = trim(item.substr(eq + 1));
    if (key.empty()) {
      out.error = "expected a key before '=' in '" + std::string(item) + "'";
      return out;
    }
    for (const std::string& k : out.keys) {
      if (k == key) {
        out.error = "parameter '" + std::string(key) + "' given twice";
        return out;
      }
    }
    double value = 0.0;
    const char* last = value_text.data() + value_text.size();
    const auto [ptr, ec] = std::from_chars(value_text.data(), last, value);
    if (value_text.empty() || ec != std::errc() || ptr != last) {
      out.error = "parameter '" + std::string(key) + "': expected a number, got '" +
                  std::string(value_text) + "'";
      return out;
    }
    if (auto bad = set_rule_param(config, key, value)) {
      out.error = *bad;
      return out;
    }
    out.keys.emplace_back(key);
  }
  return out;
}

std::string rule_params_text(const AdaptationConfig& config) {
  AdaptationConfig copy = config;
  std::string out;
  for (const ParamRef& p : params_of(copy)) {
    if (!out.empty()) out += ",";
    out += p.key;
    out += "=";
    out += shortest(*p.value);
  }
  return out;
}

AdaptationRule::AdaptationRule(const AdaptationConfig& config, const std::vector<double>& initial)
    : kind_(config.rule), rule_(make_rule(config, initial)), size_(initial.size()) {}

std::vector<double> AdaptationRule::weights() const {
  return std::visit([](const auto& r) { return std::vector<double>(r.weights()); }, rule_);
}

std::vector<double> AdaptationRule::probabilities(const std::vector<bool>& applicable) const {
  return std::visit([&](const auto& r) { return r.probabilities(applicable); }, rule_);
}

std::optional<PlaySelection> AdaptationRule::select(const std::vector<bool>& applicable,
                                                    sim::wire::RandomStream& decisions) const {
  return select_play(probabilities(applicable), applicable, decisions);
}

bool AdaptationRule::update(std::size_t play, PlayResult result, double probability) {
  return std::visit([&](auto& r) { return r.update(play, result, probability); }, rule_);
}

}  // namespace stp::plays
