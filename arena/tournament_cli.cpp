// The batch commands (tournament_cli.h).
#include "arena/tournament_cli.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <thread>

#include "arena/journal.h"
#include "arena/log.h"
#include "arena/match.h"
#include "arena/tournament.h"

namespace arena {

namespace {

constexpr int kBadInput = 2;
constexpr int kMismatch = 1;

int fail(std::ostream& err, const std::string& message) {
  err << "arena: error: " << message << "\n";
  return kBadInput;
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

bool write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream o(path, std::ios::binary | std::ios::trunc);
  o << text;
  o.close();
  return static_cast<bool>(o);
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
  if (f.jobs < 0) return fail(err, "--jobs: expected a positive number of workers");
  if (!f.shard.empty()) {
    Result<Shard> shard = parse_shard(f.shard);
    if (!shard.ok()) return fail(err, shard.error().what());
    o.shard = shard.value();
  }
  const std::optional<KeepLogs> logs = keep_logs_from(f.logs);
  if (!logs) return fail(err, "--logs: expected none, all or failures, got '" + f.logs + "'");
  o.logs = *logs;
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
  return r.value().failed > 0 ? kMismatch : 0;
}

int merge_command(const std::vector<std::string>& dirs, const std::string& out_dir,
                  std::ostream& out, std::ostream& err) {
  if (dirs.empty()) return fail(err, "merge: name the shard folders to merge");
  std::vector<std::filesystem::path> journals;
  for (const std::string& d : dirs) journals.push_back(journal_path(d));
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) return fail(err, out_dir + ": cannot create the output folder: " + ec.message());
  const std::filesystem::path merged_path = journal_path(out_dir);
  if (std::filesystem::exists(merged_path))
    return fail(err, merged_path.string() + " already exists; merge into a new folder");
  const Result<Journal> merged = merge_journals(journals, merged_path);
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
  return 0;
}

int verify_command(const std::string& dir, int sample, std::ostream& out, std::ostream& err) {
  if (sample < 1) return fail(err, "--sample: expected at least 1");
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
    const bool same = s.log_digest == want;
    if (!same) ++mismatches;
    out << (same ? "ok        " : "MISMATCH  ") << e.key << "  " << s.log_digest.substr(0, 16)
        << (same ? "" : " (journal: " + want.substr(0, 16) + ")") << "\n";
  }
  out << "verified  " << n << " of " << entries.size() << " matches, " << mismatches
      << " mismatches\n";
  return mismatches == 0 ? 0 : kMismatch;
}

}  // namespace arena
