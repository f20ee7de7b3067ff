// `arena sweep SPEC.json [--out DIR] [--jobs N] [--resume] [--shard K/N] [--logs ...]`: a
// parameter sweep by tournament (batch/sweep.h, docs/sweep.md). Prints progress, the candidates
// ranked by the paired goal difference and by the game-quality targets, and writes DIR/sweep.json,
// DIR/best_team.json and DIR/report.html besides the tournament's files (default DIR:
// runs/sweeps/<spec name>). A shard (--shard K/N) plays its slice only; the report comes after
// `arena merge` of the shards' folders, from `arena sweep SPEC --out MERGED --resume`.
// `arena sweep --list-parameters` prints the team parameters as docs/team-config.md lists them.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <thread>

#include "arena/batch/journal.h"
#include "arena/batch/sweep.h"
#include "arena/batch/tournament.h"
#include "arena/cli/commands.h"
#include "arena/io/bounds.h"
#include "arena/io/shell_word.h"
#include "arena/io/team_parameters.h"
#include "arena/report/sweep_html_report.h"

namespace arena::cli {

namespace {

struct SweepOptions {
  std::string spec;
  std::string out;
  int jobs = 0;
  bool resume = false;
  std::string shard;
  std::string logs = "none";
  bool list = false;
};

bool write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  return static_cast<bool>(out);
}

// The spec with its paths made absolute, as DIR/spec.json (what `arena merge` copies along).
Json spec_copy(const SweepSpec& s) {
  Json copy = s.written;
  copy["team"] = std::filesystem::absolute(s.team).lexically_normal().string();
  Json opponents = Json::array();
  for (const std::filesystem::path& o : s.opponents)
    opponents.push_back(std::filesystem::absolute(o).lexically_normal().string());
  copy["opponents"] = std::move(opponents);
  return copy;
}

std::string command_line(const SweepOptions& o, const std::filesystem::path& out) {
  std::string c = "arena sweep " + shell_word(o.spec) + " --out " + shell_word(out.string());
  if (!o.shard.empty()) c += " --shard " + shell_word(o.shard);
  if (o.logs != "none") c += " --logs " + shell_word(o.logs);
  return c;
}

Result<TournamentOptions> options_of(const SweepOptions& o, const std::filesystem::path& out) {
  TournamentOptions t;
  t.out_dir = out;
  if (const auto why = bounds::check("--jobs", o.jobs, bounds::count(0, bounds::kMaxJobs)))
    return InputError(*why);
  t.jobs =
      o.jobs > 0 ? o.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (!o.shard.empty()) {
    Result<Shard> shard = parse_shard(o.shard);
    if (!shard.ok()) return shard.error();
    t.shard = shard.value();
  }
  const std::optional<KeepLogs> logs = keep_logs_from(o.logs);
  if (!logs) return InputError("--logs: expected none, all or failures, got '" + o.logs + "'");
  t.logs = *logs;
  t.log_compression = LogCompression::kNone;
  t.resume = o.resume;
  t.progress = &std::cout;
  t.progress_is_terminal = ::isatty(STDOUT_FILENO) == 1;
  return t;
}

void print_matches(const TournamentResult& r) {
  char wall[32];
  std::snprintf(wall, sizeof wall, "%.1f", r.wall_s);
  std::cout << "\nmatches   " << r.matches << " (" << r.played << " played now, " << r.skipped
            << " already in the journal"
            << (r.failed > 0 ? ", " + std::to_string(r.failed) + " failed" : "") << ") in " << wall
            << " s\n";
  if (!r.example_replay.empty()) std::cout << "replay    " << r.example_replay << "\n";
}

int report(const SweepPlan& plan, const SweepOptions& o, const std::filesystem::path& out) {
  const SweepReport r = sweep_report(plan, journal_entries(out));
  const Json best = candidate_team_json(plan, r.best, out);
  SweepHtmlInput in{"Parameter sweep " + plan.tournament.name,
                    command_line(o, out),
                    plan.tournament.digest,
                    std::string(to_string(plan.spec.design.kind)),
                    static_cast<int>(plan.spec.seeds.size()),
                    static_cast<int>(plan.spec.opponents.size())};
  const bool written = write_text(out / "sweep.json", to_json(r).dump(2) + "\n") &&
                       write_text(out / "best_team.json", best.dump(2) + "\n") &&
                       write_text(out / "report.html", sweep_html(in, r));
  if (!written)
    return bad_input(out.string() + ": cannot write sweep.json, best_team.json or report.html");
  std::cout << "\n" << format_sweep(r);
  std::cout << "out       " << out.string()
            << " (sweep.json, best_team.json, candidates/, results.jsonl, match.json)\n";
  std::cout << "report    " << (out / "report.html").string() << "\n";
  return 0;
}

int run(const SweepOptions& o) {
  if (o.list) {
    std::cout << parameters_markdown();
    return 0;
  }
  if (o.spec.empty()) return bad_input("sweep: name the sweep spec (SPEC.json)");
  Result<SweepSpec> spec = load_sweep_spec(o.spec);
  if (!spec.ok()) return bad_input(spec.error().what());
  const std::filesystem::path out =
      o.out.empty() ? std::filesystem::path("runs/sweeps") /
                          (spec.value().name.empty() ? std::filesystem::path(o.spec).stem().string()
                                                     : spec.value().name)
                    : std::filesystem::path(o.out);
  Result<TournamentOptions> options = options_of(o, out);
  if (!options.ok()) return bad_input(options.error().what());
  Result<SweepPlan> plan = plan_sweep(spec.value(), out);
  if (!plan.ok()) return bad_input(plan.error().what());
  if (!o.resume && std::filesystem::exists(journal_path(out)))
    return bad_input(journal_path(out).string() +
                     " already exists: resume the sweep with --resume, or choose another --out");
  if (const std::optional<InputError> bad = write_candidate_files(plan.value(), out))
    return bad_input(bad->what());
  const TournamentSpec& t = plan.value().tournament;
  std::cout << "sweep     " << t.name << ": " << plan.value().candidates.size()
            << " candidates and the base; opponents " << spec.value().opponents.size() << ", seeds "
            << t.seeds.size() << ", both colours: " << match_jobs(t).size() << " matches"
            << (options.value().shard ? " (shard " + to_string(*options.value().shard) + ")" : "")
            << ", " << options.value().jobs << " workers, spec " << t.digest.substr(0, 12) << "\n";
  const Result<TournamentResult> r = run_tournament(t, options.value());
  if (!r.ok()) return bad_input(r.error().what());
  print_matches(r.value());
  if (!write_text(out / "spec.json", spec_copy(spec.value()).dump(2) + "\n"))
    return bad_input((out / "spec.json").string() + ": cannot write");
  if (options.value().shard) {
    std::cout << "shard     " << o.shard << " played: " << r.value().played << " matches ("
              << r.value().skipped << " already in the journal); merge the shards' folders "
              << "with `arena merge DIR... --out M`, then `arena sweep " << shell_word(o.spec)
              << " --out M --resume` writes the report\n";
    return r.value().failed > 0 ? kExitInternal : 0;
  }
  const int code = report(plan.value(), o, out);
  if (code != 0) return code;
  return r.value().failed > 0 ? kExitInternal : 0;
}

}  // namespace

Command add_sweep_command(CLI::App& app) {
  auto options = std::make_shared<SweepOptions>();
  CLI::App* sweep = app.add_subcommand(
      "sweep",
      "Sweep team-config parameters: each candidate of a grid, random or Latin-hypercube design "
      "plays the spec's opponents paired with the unchanged config (same seeds and colours); "
      "ranked with 95 % intervals and Holm's correction, the best written as a team config.");
  sweep->add_option("spec", options->spec, "Sweep spec JSON (docs/sweep.md)");
  sweep->add_option("--out", options->out, "Output folder (default runs/sweeps/<spec name>)");
  sweep->add_option("--jobs", options->jobs, "Worker threads (default: the cores)");
  sweep->add_flag("--resume", options->resume, "Continue the sweep in --out");
  sweep->add_option("--shard", options->shard, "Play only shard K/N of the matches");
  sweep->add_option("--logs", options->logs, "Per-match logs: none (default), all, failures");
  sweep->add_flag("--list-parameters", options->list,
                  "Print the team parameters (key, unit, default, range) and exit");
  return {sweep, [options] { return run(*options); }};
}

}  // namespace arena::cli
