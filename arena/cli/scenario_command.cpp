// `arena scenario FILE.json [--seed N] [--out DIR] [--log-compress none|zstd]`: runs a scenario
// (arena/run/scenario.h) and writes DIR/log.jsonl, DIR/summary.json and DIR/view.html, the replay
// page of the log (arena/report/replay_page.h; default DIR: runs/scenarios/<scenario name>), then
// prints a short summary: score, referee events, digest, for each perceiving team a line of its
// perception error report (arena/run/perception_report.h), and the speed of the run with the
// wall time of its parts.
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "arena/cli/commands.h"
#include "arena/io/number_format.h"
#include "arena/log/log_compression.h"
#include "arena/report/replay_page.h"
#include "arena/run/scenario.h"

namespace arena::cli {

namespace {

struct ScenarioOptions {
  std::string file;
  std::optional<std::uint64_t> seed;  // default: the scenario's own seed
  std::string out;
  std::optional<SeedOption> seed_option;
  std::string log_compress = "none";
};

std::string seconds(double s) {
  return fixed(s, 3) + " s";
}

std::string mm(double m) {
  return fixed(m * 1000, 2) + " mm";
}

// An RMS error, or "no samples" (a camera that drops every frame sees nothing, which must not
// read as a perfect 0.00 mm).
std::string mm(const ErrorStats& e) {
  return e.count > 0 ? mm(e.rms()) : "no samples";
}

std::string degrees(const ErrorStats& e) {
  return e.count > 0 ? fixed(e.rms() * 180.0 / 3.14159265358979323846, 2) + " deg" : "no samples";
}

std::string percent(double f) {
  return fixed(f * 100, 1) + " %";
}

void print_perception(const PerceptionReport& r) {
  std::cout << "perception " << sim::wire::to_string(r.team) << " (" << to_string(r.mode) << ")\n";
  if (r.calibration.ran) {
    std::cout << "          calibration " << r.calibration.status << ", "
              << fixed(r.calibration.rms_px, 3) << " px RMS, camera position off by "
              << mm(r.calibration.position_error_m) << ", field at robot tops off by up to "
              << mm(r.calibration.field_error_max_m) << "\n";
  }
  std::cout << "          ball " << mm(r.ball_seen_m) << " RMS (median "
            << mm(r.ball_seen_m.percentile(0.5)) << ", 95 % " << mm(r.ball_seen_m.percentile(0.95))
            << ") while seen (" << percent(r.ball_seen_fraction()) << " of frames), "
            << mm(r.ball_unseen_m) << " while not\n";
  std::cout << "          own robots " << mm(r.own_position_m) << ", " << degrees(r.own_theta_rad)
            << " RMS, ids right in " << percent(r.own_ids_correct_fraction()) << " of frames ("
            << percent(r.own_detection_id_fraction()) << " of detections)\n";
  std::cout << "          own robots free " << mm(r.own_free_m) << " RMS (" << r.own_free_m.count
            << " robot-frames), in contact " << mm(r.own_contact_m) << " RMS ("
            << r.own_contact_m.count << ")\n";
  std::cout << "          opponents " << mm(r.opponent_position_m) << " RMS, "
            << r.opponents_missing << " of " << r.opponents_expected << " missing\n";
  std::cout << "          detections (before tracking): ball " << mm(r.ball_detection_m) << ", own "
            << mm(r.own_detection_m) << " and " << degrees(r.own_detection_theta_rad)
            << ", opponents " << mm(r.opponent_detection_m) << " RMS\n";
  std::cout << "          " << fixed(r.perception_s_per_frame() * 1000, 3)
            << " ms wall time per frame (" << r.timing.processed << " frames, " << r.timing.dropped
            << " dropped)\n";
}

void print_profile(const MatchSummary& s) {
  const RunProfile& p = s.profile;
  std::cout << "speed     " << fixed(s.speed_factor(), 1)
            << "x real time: " << seconds(s.wall_time_s) << " wall for "
            << seconds(s.rate.seconds(s.ticks)) << " simulated\n";
  std::cout << "          setup " << seconds(p.setup_s) << ", physics " << seconds(p.physics_s)
            << ", render " << seconds(p.render_s) << ", vision " << seconds(p.vision_s)
            << ", tracking " << seconds(p.tracking_s) << ", log " << seconds(p.log_s) << "\n";
}

// "stp (playbooks/teams/x.json)", "stp (inline)", "idle", "none".
std::string team_line(const TeamSetup& t) {
  std::string text(to_string(t.kind));
  if (t.kind == TeamSetup::Kind::kStp) {
    text += " (" + (t.source.empty() ? std::string("inline") : t.source) + ")";
  }
  return text;
}

void print_summary(const MatchSummary& s, const std::filesystem::path& out_dir) {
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
  for (const PerceptionReport& r : s.perception) print_perception(r);
  std::cout << "digest    " << s.log_digest << "\n";
  print_profile(s);
  std::cout << "out       " << out_dir.string() << " (" << s.log_file
            << ", summary.json, view.html)\n";
}

int run_scenario_command(ScenarioOptions& options) {
  if (!options.seed_option->read(options.seed)) return kExitBadInput;
  const std::optional<LogCompression> compression = log_compression_from(options.log_compress);
  if (!compression)
    return bad_input("--log-compress: expected none or zstd, got '" + options.log_compress + "'");
  const Result<Scenario> loaded = load_scenario(options.file);
  if (!loaded.ok()) return bad_input(loaded.error().what());
  const Scenario& scenario = loaded.value();
  const std::uint64_t seed = options.seed.value_or(scenario.seed);
  const std::filesystem::path out_dir =
      options.out.empty() ? std::filesystem::path("runs") / "scenarios" / scenario.name
                          : std::filesystem::path(options.out);
  const Result<MatchSummary> run = run_scenario_to_dir(scenario, seed, out_dir, *compression);
  if (!run.ok()) return bad_input(run.error().what());
  const std::filesystem::path log = out_dir / run.value().log_file;
  const Result<std::size_t> view = write_replay_page_file(log, replay_page_path(log));
  if (!view.ok()) return bad_input(view.error().what());
  print_summary(run.value(), out_dir);
  return 0;
}

}  // namespace

Command add_scenario_command(CLI::App& app) {
  auto options = std::make_shared<ScenarioOptions>();
  CLI::App* scenario = app.add_subcommand(
      "scenario", "Run a scenario file; writes DIR/log.jsonl and DIR/summary.json.");
  scenario->add_option("file", options->file, "Scenario JSON file")->required();
  options->seed_option.emplace(*scenario,
                               "Match seed, 0 to 2^64-1 (default: the scenario's \"seed\")");
  scenario->add_option("--out", options->out,
                       "Output folder (default: runs/scenarios/<scenario name>)");
  scenario->add_option("--log-compress", options->log_compress,
                       "The log as none (DIR/log.jsonl, default) or zstd (DIR/log.jsonl.zst)");
  return {scenario, [options] { return run_scenario_command(*options); }};
}

}  // namespace arena::cli
