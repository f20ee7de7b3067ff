// `arena branch LOG --frame K [--yellow TEAM] [--blue TEAM] [--a A.json --b B.json --side COLOUR]
// [--seeds 1-20] [--for S] [--jobs N] [--logs] [--out DIR]`: matches started from frame K of a
// match log (batch/branch.h, docs/branch.md); the summary on stdout, branch.json and branch.html
// in DIR (default runs/branches/<log folder>-frame<K>), the runs' logs in DIR/logs with --logs.
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include "arena/batch/branch.h"
#include "arena/batch/tournament_spec.h"
#include "arena/cli/commands.h"
#include "arena/io/bounds.h"
#include "arena/io/shell_word.h"
#include "arena/report/branch_html_report.h"

namespace arena::cli {

namespace {

struct BranchOptions {
  std::string log;
  std::int64_t frame = 0;
  std::string yellow, blue, a, b, side;
  std::string seeds = "1-20";
  double for_s = 10.0;
  int jobs = 1;
  bool logs = false;
  std::string out;
};

bool write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  return static_cast<bool>(out);
}

std::string command_line(const BranchOptions& o) {
  std::string c = "arena branch " + shell_word(o.log) + " --frame " + std::to_string(o.frame);
  for (const auto& [flag, value] :
       {std::pair{"--yellow", o.yellow}, std::pair{"--blue", o.blue}, std::pair{"--a", o.a},
        std::pair{"--b", o.b}, std::pair{"--side", o.side}}) {
    if (!value.empty()) c += std::string(" ") + flag + " " + shell_word(value);
  }
  return c + " --seeds " + shell_word(o.seeds);
}

// The options as a spec; the error names the flag.
Result<BranchSpec> spec_of(const BranchOptions& o) {
  BranchSpec spec;
  spec.log = o.log;
  spec.frame = o.frame;
  if (!o.yellow.empty()) spec.teams[0] = o.yellow;
  if (!o.blue.empty()) spec.teams[1] = o.blue;
  if (!o.a.empty()) spec.a = o.a;
  if (!o.b.empty()) spec.b = o.b;
  if (!o.side.empty()) {
    spec.side = team_colour_from_string(o.side);
    if (!spec.side) return InputError("--side: expected yellow or blue, got '" + o.side + "'");
  }
  if ((spec.a || spec.b || spec.side) && (!spec.a || !spec.b || !spec.side))
    return InputError("--a, --b and --side go together: give all three (the side A and B play)");
  if (spec.side && spec.teams[sim::wire::index(*spec.side)])
    return InputError("--" + o.side + ": the " + o.side + " side is A or B (--side " + o.side +
                      "); give --" + o.side + " only for the other side");
  Result<std::vector<std::uint64_t>> seeds = parse_seed_list(o.seeds);
  if (!seeds.ok()) return seeds.error();
  spec.seeds = seeds.value();
  if (const auto why = bounds::check("--for", o.for_s, bounds::positive_duration_s()))
    return InputError(*why);
  spec.for_s = o.for_s;
  if (const auto why = bounds::check("--jobs", o.jobs, bounds::count(1, bounds::kMaxJobs)))
    return InputError(*why);
  spec.jobs = o.jobs;
  return spec;
}

int run(const BranchOptions& o) {
  Result<BranchSpec> spec = spec_of(o);
  if (!spec.ok()) return bad_input(spec.error().what());
  std::filesystem::path out = o.out;
  if (out.empty()) {
    const std::filesystem::path parent = std::filesystem::path(o.log).parent_path().filename();
    out = std::filesystem::path("runs/branches") /
          ((parent.empty() ? std::string("log") : parent.string()) + "-frame" +
           std::to_string(o.frame));
  }
  if (o.logs) spec.value().logs = out / "logs";
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) return bad_input(out.string() + ": cannot create the output folder: " + ec.message());
  Result<BranchResult> result = run_branch(spec.value());
  if (!result.ok()) return bad_input(result.error().what());
  const bool written =
      write_text(out / "branch.json", to_json(result.value()).dump(1) + "\n") &&
      write_text(out / "branch.html", branch_html(result.value(), command_line(o)));
  if (!written) return bad_input(out.string() + ": cannot write branch.json or branch.html");
  std::cout << summary_text(result.value()) << "wrote " << (out / "branch.json").string() << " and "
            << (out / "branch.html").string() << "\n";
  return 0;
}

}  // namespace

Command add_branch_command(CLI::App& app) {
  auto options = std::make_shared<BranchOptions>();
  CLI::App* branch = app.add_subcommand(
      "branch",
      "Start matches from frame K of a match log on many seeds: the outcomes (goals, the ball "
      "at the end, the plays that ran) with 95 % intervals; --a/--b compares two teams on one "
      "side, paired by seed.");
  branch->add_option("log", options->log, "Match log (log.jsonl)")->required();
  branch->add_option("--frame", options->frame, "Frame line K to start from (0: the first)")
      ->required();
  branch->add_option("--yellow", options->yellow, "Team config of yellow (default: the logged)");
  branch->add_option("--blue", options->blue, "Team config of blue (default: the logged)");
  branch->add_option("--a", options->a, "Paired form: team config A, on --side");
  branch->add_option("--b", options->b, "Paired form: team config B, on --side");
  branch->add_option("--side", options->side, "Paired form: the side A and B play (yellow, blue)");
  branch->add_option("--seeds", options->seeds, "Seeds: 7, 1-20 or 1,2,9 (default 1-20)");
  branch->add_option("--for", options->for_s, "Seconds each run plays (default 10)");
  branch->add_option("--jobs", options->jobs, "Worker threads (default 1)");
  branch->add_flag("--logs", options->logs, "Also write each run's match log to DIR/logs");
  branch->add_option("--out", options->out,
                     "Output folder (default runs/branches/<log folder>-frame<K>)");
  return {branch, [options] { return run(*options); }};
}

}  // namespace arena::cli
