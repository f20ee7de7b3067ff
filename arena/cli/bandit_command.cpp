// `arena bandit --rule RULE --arms P1,P2,... [--rounds T] [--seeds N] [--json]`: runs a
// play-weight adaptation rule on synthetic Bernoulli bandits and prints its regret
// (arena/batch/bandit.h).
#include <iostream>
#include <memory>
#include <string>

#include "arena/batch/bandit.h"
#include "arena/cli/commands.h"

namespace arena::cli {

namespace {

struct BanditOptions {
  BanditFlags flags;
  bool json = false;
};

int run_bandit_command(const BanditOptions& options) {
  const Result<BanditConfig> config = bandit_config_from_flags(options.flags);
  if (!config.ok()) return bad_input(config.error().what());
  const BanditResult result = run_bandit(config.value());
  if (options.json) {
    std::cout << bandit_json(result).dump(2) << "\n";
  } else {
    const std::string text = bandit_text(result);
    std::cout << text << (text.ends_with('\n') ? "" : "\n");
  }
  return 0;
}

}  // namespace

Command add_bandit_command(CLI::App& app) {
  auto options = std::make_shared<BanditOptions>();
  BanditFlags& flags = options->flags;
  CLI::App* bandit = app.add_subcommand(
      "bandit", "Run a play-weight adaptation rule on synthetic bandits and print its regret.");
  bandit->add_option("--rule", flags.rule, "Adaptation rule: none, cmdragons, exp3, rwm")
      ->required();
  bandit->add_option("--rule-params", flags.rule_params,
                     "Rule parameters as key=value,... (exp3: gamma; rwm: beta; cmdragons: "
                     "success_factor, completion_factor, min_weight, max_weight); exp3's gamma "
                     "and rwm's beta are tuned to K and T when not given");
  bandit
      ->add_option("--arms", flags.arms,
                   "Bernoulli arm probabilities, comma-separated (0.2,0.5,0.8)")
      ->required();
  bandit->add_option("--adversarial", flags.adversarial,
                     "Schedule of the arms' means: stationary (default) or switch:N (the means "
                     "rotate by one arm every N rounds)");
  bandit->add_option("--rounds", flags.rounds, "Rounds T per seed (default 1000)");
  bandit->add_option("--seeds", flags.seeds, "Number of seeds N (default 100)");
  bandit->add_option("--first-seed", flags.first_seed,
                     "First seed; seeds run from it upwards (default 1)");
  bandit->add_flag("--json", options->json, "Print the result as JSON instead of text");
  return {bandit, [options] { return run_bandit_command(*options); }};
}

}  // namespace arena::cli
