// The `arena` command line program (DESIGN.md section 2, arena/cli/).
//
//   arena scenario FILE.json [--seed N] [--out DIR]
//
// runs a scenario and writes DIR/log.jsonl and DIR/summary.json (default DIR:
// runs/scenarios/<scenario name>), then prints a short summary: score, referee events, digest,
// for each perceiving team a line of its perception error report (issue 3, section 4), and the
// speed of the run with the wall time of its parts.
//
//   arena match --yellow TEAM.json --blue TEAM.json [--config MATCH.json] [--seed N]
//               [--half-s SECONDS] [--out DIR]
//
// plays a whole match (arena/match.h) and writes DIR/log.jsonl and DIR/summary.json (default DIR:
// runs/matches/<yellow>-vs-<blue>-seed<N>), then prints the one-screen result
// (arena/match_report.h).
//
//   arena tournament [SPEC.json] [--out DIR] [--jobs N] [--shard K/N] [--resume] [--logs ...]
//   arena ab --a A.json --b B.json --opponents O1.json,... --seeds RANGE [--gate] [--junit F]
//   arena merge DIR... --out DIR [--junit F]
//   arena verify DIR [--sample N] [--junit F]
//
// run, merge and check batch tournaments (arena/tournament_cli.h).
//
//   arena frame FILE.json --t SECONDS --team yellow|blue --out FILE.png [--overlay] [--seed N]
//
// runs the scenario up to t and writes what that team's camera sees then as a PNG, with the
// team's vision drawn over it when --overlay is given (arena/team_view.h).
//
//   arena render LOG --frame K [--out FILE.svg]
//
// draws frame line K (0-based) of a match log as a top-down SVG of the field (arena/field_svg.h):
// robots, ball and, for each robot of an acting team, its tactic and skill, its path, its aim and
// its target. Written to FILE.svg, or to stdout without --out.
//
// Exit codes: 0 on success, 2 for bad input (a file that is missing or is not valid JSON, an
// unknown key, a wrong type, a value out of range, a bad flag value, an output that cannot be
// written) and for usage errors, with "arena: error: ..." on stderr naming the file and the key
// or line:column, or the flag; 1 only for an internal error, which is caught and reported too:
// the program never crashes.
#include <CLI/CLI.hpp>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>

#include "arena/bandit.h"
#include "arena/config_json.h"
#include "arena/field_svg.h"
#include "arena/log_frame.h"
#include "arena/match.h"
#include "arena/match_report.h"
#include "arena/playbook_cli.h"
#include "arena/png_writer.h"
#include "arena/scenario.h"
#include "arena/team_view.h"
#include "arena/tournament_cli.h"

#include <unistd.h>

namespace {

constexpr int kExitBadInput = 2;
constexpr int kExitInternal = 1;

struct ScenarioOptions {
  std::string file;
  std::optional<std::uint64_t> seed;  // default: the scenario's own seed
  std::string out;
};

struct MatchOptions {
  std::string yellow;
  std::string blue;
  std::string config;  // empty: the default match config
  std::optional<std::uint64_t> seed;
  std::optional<double> half_s;
  std::string out;
};

struct FrameOptions {
  std::string file;
  std::optional<std::uint64_t> seed;
  double t_s = 0.0;
  std::string team;
  std::string out;
  bool overlay = false;
};

struct RenderOptions {
  std::string log;
  std::int64_t frame = 0;
  std::string out;  // empty: stdout
};

// CLI11 would wrap "-1" around to 2^64 - 1 and saturate overflows; seeds are parsed here.
std::optional<std::uint64_t> parse_seed(const std::string& text) {
  std::uint64_t value = 0;
  const char* last = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), last, value);
  if (text.empty() || ec != std::errc() || ptr != last) return std::nullopt;
  return value;
}

std::string fixed(double v, int digits) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << v;
  return out.str();
}

std::string seconds(double s) {
  return fixed(s, 3) + " s";
}

std::string mm(double m) {
  return fixed(m * 1000, 2) + " mm";
}

std::string percent(double f) {
  return fixed(f * 100, 1) + " %";
}

void print_perception(const arena::PerceptionReport& r) {
  const double deg = 180.0 / 3.14159265358979323846;
  std::cout << "perception " << sim::wire::to_string(r.team) << " (" << arena::to_string(r.mode)
            << ")\n";
  if (r.calibration.ran) {
    std::cout << "          calibration " << r.calibration.status << ", "
              << fixed(r.calibration.rms_px, 3) << " px RMS, camera position off by "
              << mm(r.calibration.position_error_m) << ", field at robot tops off by up to "
              << mm(r.calibration.field_error_max_m) << "\n";
  }
  std::cout << "          ball " << mm(r.ball_seen_m.rms()) << " RMS (median "
            << mm(r.ball_seen_m.percentile(0.5)) << ", 95 % " << mm(r.ball_seen_m.percentile(0.95))
            << ") while seen (" << percent(r.ball_seen_fraction()) << " of frames), "
            << mm(r.ball_unseen_m.rms()) << " while not\n";
  std::cout << "          own robots " << mm(r.own_position_m.rms()) << ", "
            << fixed(r.own_theta_rad.rms() * deg, 2) << " deg RMS, ids right in "
            << percent(r.own_ids_correct_fraction()) << " of frames ("
            << percent(r.own_detection_id_fraction()) << " of detections)\n";
  std::cout << "          own robots free " << mm(r.own_free_m.rms()) << " RMS ("
            << r.own_free_m.count << " robot-frames), in contact " << mm(r.own_contact_m.rms())
            << " RMS (" << r.own_contact_m.count << ")\n";
  std::cout << "          opponents " << mm(r.opponent_position_m.rms()) << " RMS, "
            << r.opponents_missing << " of " << r.opponents_expected << " missing\n";
  std::cout << "          detections (before tracking): ball " << mm(r.ball_detection_m.rms())
            << ", own " << mm(r.own_detection_m.rms()) << " and "
            << fixed(r.own_detection_theta_rad.rms() * deg, 2) << " deg, opponents "
            << mm(r.opponent_detection_m.rms()) << " RMS\n";
  std::cout << "          " << fixed(r.perception_s_per_frame() * 1000, 3)
            << " ms wall time per frame (" << r.timing.processed << " frames, " << r.timing.dropped
            << " dropped)\n";
}

void print_profile(const arena::MatchSummary& s) {
  const arena::RunProfile& p = s.profile;
  std::cout << "speed     " << fixed(s.speed_factor(), 1)
            << "x real time: " << seconds(s.wall_time_s) << " wall for "
            << seconds(s.rate.seconds(s.ticks)) << " simulated\n";
  std::cout << "          setup " << seconds(p.setup_s) << ", physics " << seconds(p.physics_s)
            << ", render " << seconds(p.render_s) << ", vision " << seconds(p.vision_s)
            << ", tracking " << seconds(p.tracking_s) << ", log " << seconds(p.log_s) << "\n";
}

// "stp (playbooks/teams/x.json)", "stp (inline)", "idle", "none".
std::string team_line(const arena::TeamSetup& t) {
  std::string text(arena::to_string(t.kind));
  if (t.kind == arena::TeamSetup::Kind::kStp) {
    text += " (" + (t.source.empty() ? std::string("inline") : t.source) + ")";
  }
  return text;
}

void print_summary(const arena::MatchSummary& s, const std::filesystem::path& out_dir) {
  std::cout << "scenario  " << s.scenario << " (seed " << s.seed << ")\n";
  if (!s.description.empty()) std::cout << "          " << s.description << "\n";
  std::cout << "duration  " << seconds(s.duration_s) << ", " << s.ticks << " ticks, " << s.frames
            << " frames\n";
  std::cout << "teams     yellow " << team_line(s.teams[0]) << ", blue " << team_line(s.teams[1])
            << "\n";
  std::cout << "score     yellow " << s.score.yellow << " : " << s.score.blue << " blue\n";
  std::cout << "events    " << s.referee_events.size() << "\n";
  for (const sim::RefereeEvent& e : s.referee_events) {
    std::cout << "          " << seconds(s.rate.seconds(e.time)) << "  " << e.kind;
    if (e.team) std::cout << " (" << sim::wire::to_string(*e.team) << ")";
    if (!e.detail.empty()) std::cout << ": " << e.detail;
    std::cout << "\n";
  }
  for (const arena::PerceptionReport& r : s.perception) print_perception(r);
  std::cout << "digest    " << s.log_digest << "\n";
  print_profile(s);
  std::cout << "out       " << out_dir.string() << " (log.jsonl, summary.json)\n";
}

// Where playbooks/ is for the built-in tournament: the current folder when it has one (the
// repository's root, as scripts/run starts), else the source tree this program was built from.
std::filesystem::path default_root() {
  if (std::filesystem::exists("playbooks/teams")) return ".";
  return STP_ARENA_SOURCE_ROOT;
}

int bad_input(const std::string& message) {
  std::cerr << "arena: error: " << message << "\n";
  return kExitBadInput;
}

int run_scenario_command(const ScenarioOptions& options) {
  const arena::Result<arena::Scenario> loaded = arena::load_scenario(options.file);
  if (!loaded.ok()) return bad_input(loaded.error().what());
  const arena::Scenario& scenario = loaded.value();
  const std::uint64_t seed = options.seed.value_or(scenario.seed);
  const std::filesystem::path out_dir =
      options.out.empty() ? std::filesystem::path("runs") / "scenarios" / scenario.name
                          : std::filesystem::path(options.out);
  const arena::Result<arena::MatchSummary> run =
      arena::run_scenario_to_dir(scenario, seed, out_dir);
  if (!run.ok()) return bad_input(run.error().what());
  print_summary(run.value(), out_dir);
  return 0;
}

int run_match_command(const MatchOptions& options) {
  std::optional<std::filesystem::path> config_path;
  if (!options.config.empty()) config_path = options.config;
  arena::Result<arena::MatchConfig> config = arena::load_match_config(config_path);
  if (!config.ok()) return bad_input(config.error().what());
  if (options.half_s) {
    if (!std::isfinite(*options.half_s)) return bad_input("--half-s: expected a number of seconds");
    config = arena::with_half_duration(config.value(), *options.half_s);
    if (!config.ok()) return bad_input(config.error().what());
  }
  arena::MatchSetup setup;
  setup.config = config.value();
  const arena::Result<arena::MatchTeam> yellow =
      arena::load_match_team(options.yellow, setup.config, sim::wire::TeamColour::kYellow);
  if (!yellow.ok()) return bad_input(std::string("--yellow: ") + yellow.error().what());
  const arena::Result<arena::MatchTeam> blue =
      arena::load_match_team(options.blue, setup.config, sim::wire::TeamColour::kBlue);
  if (!blue.ok()) return bad_input(std::string("--blue: ") + blue.error().what());
  setup.yellow = yellow.value();
  setup.blue = blue.value();
  const std::uint64_t seed = options.seed.value_or(1);
  const std::filesystem::path out_dir =
      options.out.empty()
          ? std::filesystem::path("runs") / "matches" /
                (setup.yellow.name + "-vs-" + setup.blue.name + "-seed" + std::to_string(seed))
          : std::filesystem::path(options.out);
  const arena::Result<arena::MatchSummary> run = arena::run_match_to_dir(setup, seed, out_dir);
  if (!run.ok()) return bad_input(run.error().what());
  std::cout << arena::match_result_text(setup, run.value(), out_dir);
  return 0;
}

int run_frame_command(const FrameOptions& options) {
  const auto team = arena::team_colour_from_string(options.team);
  if (!team) return bad_input("--team: expected yellow or blue, got '" + options.team + "'");
  if (!std::isfinite(options.t_s)) return bad_input("--t: expected a number of seconds");
  const arena::Result<arena::Scenario> loaded = arena::load_scenario(options.file);
  if (!loaded.ok()) return bad_input(loaded.error().what());
  const arena::Scenario& scenario = loaded.value();
  const std::uint64_t seed = options.seed.value_or(scenario.seed);
  const arena::Result<arena::RgbImage> image =
      arena::render_team_view(scenario, seed, {options.t_s, *team, options.overlay});
  if (!image.ok()) return bad_input(image.error().what());
  std::string error;
  if (!arena::write_png(options.out, image.value(), error)) {
    return bad_input("--out: " + error);
  }
  std::cout << "frame     " << scenario.name << " (seed " << seed
            << ") at t = " << seconds(options.t_s) << ", " << options.team << " camera"
            << (options.overlay ? " with the vision overlay" : "") << "\n";
  std::cout << "out       " << options.out << " (" << image.value().width << " x "
            << image.value().height << " PNG)\n";
  return 0;
}

int run_render_command(const RenderOptions& options) {
  const arena::Result<arena::FieldPicture> picture =
      arena::read_log_frame(options.log, options.frame);
  if (!picture.ok()) return bad_input(picture.error().what());
  const std::string svg = arena::field_svg(picture.value());
  if (options.out.empty()) {
    std::cout << svg;
    return 0;
  }
  std::ofstream out(options.out, std::ios::binary | std::ios::trunc);
  out << svg;
  out.close();
  if (!out) return bad_input("--out: " + options.out + ": cannot write file");
  std::cout << "render    " << options.log << " frame " << options.frame << "\n";
  std::cout << "out       " << options.out << " (SVG)\n";
  return 0;
}

// Parses --seed's text into `seed`; false (after printing the error) for a bad value.
bool read_seed(const CLI::Option* option, const std::string& text,
               std::optional<std::uint64_t>& seed) {
  if (option->count() == 0) return true;
  seed = parse_seed(text);
  if (seed) return true;
  std::cerr << "arena: error: --seed: expected an integer from 0 to 18446744073709551615, got '"
            << text << "'\n";
  return false;
}

int run_bandit_command(const arena::BanditFlags& flags, bool json) {
  const arena::Result<arena::BanditConfig> config = arena::bandit_config_from_flags(flags);
  if (!config.ok()) return bad_input(config.error().what());
  const arena::BanditResult result = arena::run_bandit(config.value());
  if (json) {
    std::cout << arena::bandit_json(result).dump(2) << "\n";
  } else {
    const std::string text = arena::bandit_text(result);
    std::cout << text << (text.ends_with('\n') ? "" : "\n");
  }
  return 0;
}

int print_playbook_result(const arena::PlaybookCommandResult& r) {
  std::cout << r.out;
  std::cerr << r.err;
  return r.ok ? 0 : kExitBadInput;
}

int run(int argc, char** argv) {
  CLI::App app{"Deterministic, headless RoboCup Small-Size (2004) simulation harness.", "arena"};
  app.require_subcommand(1);

  ScenarioOptions options;
  std::string seed_text;
  CLI::App* scenario = app.add_subcommand(
      "scenario", "Run a scenario file; writes DIR/log.jsonl and DIR/summary.json.");
  scenario->add_option("file", options.file, "Scenario JSON file")->required();
  CLI::Option* seed = scenario->add_option(
      "--seed", seed_text, "Match seed, 0 to 2^64-1 (default: the scenario's \"seed\")");
  scenario->add_option("--out", options.out,
                       "Output folder (default: runs/scenarios/<scenario name>)");

  MatchOptions match_options;
  std::string match_seed_text;
  double half_s = 0.0;
  CLI::App* match =
      app.add_subcommand("match",
                         "Play a whole match between two team configs; writes DIR/log.jsonl and "
                         "DIR/summary.json.");
  match->add_option("--yellow", match_options.yellow, "Team config JSON of the yellow team")
      ->required();
  match->add_option("--blue", match_options.blue, "Team config JSON of the blue team")->required();
  match->add_option("--config", match_options.config,
                    "Match config JSON (a scenario's \"config\" object; default: the defaults)");
  CLI::Option* match_seed =
      match->add_option("--seed", match_seed_text, "Match seed, 0 to 2^64-1 (default 1)");
  CLI::Option* half = match->add_option("--half-s", half_s,
                                        "Length of each half in seconds (default: the "
                                        "config's referee.half_duration_s, 600)");
  match->add_option("--out", match_options.out,
                    "Output folder (default: runs/matches/<yellow>-vs-<blue>-seed<N>)");

  arena::TournamentFlags tournament_flags;
  CLI::App* tournament =
      app.add_subcommand("tournament",
                         "Play every match of a tournament spec (the built-in default without one) "
                         "in parallel; resumable, shardable.");
  tournament->add_option("spec", tournament_flags.spec, "Tournament spec JSON (default: built in)");
  tournament->add_option("--out", tournament_flags.out,
                         "Output folder (default: runs/tournaments/<spec name>)");
  tournament->add_option("--jobs", tournament_flags.jobs, "Worker threads (default: the cores)");
  tournament->add_option("--shard", tournament_flags.shard,
                         "Play only slice K of N (K/N): the matches whose index mod N is K-1");
  tournament->add_flag("--resume", tournament_flags.resume,
                       "Continue the journal in --out, skipping the matches already in it");
  tournament->add_option("--logs", tournament_flags.logs,
                         "Per-match logs in DIR/logs: none (default), all, failures");
  tournament->add_option("--junit", tournament_flags.junit,
                         "Also write a JUnit XML summary (a case per match) to this file");

  arena::AbFlags ab_flags;
  double ab_half_s = 0.0;
  CLI::App* ab = app.add_subcommand(
      "ab",
      "Compare team A (baseline) and team B (candidate) against opponents on the same "
      "seeds and colours (paired design).");
  ab->add_option("--a", ab_flags.a, "Team config JSON of A, the baseline")->required();
  ab->add_option("--b", ab_flags.b, "Team config JSON of B, the candidate")->required();
  ab->add_option("--opponents", ab_flags.opponents, "Opponent team configs, comma-separated")
      ->required();
  ab->add_option("--seeds", ab_flags.seeds, "Seeds: 7, 1-20 or 1,2,9")->required();
  ab->add_option("--out", ab_flags.out, "Output folder (default: runs/ab)");
  ab->add_option("--jobs", ab_flags.jobs, "Worker threads (default: the cores)");
  CLI::Option* ab_half =
      ab->add_option("--half-s", ab_half_s, "Length of each half in seconds (default 600)");
  ab->add_option("--config", ab_flags.config, "Match config JSON (a scenario's \"config\")");
  ab->add_flag("--resume", ab_flags.resume, "Continue the comparison in --out");
  ab->add_flag("--gate", ab_flags.gate,
               "Exit 3 when, after Holm's correction over the opponents, B is significantly "
               "worse than A against some opponent (for CI)");
  ab->add_option("--junit", ab_flags.junit, "Also write a JUnit XML summary to this file");
  ab->add_option("--logs", ab_flags.logs, "Per-match logs: none (default), all, failures");

  arena::RegretFlags regret_flags;
  double regret_half_s = 0.0;
  CLI::App* regret = app.add_subcommand(
      "regret",
      "Play an adaptive team and one fixed-play baseline per offensive play against "
      "opponents; report the regret of adaptation and Tables 9 and 10.");
  regret->add_option("--team", regret_flags.team, "Team config JSON of the adaptive team")
      ->required();
  regret->add_option("--opponent", regret_flags.opponents, "Opponent team configs, comma-separated")
      ->required();
  regret->add_option("--seeds", regret_flags.seeds, "Seeds: 7, 1-20 or 1,2,9")->required();
  regret->add_option("--rules", regret_flags.rules,
                     "Adaptation rules to compare, comma-separated (default: the team's own)");
  regret->add_option("--out", regret_flags.out, "Output folder (default: runs/regret)");
  regret->add_option("--jobs", regret_flags.jobs, "Worker threads (default: the cores)");
  CLI::Option* regret_half =
      regret->add_option("--half-s", regret_half_s, "Length of each half in seconds (default 600)");
  regret->add_option("--config", regret_flags.config, "Match config JSON");
  regret->add_flag("--resume", regret_flags.resume, "Continue the run in --out");
  regret->add_option("--junit", regret_flags.junit, "Also write a JUnit XML summary to this file");

  std::vector<std::string> merge_dirs;
  std::string merge_out;
  CLI::App* merge = app.add_subcommand("merge", "Merge shard folders of one tournament.");
  merge->add_option("dirs", merge_dirs, "Shard output folders")->required();
  merge->add_option("--out", merge_out, "Folder for the merged journal and standings")->required();
  std::string merge_junit;
  merge->add_option("--junit", merge_junit, "Also write a JUnit XML summary to this file");

  std::string verify_dir;
  int verify_sample = 3;
  CLI::App* verify = app.add_subcommand(
      "verify", "Re-play a sample of a tournament's matches and check their log digests.");
  verify->add_option("dir", verify_dir, "Tournament output folder")->required();
  verify->add_option("--sample", verify_sample, "Matches to re-play (default 3)");
  std::string verify_junit;
  verify->add_option("--junit", verify_junit,
                     "Also write a JUnit XML summary to this file (a case per re-played match)");

  FrameOptions frame_options;
  std::string frame_seed_text;
  CLI::App* frame = app.add_subcommand(
      "frame", "Write what a team's camera sees at time t of a scenario as a PNG.");
  frame->add_option("file", frame_options.file, "Scenario JSON file")->required();
  frame->add_option("--t", frame_options.t_s, "Simulated time in seconds")->required();
  frame->add_option("--team", frame_options.team, "Whose camera: yellow or blue")->required();
  frame->add_option("--out", frame_options.out, "PNG file to write")->required();
  frame->add_flag("--overlay", frame_options.overlay,
                  "Draw the team's vision on the image: regions, ball, robots with ids");
  CLI::Option* frame_seed = frame->add_option(
      "--seed", frame_seed_text, "Match seed, 0 to 2^64-1 (default: the scenario's \"seed\")");

  RenderOptions render_options;
  CLI::App* render = app.add_subcommand(
      "render", "Draw frame line K of a match log as a top-down SVG of the field.");
  render->add_option("log", render_options.log, "Match log (log.jsonl)")->required();
  render->add_option("--frame", render_options.frame, "Frame line, 0-based")->required();
  render->add_option("--out", render_options.out, "SVG file to write (default: stdout)");

  arena::BanditFlags bandit_flags;
  bool bandit_json = false;
  CLI::App* bandit = app.add_subcommand(
      "bandit", "Run a play-weight adaptation rule on synthetic bandits and print its regret.");
  bandit->add_option("--rule", bandit_flags.rule, "Adaptation rule: none, cmdragons, exp3, rwm")
      ->required();
  bandit->add_option("--rule-params", bandit_flags.rule_params,
                     "Rule parameters as key=value,... (exp3: gamma; rwm: beta; cmdragons: "
                     "success_factor, completion_factor, min_weight, max_weight); exp3's gamma "
                     "and rwm's beta are tuned to K and T when not given");
  bandit
      ->add_option("--arms", bandit_flags.arms,
                   "Bernoulli arm probabilities, comma-separated (0.2,0.5,0.8)")
      ->required();
  bandit->add_option("--adversarial", bandit_flags.adversarial,
                     "Schedule of the arms' means: stationary (default) or switch:N (the means "
                     "rotate by one arm every N rounds)");
  bandit->add_option("--rounds", bandit_flags.rounds, "Rounds T per seed (default 1000)");
  bandit->add_option("--seeds", bandit_flags.seeds, "Number of seeds N (default 100)");
  bandit->add_option("--first-seed", bandit_flags.first_seed,
                     "First seed; seeds run from it upwards (default 1)");
  bandit->add_flag("--json", bandit_json, "Print the result as JSON instead of text");

  CLI::App* playbook = app.add_subcommand("playbook", "Check or print plays and playbooks.");
  playbook->require_subcommand(1);
  std::vector<std::string> check_files;
  CLI::App* check = playbook->add_subcommand(
      "check", "Parse and type-check play (.play, .ply) and playbook (.playbook, .plb) files.");
  check->add_option("files", check_files, "Play or playbook files")->required();
  std::string show_file;
  CLI::App* show =
      playbook->add_subcommand("show", "Print a play (or a playbook's plays) in canonical form.");
  show->add_option("file", show_file, "Play or playbook file")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);
    std::cerr << "arena: error: " << e.what() << "\nRun 'arena --help' for usage.\n";
    return kExitBadInput;
  }
  if (scenario->parsed()) {
    if (!read_seed(seed, seed_text, options.seed)) return kExitBadInput;
    return run_scenario_command(options);
  }
  if (match->parsed()) {
    if (!read_seed(match_seed, match_seed_text, match_options.seed)) return kExitBadInput;
    if (half->count() > 0) match_options.half_s = half_s;
    return run_match_command(match_options);
  }
  if (tournament->parsed()) {
    tournament_flags.terminal = ::isatty(STDOUT_FILENO) == 1;
    tournament_flags.default_root = default_root();
    return arena::tournament_command(tournament_flags, std::cout, std::cerr);
  }
  if (ab->parsed()) {
    ab_flags.terminal = ::isatty(STDOUT_FILENO) == 1;
    if (ab_half->count() > 0) ab_flags.half_s = ab_half_s;
    return arena::ab_command(ab_flags, std::cout, std::cerr);
  }
  if (regret->parsed()) {
    regret_flags.terminal = ::isatty(STDOUT_FILENO) == 1;
    if (regret_half->count() > 0) regret_flags.half_s = regret_half_s;
    return arena::regret_command(regret_flags, std::cout, std::cerr);
  }
  if (merge->parsed())
    return arena::merge_command(merge_dirs, merge_out, merge_junit, std::cout, std::cerr);
  if (verify->parsed())
    return arena::verify_command(verify_dir, verify_sample, verify_junit, std::cout, std::cerr);
  if (frame->parsed()) {
    if (!read_seed(frame_seed, frame_seed_text, frame_options.seed)) return kExitBadInput;
    return run_frame_command(frame_options);
  }
  if (render->parsed()) return run_render_command(render_options);
  if (bandit->parsed()) return run_bandit_command(bandit_flags, bandit_json);
  if (check->parsed()) {
    return print_playbook_result(
        arena::check_playbook_files({check_files.begin(), check_files.end()}));
  }
  if (show->parsed()) return print_playbook_result(arena::show_playbook_file(show_file));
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
