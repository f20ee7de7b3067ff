// The `arena` command line program (DESIGN.md section 2, arena/cli/).
//
//   arena scenario FILE.json [--seed N] [--out DIR]
//
// runs a scenario and writes DIR/log.jsonl and DIR/summary.json (default DIR:
// runs/scenarios/<scenario name>), then prints a short summary. Exit codes: 0 on success,
// 2 for bad input (a file that is missing or is not valid JSON, an unknown key, a wrong type,
// a value out of range, an output folder that cannot be written) and for usage errors, with
// "arena: error: ..." on stderr naming the file and the key or line:column; 1 only for an
// internal error, which is caught and reported too: the program never crashes.
#include <CLI/CLI.hpp>

#include <charconv>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>

#include "arena/scenario.h"

namespace {

constexpr int kExitBadInput = 2;
constexpr int kExitInternal = 1;

struct ScenarioOptions {
  std::string file;
  std::optional<std::uint64_t> seed;  // default: the scenario's own seed
  std::string out;
};

// CLI11 would wrap "-1" around to 2^64 - 1 and saturate overflows; seeds are parsed here.
std::optional<std::uint64_t> parse_seed(const std::string& text) {
  std::uint64_t value = 0;
  const char* last = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), last, value);
  if (text.empty() || ec != std::errc() || ptr != last) return std::nullopt;
  return value;
}

std::string seconds(double s) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(3) << s << " s";
  return out.str();
}

void print_summary(const arena::MatchSummary& s, const std::filesystem::path& out_dir) {
  std::cout << "scenario  " << s.scenario << " (seed " << s.seed << ")\n";
  if (!s.description.empty()) std::cout << "          " << s.description << "\n";
  std::cout << "duration  " << seconds(s.duration_s) << ", " << s.ticks << " ticks, " << s.frames
            << " frames\n";
  std::cout << "score     yellow " << s.score.yellow << " : " << s.score.blue << " blue\n";
  std::cout << "events    " << s.referee_events.size() << "\n";
  for (const sim::RefereeEvent& e : s.referee_events) {
    std::cout << "          " << seconds(s.rate.seconds(e.time)) << "  " << e.kind;
    if (e.team) std::cout << " (" << sim::wire::to_string(*e.team) << ")";
    if (!e.detail.empty()) std::cout << ": " << e.detail;
    std::cout << "\n";
  }
  std::cout << "digest    " << s.log_digest << "\n";
  std::cout << "out       " << out_dir.string() << " (log.jsonl, summary.json, " << std::fixed
            << std::setprecision(3) << s.wall_time_s << " s wall time)\n";
}

int run_scenario_command(const ScenarioOptions& options) {
  const arena::Result<arena::Scenario> loaded = arena::load_scenario(options.file);
  if (!loaded.ok()) {
    std::cerr << "arena: error: " << loaded.error().what() << "\n";
    return kExitBadInput;
  }
  const arena::Scenario& scenario = loaded.value();
  const std::uint64_t seed = options.seed.value_or(scenario.seed);
  const std::filesystem::path out_dir =
      options.out.empty() ? std::filesystem::path("runs") / "scenarios" / scenario.name
                          : std::filesystem::path(options.out);
  const arena::Result<arena::MatchSummary> run =
      arena::run_scenario_to_dir(scenario, seed, out_dir);
  if (!run.ok()) {
    std::cerr << "arena: error: " << run.error().what() << "\n";
    return kExitBadInput;
  }
  print_summary(run.value(), out_dir);
  return 0;
}

int run(int argc, char** argv) {
  CLI::App app{"Deterministic, headless RoboCup Small-Size (2004) simulation harness.", "arena"};
  app.require_subcommand(1);
  ScenarioOptions options;
  CLI::App* scenario = app.add_subcommand(
      "scenario", "Run a scenario file; writes DIR/log.jsonl and DIR/summary.json.");
  scenario->add_option("file", options.file, "Scenario JSON file")->required();
  std::string seed_text;
  CLI::Option* seed = scenario->add_option(
      "--seed", seed_text, "Match seed, 0 to 2^64-1 (default: the scenario's \"seed\")");
  scenario->add_option("--out", options.out,
                       "Output folder (default: runs/scenarios/<scenario name>)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);
    std::cerr << "arena: error: " << e.what() << "\nRun 'arena --help' for usage.\n";
    return kExitBadInput;
  }
  if (seed->count() > 0) {
    options.seed = parse_seed(seed_text);
    if (!options.seed) {
      std::cerr << "arena: error: --seed: expected an integer from 0 to 18446744073709551615, got '"
                << seed_text << "'\n";
      return kExitBadInput;
    }
  }
  if (scenario->parsed()) return run_scenario_command(options);
  return kExitBadInput;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "arena: internal error: " << e.what() << "\n";
  } catch (...) {
    std::cerr << "arena: internal error\n";
  }
  return kExitInternal;
}
