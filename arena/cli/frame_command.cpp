// `arena frame FILE.json --t SECONDS --team yellow|blue --out FILE.png [--overlay] [--seed N]`:
// runs the scenario up to t and writes what that team's camera sees then as a PNG, with the
// team's vision drawn over it when --overlay is given (arena/report/team_view.h).
#include <cmath>
#include <cstdint>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "arena/cli/commands.h"
#include "arena/io/number_format.h"
#include "arena/io/png_writer.h"
#include "arena/report/team_view.h"
#include "arena/run/scenario.h"

namespace arena::cli {

namespace {

struct FrameOptions {
  std::string file;
  std::optional<std::uint64_t> seed;
  std::optional<SeedOption> seed_option;
  double t_s = 0.0;
  std::string team;
  std::string out;
  bool overlay = false;
};

int run_frame_command(FrameOptions& options) {
  if (!options.seed_option->read(options.seed)) return kExitBadInput;
  const auto team = team_colour_from_string(options.team);
  if (!team) return bad_input("--team: expected yellow or blue, got '" + options.team + "'");
  if (!std::isfinite(options.t_s)) return bad_input("--t: expected a number of seconds");
  const Result<Scenario> loaded = load_scenario(options.file);
  if (!loaded.ok()) return bad_input(loaded.error().what());
  const Scenario& scenario = loaded.value();
  const std::uint64_t seed = options.seed.value_or(scenario.seed);
  const Result<RgbImage> image =
      render_team_view(scenario, seed, {options.t_s, *team, options.overlay});
  if (!image.ok()) return bad_input(image.error().what());
  std::string error;
  if (!write_png(options.out, image.value(), error)) {
    return bad_input("--out: " + error);
  }
  std::cout << "frame     " << scenario.name << " (seed " << seed
            << ") at t = " << fixed(options.t_s, 3) << " s, " << options.team << " camera"
            << (options.overlay ? " with the vision overlay" : "") << "\n";
  std::cout << "out       " << options.out << " (" << image.value().width << " x "
            << image.value().height << " PNG)\n";
  return 0;
}

}  // namespace

Command add_frame_command(CLI::App& app) {
  auto options = std::make_shared<FrameOptions>();
  CLI::App* frame = app.add_subcommand(
      "frame", "Write what a team's camera sees at time t of a scenario as a PNG.");
  frame->add_option("file", options->file, "Scenario JSON file")->required();
  frame->add_option("--t", options->t_s, "Simulated time in seconds")->required();
  frame->add_option("--team", options->team, "Whose camera: yellow or blue")->required();
  frame->add_option("--out", options->out, "PNG file to write")->required();
  frame->add_flag("--overlay", options->overlay,
                  "Draw the team's vision on the image: regions, ball, robots with ids");
  options->seed_option.emplace(*frame,
                               "Match seed, 0 to 2^64-1 (default: the scenario's \"seed\")");
  return {frame, [options] { return run_frame_command(*options); }};
}

}  // namespace arena::cli
