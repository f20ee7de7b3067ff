// The batch commands (tournament_cli.h).
#include "arena/cli/tournament_cli.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <thread>

#include "arena/batch/ab.h"
#include "arena/batch/game_quality_totals.h"
#include "arena/batch/journal.h"
#include "arena/batch/junit.h"
#include "arena/batch/match_record.h"
#include "arena/batch/regret.h"
#include "arena/batch/regret_journals.h"
#include "arena/batch/tournament.h"
#include "arena/io/bounds.h"
#include "arena/io/replace_file.h"
#include "arena/io/shell_word.h"
#include "arena/log/log_compression.h"
#include "arena/log/log_sink.h"
#include "arena/report/ab_html_report.h"
#include "arena/report/match_report.h"
#include "arena/report/regret_html_report.h"
#include "arena/report/replay_page.h"
#include "arena/report/tournament_html_report.h"
#include "arena/run/match.h"
#include "arena/run/match_summary.h"

namespace arena {

namespace {

constexpr int kBadInput = 2;
constexpr int kMismatch = 1;

int fail(std::ostream& err, const std::string& message) {
  err << "arena: error: " << message << "\n";
  return kBadInput;
}

// --jobs: 0 for one worker per core, else a count of workers.
std::optional<std::string> jobs_problem(int jobs) {
  return bounds::check("--jobs", jobs, bounds::count(0, bounds::kMaxJobs));
}

// The first top-level key (in the replay's order, then the journal's) whose value differs between
// a journal line and the line its replay gives, leaving out "wall" (the wall-clock figures, the
// only ones that differ between identical runs).
std::optional<std::string> first_difference(const Json& journal, const Json& replay) {
  // Compared as unordered objects: a merged journal sorts the keys of its lines.
  const auto same = [](const Json& a, const Json& b) {
    return nlohmann::json::parse(a.dump()) == nlohmann::json::parse(b.dump());
  };
  for (const auto& [key, value] : replay.items()) {
    if (key == "wall") continue;
    if (!journal.contains(key) || !same(journal.at(key), value)) return key;
  }
  for (const auto& [key, value] : journal.items()) {
    if (key != "wall" && !replay.contains(key)) return key;
  }
  return std::nullopt;
}

// The spec as written, with its team paths made absolute: what `verify` re-loads.
Json spec_copy(const Json& spec, const std::filesystem::path& base) {
  Json copy = spec;
  for (Json& t : copy.at("teams"))
    t = std::filesystem::absolute(base / t.get<std::string>()).lexically_normal().string();
  return copy;
}

void print_result(const TournamentResult& r, const std::filesystem::path& dir, std::ostream& out) {
  out << "\n" << format_table(r.standings);
  out << "\nmatches   " << r.matches << " (" << r.played << " played now, " << r.skipped
      << " already in the journal";
  if (r.failed > 0) out << ", " << r.failed << " failed";
  char wall[32];
  std::snprintf(wall, sizeof wall, "%.1f", r.wall_s);
  out << ") in " << wall << " s\n";
  if (!r.example_replay.empty()) out << "replay    " << r.example_replay << "\n";
  out << "out       " << dir.string()
      << " (results.jsonl, standings.json, match.json, spec.json)\n";
}

struct LoadedSpec {
  TournamentSpec spec;
  Json written;  // the spec file's JSON, for DIR/spec.json
  std::filesystem::path base;
};

Result<LoadedSpec> load_spec(const TournamentFlags& f) {
  LoadedSpec l;
  if (f.spec.empty()) {
    Result<TournamentSpec> s = default_tournament(f.default_root);
    if (!s.ok()) return s.error();
    l.spec = s.value();
    l.base = f.default_root;
    l.written = {{"name", l.spec.name}, {"teams", Json::array()}, {"match", l.spec.match_json}};
    for (const SpecTeam& t : l.spec.teams)
      l.written["teams"].push_back(std::filesystem::relative(t.path, f.default_root).string());
    Json pairings = Json::array();
    for (const auto& [a, b] : l.spec.pairings)
      pairings.push_back({l.spec.teams[a].name, l.spec.teams[b].name});
    l.written["pairings"] = pairings;
    l.written["seeds"] = l.spec.seeds;
    return l;
  }
  Result<TournamentSpec> s = load_tournament_spec(f.spec);
  if (!s.ok()) return s.error();
  l.spec = s.value();
  l.base = std::filesystem::path(f.spec).parent_path();
  l.written = parse_json_file(f.spec);
  return l;
}

std::vector<JunitCase> match_cases(const std::string& classname, const std::vector<Json>& entries) {
  std::vector<JunitCase> cases;
  for (const Json& e : entries) {
    JunitCase c;
    c.classname = classname;
    c.name = e.at("key").get<std::string>();
    if (e.contains("wall")) c.time_s = e.at("wall").value("wall_time_s", 0.0);
    if (e.contains("error")) {
      c.failure = e.at("error").get<std::string>();
    } else {
      c.output = e.at("yellow").get<std::string>() + " " +
                 std::to_string(e.at("score").at("yellow").get<int>()) + ":" +
                 std::to_string(e.at("score").at("blue").get<int>()) + " " +
                 e.at("blue").get<std::string>() + ", log digest " +
                 e.at("log_digest").get<std::string>();
    }
    cases.push_back(std::move(c));
  }
  return cases;
}

// The matches, then a case per opponent and rule with its contextual regret per selection and
// its verdicts: a report, not a test, so it fails only when the rule had no selection to judge.
std::vector<JunitCase> regret_cases(const RegretReport& report, const std::vector<Json>& entries) {
  std::vector<JunitCase> cases = match_cases("regret.matches", entries);
  for (const OpponentRegret& o : report.opponents) {
    for (const RuleResult& r : o.rules) {
      JunitCase c;
      c.classname = "regret." + o.opponent;
      c.name = r.rule;
      if (r.reward_per_selection.runs == 0) {
        c.failure = "no offensive selection against " + o.opponent;
      } else {
        char text[200];
        std::snprintf(text, sizeof text,
                      "contextual regret %.3f per selection, reward %.3f per selection and %.3f "
                      "per minute (mean over %d runs)",
                      r.regret_per_selection.mean, r.reward_per_selection.mean,
                      r.reward_per_minute.mean, r.reward_per_selection.runs);
        c.output = text;
        for (const VersusNone& v : r.versus_none) c.output += "; " + verdict_line(v.verdict);
      }
      cases.push_back(std::move(c));
    }
  }
  return cases;
}

bool write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream o(path, std::ios::binary | std::ios::trunc);
  o << text;
  o.close();
  return static_cast<bool>(o);
}

// " --flag value" when the value is not empty.
std::string flag(const std::string& name, const std::string& value) {
  return value.empty() ? "" : " " + name + " " + shell_word(value);
}

std::string half_flag(std::optional<double> half_s) {
  return half_s ? " --half-s " + format_number(*half_s) : "";
}

// The compression of a tournament's kept logs: --log-compress when given, else zstd for
// --logs all (a whole tournament's logs are big) and plain for --logs failures (a few logs,
// read soon). Empty for a name that is neither none nor zstd.
std::optional<LogCompression> kept_log_compression(const std::string& flag, KeepLogs logs) {
  if (flag.empty()) return logs == KeepLogs::kAll ? LogCompression::kZstd : LogCompression::kNone;
  return log_compression_from(flag);
}

// The replay page of a journal line's match, relative to DIR, when DIR/logs keeps its log: the
// page is written beside the log (replay_page.h) unless it is already there and newer. Empty
// when the log was not kept, or when its page cannot be written (the report says "–").
std::string match_view(const std::filesystem::path& dir, const Json& e) {
  if (!e.contains("index") || !e.contains("yellow") || !e.contains("blue") || !e.contains("seed") ||
      !e.at("index").is_number_integer() || !e.at("yellow").is_string() ||
      !e.at("blue").is_string() || !e.at("seed").is_number_unsigned())
    return "";
  const std::optional<std::filesystem::path> kept = find_log_file(
      match_log_path(dir, e.at("index").get<std::int64_t>(), e.at("yellow").get<std::string>(),
                     e.at("blue").get<std::string>(), e.at("seed").get<std::uint64_t>()));
  if (!kept) return "";
  const std::filesystem::path& log = *kept;
  std::error_code ec;
  const std::filesystem::path page = replay_page_path(log);
  const bool fresh =
      std::filesystem::exists(page, ec) &&
      std::filesystem::last_write_time(page, ec) >= std::filesystem::last_write_time(log, ec);
  if (!fresh && !write_replay_page_file(log, page).ok()) return "";
  return "logs/" + page.filename().string();
}

// The report's input shared by the commands: the journal's lines with their replay commands
// (none when `spec` is null) and the facts every page gives. The command line leaves out
// --jobs, --resume and --junit, which change nothing in the results, so that the page of a run
// does not depend on them.
TournamentHtmlInput html_input(const std::string& title, const std::string& command,
                               const TournamentSpec* spec, const std::string& digest,
                               const Standings& standings, const std::filesystem::path& dir) {
  TournamentHtmlInput in;
  in.title = title;
  in.command = command;
  in.standings = standings;
  in.entries = journal_entries(dir);
  int failed = 0;
  for (const Json& e : in.entries) {
    failed += e.contains("error") ? 1 : 0;
    in.replay.push_back(spec != nullptr ? replay_command(*spec, e, dir) : "");
    in.views.push_back(match_view(dir, e));
  }
  in.facts.emplace_back("spec digest", digest);
  if (spec != nullptr) {
    std::string teams;
    for (const SpecTeam& t : spec->teams) teams += (teams.empty() ? "" : ", ") + t.name;
    in.facts.emplace_back("teams", teams);
    in.facts.emplace_back("seeds", std::to_string(spec->seeds.size()));
    in.facts.emplace_back("halves",
                          format_number(spec->match.world.referee.half_duration_s) + " s each");
  }
  in.facts.emplace_back("matches in the journal",
                        std::to_string(in.entries.size()) +
                            (failed > 0 ? " (" + std::to_string(failed) + " failed)" : ""));
  in.facts.emplace_back("folder", dir.string());
  return in;
}

// Writes DIR/report.html and prints its path, the command's last line; false when it cannot.
bool write_report(const std::filesystem::path& dir, const std::string& html, std::ostream& out) {
  const std::filesystem::path path = dir / "report.html";
  if (!write_file(path, html)) return false;
  out << "report    " << path.string() << "\n";
  return true;
}

// DIR/quality.json and DIR/quality.txt: each team's game-quality figures against each opponent
// and over all its matches (game_quality_totals.h), e.g. for scripts/game-quality.
bool write_quality(const std::filesystem::path& dir, const std::vector<Json>& entries,
                   const Standings& standings, std::ostream& out) {
  const std::vector<QualityTotals> totals =
      quality_totals(entries, report_teams(standings, entries), true);
  if (!write_file(dir / "quality.json", to_json(totals).dump(2) + "\n") ||
      !write_file(dir / "quality.txt", quality_totals_text(totals)))
    return false;
  out << "quality   " << (dir / "quality.txt").string() << " (and quality.json)\n";
  return true;
}

}  // namespace

int tournament_command(const TournamentFlags& f, std::ostream& out, std::ostream& err) {
  Result<LoadedSpec> loaded = [&]() -> Result<LoadedSpec> {
    try {
      return load_spec(f);
    } catch (const InputError& e) {
      return e;
    }
  }();
  if (!loaded.ok()) return fail(err, loaded.error().what());
  const LoadedSpec& l = loaded.value();
  TournamentOptions o;
  o.out_dir = f.out.empty() ? std::filesystem::path("runs") / "tournaments" /
                                  (l.spec.name.empty() ? "tournament" : l.spec.name)
                            : std::filesystem::path(f.out);
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  o.jobs = f.jobs > 0 ? f.jobs : static_cast<int>(cores);
  if (const auto why = jobs_problem(f.jobs)) return fail(err, *why);
  if (!f.junit.empty()) {
    if (const auto why = replace_problem(f.junit))
      return fail(err, "--junit: " + f.junit + ": " + *why);
  }
  if (!f.shard.empty()) {
    Result<Shard> shard = parse_shard(f.shard);
    if (!shard.ok()) return fail(err, shard.error().what());
    o.shard = shard.value();
  }
  const std::optional<KeepLogs> logs = keep_logs_from(f.logs);
  if (!logs) return fail(err, "--logs: expected none, all or failures, got '" + f.logs + "'");
  o.logs = *logs;
  const std::optional<LogCompression> compression = kept_log_compression(f.log_compress, *logs);
  if (!compression)
    return fail(err, "--log-compress: expected none or zstd, got '" + f.log_compress + "'");
  o.log_compression = *compression;
  o.resume = f.resume;
  o.progress = &out;
  o.progress_is_terminal = f.terminal;
  o.spec_source = f.spec;

  out << "tournament " << (l.spec.name.empty() ? "(unnamed)" : l.spec.name) << ": "
      << l.spec.teams.size() << " teams, " << match_jobs(l.spec).size() << " matches"
      << (o.shard ? " (shard " + to_string(*o.shard) + ")" : "") << ", " << o.jobs
      << " workers, spec " << l.spec.digest.substr(0, 12) << "\n";
  const Result<TournamentResult> r = run_tournament(l.spec, o);
  if (!r.ok()) return fail(err, r.error().what());
  if (!write_file(o.out_dir / "spec.json", spec_copy(l.written, l.base).dump(2) + "\n"))
    return fail(err, (o.out_dir / "spec.json").string() + ": cannot write");
  print_result(r.value(), o.out_dir, out);
  const std::string name = l.spec.name.empty() ? "tournament" : l.spec.name;
  if (!f.junit.empty()) {
    if (const auto why = write_junit(f.junit, "tournament " + name,
                                     match_cases("tournament." + name, journal_entries(o.out_dir))))
      return fail(err, "--junit: " + f.junit + ": " + *why);
  }
  const std::string command =
      "arena tournament" + (f.spec.empty() ? "" : " " + shell_word(f.spec)) +
      flag("--out", o.out_dir.string()) + flag("--shard", f.shard) +
      (f.logs != "none" ? flag("--logs", f.logs) : "") + flag("--log-compress", f.log_compress);
  if (!write_quality(o.out_dir, journal_entries(o.out_dir), r.value().standings, out))
    return fail(err, (o.out_dir / "quality.txt").string() + ": cannot write");
  const TournamentHtmlInput in = html_input("Tournament " + name, command, &l.spec, l.spec.digest,
                                            r.value().standings, o.out_dir);
  if (!write_report(o.out_dir, tournament_html(in), out))
    return fail(err, (o.out_dir / "report.html").string() + ": cannot write");
  return r.value().failed > 0 ? kMismatch : 0;
}

std::vector<std::string> split_commas(const std::string& text) {
  std::vector<std::string> out;
  for (std::size_t start = 0; start <= text.size();) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    if (comma > start) out.push_back(text.substr(start, comma - start));
    start = comma + 1;
  }
  return out;
}

// The match config of a batch command: --config and --half-s, and the JSON for replays.
Result<std::pair<MatchConfig, Json>> batch_match_config(const std::string& config_file,
                                                        std::optional<double> half_s) {
  Json as_written = Json::object();
  std::optional<std::filesystem::path> path;
  if (!config_file.empty()) {
    path = config_file;
    try {
      as_written = parse_json_file(config_file);
    } catch (const InputError& e) {
      return e;
    }
  }
  Result<MatchConfig> config = load_match_config(path);
  if (!config.ok()) return config.error();
  if (half_s) {
    config = with_half_duration(config.value(), *half_s);
    if (!config.ok()) return config.error();
  }
  as_written["half_s"] = config.value().world.referee.half_duration_s;
  return std::pair{config.value(), as_written};
}

namespace {

std::string seed_list_text(const std::vector<std::uint64_t>& seeds) {
  std::string s;
  for (std::uint64_t seed : seeds) {
    if (!s.empty()) s += ',';
    s += std::to_string(seed);
  }
  return s;
}

// The setup the flags name; the seeds only when `with_seeds`.
Result<RegretSetup> regret_setup(const RegretFlags& f, bool with_seeds) {
  RegretSetup setup;
  setup.team = f.team;
  for (const std::string& o : split_commas(f.opponents)) setup.opponents.emplace_back(o);
  for (const std::string& r : split_commas(f.rules)) {
    const std::optional<stp::plays::RuleKind> kind = stp::plays::rule_kind_from(r);
    if (!kind)
      return InputError("--rules: unknown rule '" + r + "' (expected none, cmdragons, exp3, rwm)");
    setup.rules.push_back(*kind);
  }
  if (with_seeds) {
    const Result<std::vector<std::uint64_t>> seeds = parse_seed_list(f.seeds);
    if (!seeds.ok()) return seeds.error();
    setup.seeds = seeds.value();
  }
  const auto config = batch_match_config(f.config, f.half_s);
  if (!config.ok()) return config.error();
  setup.match = config.value().first;
  setup.match_json = config.value().second;
  return setup;
}

std::string regret_command_line(const RegretFlags& f, const std::filesystem::path& out_dir) {
  return "arena regret" + flag("--team", f.team) + flag("--opponent", f.opponents) +
         flag("--seeds", f.seeds) + flag("--rules", f.rules) + half_flag(f.half_s) +
         flag("--config", f.config) + flag("--report", f.report) + flag("--out", out_dir.string());
}

// regret.json, the terminal report, the JUnit summary and report.html of a finished run (or of
// combined runs) in `out_dir`.
int write_regret_outputs(const RegretFlags& f, const TournamentSpec& spec,
                         const std::vector<Json>& entries, const std::filesystem::path& out_dir,
                         std::ostream& out, std::ostream& err) {
  const RegretReport report = regret_report(spec, entries);
  if (!write_file(out_dir / "regret.json", to_json(report).dump(2) + "\n"))
    return fail(err, (out_dir / "regret.json").string() + ": cannot write");
  out << "\n" << format_regret(report);
  out << "\nout       " << out_dir.string()
      << (f.report.empty() ? " (regret.json, results.jsonl, match.json)\n" : " (regret.json)\n");
  if (!f.junit.empty()) {
    if (const auto why = write_junit(f.junit, "regret", regret_cases(report, entries)))
      return fail(err, "--junit: " + f.junit + ": " + *why);
  }
  const TournamentHtmlInput in =
      html_input("Adaptation regret: " + f.team, regret_command_line(f, out_dir), &spec,
                 spec.digest, journal_standings(entries, spec.digest), out_dir);
  if (!write_report(out_dir, regret_html(in, report), out))
    return fail(err, (out_dir / "report.html").string() + ": cannot write");
  return 0;
}

std::optional<std::string> junit_problem(const std::string& junit) {
  if (junit.empty()) return std::nullopt;
  if (const auto why = replace_problem(junit)) return "--junit: " + junit + ": " + *why;
  return std::nullopt;
}

// --report: combine the finished runs in the named folders and report them as one.
int regret_report_command(const RegretFlags& f, std::ostream& out, std::ostream& err) {
  if (!f.seeds.empty())
    return fail(err, "--seeds: not with --report: the seeds are those the runs played");
  if (f.resume) return fail(err, "--resume: not with --report, which plays nothing");
  const Result<RegretSetup> setup = regret_setup(f, false);
  if (!setup.ok()) return fail(err, setup.error().what());
  std::vector<std::filesystem::path> dirs;
  for (const std::string& d : split_commas(f.report)) dirs.emplace_back(d);
  const Result<CombinedRegret> combined = combine_regret_journals(setup.value(), dirs);
  if (!combined.ok()) return fail(err, combined.error().what());
  const std::filesystem::path out_dir = f.out.empty()
                                            ? std::filesystem::path("runs") / "regret-report"
                                            : std::filesystem::path(f.out);
  if (const auto why = junit_problem(f.junit)) return fail(err, *why);
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) return fail(err, out_dir.string() + ": cannot create the output folder: " + ec.message());
  out << "regret    " << f.team << ": " << dirs.size() << " runs on seeds "
      << seed_list_text(combined.value().spec.seeds) << ", " << combined.value().entries.size()
      << " matches, reported as one run\n";
  return write_regret_outputs(f, combined.value().spec, combined.value().entries, out_dir, out,
                              err);
}

}  // namespace

int regret_command(const RegretFlags& f, std::ostream& out, std::ostream& err) {
  if (!f.report.empty()) return regret_report_command(f, out, err);
  if (f.seeds.empty()) return fail(err, "--seeds: required (7, 1-20 or 1,2,9), unless --report");
  const Result<RegretSetup> setup = regret_setup(f, true);
  if (!setup.ok()) return fail(err, setup.error().what());
  const Result<TournamentSpec> spec = regret_spec(setup.value());
  if (!spec.ok()) return fail(err, spec.error().what());
  TournamentOptions o;
  o.out_dir =
      f.out.empty() ? std::filesystem::path("runs") / "regret" : std::filesystem::path(f.out);
  if (const auto why = jobs_problem(f.jobs)) return fail(err, *why);
  if (const auto why = junit_problem(f.junit)) return fail(err, *why);
  o.jobs =
      f.jobs > 0 ? f.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  o.resume = f.resume;
  o.progress = &out;
  o.progress_is_terminal = f.terminal;
  out << "regret    " << f.team << ": "
      << spec.value().teams.size() - setup.value().opponents.size()
      << " teams (adaptive and one per fixed offensive play) against "
      << setup.value().opponents.size() << " opponents on " << setup.value().seeds.size()
      << " seeds: " << match_jobs(spec.value()).size() << " matches, " << o.jobs << " workers\n";
  const Result<TournamentResult> r = run_tournament(spec.value(), o);
  if (!r.ok()) return fail(err, r.error().what());
  if (const int code =
          write_regret_outputs(f, spec.value(), journal_entries(o.out_dir), o.out_dir, out, err))
    return code;
  return r.value().failed > 0 ? kMismatch : 0;
}

int ab_command(const AbFlags& f, std::ostream& out, std::ostream& err) {
  AbSetup setup;
  setup.a = f.a;
  setup.b = f.b;
  for (std::size_t start = 0; start <= f.opponents.size();) {
    const std::size_t comma = std::min(f.opponents.find(',', start), f.opponents.size());
    if (comma > start) setup.opponents.emplace_back(f.opponents.substr(start, comma - start));
    start = comma + 1;
  }
  const Result<std::vector<std::uint64_t>> seeds = parse_seed_list(f.seeds);
  if (!seeds.ok()) return fail(err, seeds.error().what());
  setup.seeds = seeds.value();
  std::optional<std::filesystem::path> config_path;
  if (!f.config.empty()) {
    config_path = f.config;
    try {
      setup.match_json = parse_json_file(f.config);
    } catch (const InputError& e) {
      return fail(err, e.what());
    }
  }
  Result<MatchConfig> config = load_match_config(config_path);
  if (!config.ok()) return fail(err, config.error().what());
  if (f.half_s) {
    config = with_half_duration(config.value(), *f.half_s);
    if (!config.ok()) return fail(err, config.error().what());
  }
  setup.match = config.value();
  setup.match_json["half_s"] = setup.match.world.referee.half_duration_s;
  const Result<TournamentSpec> spec = ab_spec(setup);
  if (!spec.ok()) return fail(err, spec.error().what());

  TournamentOptions o;
  o.out_dir = f.out.empty() ? std::filesystem::path("runs") / "ab" : std::filesystem::path(f.out);
  if (const auto why = jobs_problem(f.jobs)) return fail(err, *why);
  if (!f.junit.empty()) {
    if (const auto why = replace_problem(f.junit))
      return fail(err, "--junit: " + f.junit + ": " + *why);
  }
  o.jobs =
      f.jobs > 0 ? f.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const std::optional<KeepLogs> logs = keep_logs_from(f.logs);
  if (!logs) return fail(err, "--logs: expected none, all or failures, got '" + f.logs + "'");
  o.logs = *logs;
  const std::optional<LogCompression> compression = kept_log_compression(f.log_compress, *logs);
  if (!compression)
    return fail(err, "--log-compress: expected none or zstd, got '" + f.log_compress + "'");
  o.log_compression = *compression;
  o.resume = f.resume;
  o.progress = &out;
  o.progress_is_terminal = f.terminal;
  out << "ab        A " << f.a << " and B " << f.b << " against " << setup.opponents.size()
      << " opponents on " << setup.seeds.size()
      << " seeds, both colours: " << match_jobs(spec.value()).size() << " matches, " << o.jobs
      << " workers\n";
  const Result<TournamentResult> r = run_tournament(spec.value(), o);
  if (!r.ok()) return fail(err, r.error().what());

  const std::vector<Json> entries = journal_entries(o.out_dir);
  const AbReport report = ab_report(spec.value(), entries);
  if (!write_file(o.out_dir / "ab.json", to_json(report).dump(2) + "\n"))
    return fail(err, (o.out_dir / "ab.json").string() + ": cannot write");
  out << "\n" << format_ab(report);
  out << "\nreplay    " << r.value().example_replay << "\n";
  out << "out       " << o.out_dir.string()
      << " (ab.json, results.jsonl, standings.json, match.json)\n";
  if (!f.junit.empty()) {
    std::vector<JunitCase> cases;
    for (const AbComparison* c : [&] {
           std::vector<const AbComparison*> all;
           for (const AbComparison& x : report.opponents) all.push_back(&x);
           all.push_back(&report.overall);
           return all;
         }()) {
      JunitCase jc;
      jc.classname = "ab";
      jc.name = "B vs A against " + c->opponent;
      jc.output = c->verdict_text;
      if (f.gate && c != &report.overall && c->verdict == Verdict::kABetter)
        jc.failure =
            "B is significantly worse than A after Holm's correction over the "
            "opponents: " +
            c->verdict_text;
      cases.push_back(std::move(jc));
    }
    std::vector<JunitCase> matches = match_cases("ab.matches", entries);
    cases.insert(cases.end(), matches.begin(), matches.end());
    if (const auto why = write_junit(f.junit, "ab", cases))
      return fail(err, "--junit: " + f.junit + ": " + *why);
  }
  const std::string command =
      "arena ab" + flag("--a", f.a) + flag("--b", f.b) + flag("--opponents", f.opponents) +
      flag("--seeds", f.seeds) + half_flag(f.half_s) + flag("--config", f.config) +
      (f.logs != "none" ? flag("--logs", f.logs) : "") + flag("--log-compress", f.log_compress) +
      (f.gate ? " --gate" : "") + flag("--out", o.out_dir.string());
  TournamentHtmlInput in =
      html_input("A/B comparison: B " + f.b + " against A " + f.a, command, &spec.value(),
                 spec.value().digest, r.value().standings, o.out_dir);
  const std::string html = ab_html(in, report, f.gate);
  int code = 0;
  if (r.value().failed > 0) {
    code = kMismatch;
  } else if (f.gate && report.gate_fails) {
    out << "gate      FAILED: B is significantly worse than A against an opponent (after Holm's "
           "correction over the opponents)\n";
    code = kGateFailed;
  } else if (f.gate) {
    out << "gate      passed (no opponent's verdict after Holm's correction is A better)\n";
  }
  if (!write_report(o.out_dir, html, out))
    return fail(err, (o.out_dir / "report.html").string() + ": cannot write");
  return code;
}

int merge_command(const std::vector<std::string>& dirs, const std::string& out_dir,
                  const std::string& junit, std::ostream& out, std::ostream& err, bool partial) {
  if (dirs.empty()) return fail(err, "merge: name the shard folders to merge");
  std::vector<std::filesystem::path> journals;
  for (const std::string& d : dirs) journals.push_back(journal_path(d));
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) return fail(err, out_dir + ": cannot create the output folder: " + ec.message());
  if (!junit.empty()) {
    if (const auto why = replace_problem(junit))
      return fail(err, "--junit: " + junit + ": " + *why);
  }
  const std::filesystem::path merged_path = journal_path(out_dir);
  if (std::filesystem::exists(merged_path))
    return fail(err, merged_path.string() + " already exists; merge into a new folder");
  const Result<Journal> merged = merge_journals(journals, merged_path, partial);
  if (!merged.ok()) return fail(err, merged.error().what());
  for (const char* name : {"match.json", "spec.json"}) {
    std::filesystem::copy_file(std::filesystem::path(dirs.front()) / name,
                               std::filesystem::path(out_dir) / name,
                               std::filesystem::copy_options::overwrite_existing, ec);
    if (ec)
      return fail(err, (std::filesystem::path(dirs.front()) / name).string() + ": " + ec.message());
  }
  std::vector<Json> entries;
  for (const JournalEntry& e : merged.value().entries) entries.push_back(e.value);
  const Standings standings = journal_standings(entries, merged.value().header.spec_digest);
  if (!write_file(std::filesystem::path(out_dir) / "standings.json",
                  to_json(standings).dump(2) + "\n"))
    return fail(err, out_dir + "/standings.json: cannot write");
  out << format_table(standings);
  out << "\nmerged    " << dirs.size() << " journals, " << entries.size() << " matches\n";
  out << "out       " << out_dir << " (results.jsonl, standings.json, match.json, spec.json)\n";
  if (!write_quality(out_dir, entries, standings, out))
    return fail(err, out_dir + "/quality.txt: cannot write");
  // The replay commands need the spec; a spec whose team files changed since cannot be loaded,
  // and the page then goes without them.
  const Result<TournamentSpec> spec =
      load_tournament_spec(std::filesystem::path(out_dir) / "spec.json");
  std::string command = "arena merge";
  for (const std::string& d : dirs) command += " " + shell_word(d);
  command += flag("--out", out_dir);
  const std::string name =
      spec.ok() && !spec.value().name.empty() ? spec.value().name : "tournament";
  const TournamentHtmlInput in =
      html_input("Tournament " + name + " (merged)", command, spec.ok() ? &spec.value() : nullptr,
                 merged.value().header.spec_digest, standings, out_dir);
  if (!junit.empty()) {
    if (const auto why = write_junit(junit, "merge " + name,
                                     match_cases("merge." + name, journal_entries(out_dir))))
      return fail(err, "--junit: " + junit + ": " + *why);
  }
  if (!write_report(out_dir, tournament_html(in), out))
    return fail(err, out_dir + "/report.html: cannot write");
  return 0;
}

int verify_command(const std::string& dir, int sample, const std::string& junit, std::ostream& out,
                   std::ostream& err) {
  if (const auto why = bounds::check("--sample", sample, bounds::count(1, bounds::kMaxSeeds)))
    return fail(err, *why);
  if (!junit.empty()) {
    if (const auto why = replace_problem(junit))
      return fail(err, "--junit: " + junit + ": " + *why);
  }
  const Result<Journal> journal = read_journal(journal_path(dir));
  if (!journal.ok()) return fail(err, journal.error().what());
  const std::filesystem::path spec_path = std::filesystem::path(dir) / "spec.json";
  const Result<TournamentSpec> spec = load_tournament_spec(spec_path);
  if (!spec.ok()) return fail(err, spec.error().what());
  if (spec.value().digest != journal.value().header.spec_digest) {
    return fail(err, spec_path.string() + ": its digest " + spec.value().digest.substr(0, 12) +
                         " is not the journal's " +
                         journal.value().header.spec_digest.substr(0, 12) +
                         " (a team config or play file changed since the tournament ran)");
  }
  const std::vector<JournalEntry>& entries = journal.value().entries;
  if (entries.empty()) return fail(err, journal_path(dir).string() + ": no matches to verify");
  const std::vector<MatchJob> jobs = match_jobs(spec.value());
  const std::size_t n = std::min<std::size_t>(static_cast<std::size_t>(sample), entries.size());
  int mismatches = 0;
  std::vector<JunitCase> cases;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t pick = n == 1 ? 0 : i * (entries.size() - 1) / (n - 1);
    const JournalEntry& e = entries[pick];
    if (e.index < 0 || e.index >= static_cast<std::int64_t>(jobs.size()) ||
        jobs[static_cast<std::size_t>(e.index)].key != e.key) {
      return fail(err, journal_path(dir).string() + ":" + std::to_string(e.line) + ": match " +
                           e.key + " is not match " + std::to_string(e.index) + " of the spec");
    }
    const MatchJob& job = jobs[static_cast<std::size_t>(e.index)];
    MatchSetup setup;
    setup.yellow = spec.value().teams[job.yellow].as_yellow;
    setup.blue = spec.value().teams[job.blue].as_blue;
    setup.config = spec.value().match;
    NullLogSink sink;
    const MatchSummary s = run_scenario(match_scenario(setup, job.seed), job.seed, sink);
    const std::string want = e.value.value("log_digest", "");
    // The whole line is checked, not only its digest: an edited score or seed must not pass.
    const std::optional<std::string> differs =
        first_difference(e.value, match_entry(spec.value(), job, s));
    const bool same = !differs;
    if (!same) ++mismatches;
    JunitCase c;
    c.classname = "verify";
    c.name = e.key;
    c.time_s = s.wall_time_s;
    const std::string why = differs ? "key '" + *differs + "' differs from the replay" : "";
    if (same) {
      c.output = "log digest " + s.log_digest;
    } else {
      c.failure = why + " (log digest " + s.log_digest + ", the journal's " + want + ")";
    }
    cases.push_back(std::move(c));
    out << (same ? "ok        " : "MISMATCH  ") << e.key << "  " << s.log_digest.substr(0, 16)
        << (same ? "" : " (journal line " + std::to_string(e.line) + ": " + why + ")") << "\n";
  }
  out << "verified  " << n << " of " << entries.size() << " matches, " << mismatches
      << " mismatches\n";
  if (!junit.empty()) {
    if (const auto why = write_junit(junit, "verify " + dir, cases))
      return fail(err, "--junit: " + junit + ": " + *why);
  }
  return mismatches == 0 ? 0 : kMismatch;
}

}  // namespace arena
