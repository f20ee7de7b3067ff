// The tournament runner (tournament.h).
#include "arena/batch/tournament.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <fstream>
#include <mutex>
#include <thread>

#include <ompl/util/Console.h>

#include "arena/batch/journal.h"
#include "arena/batch/match_record.h"
#include "arena/io/replace_file.h"
#include "arena/io/shell_word.h"
#include "arena/log/log_sink.h"
#include "arena/run/match.h"
#include "arena/run/match_summary.h"
#include "arena/run/profile.h"

namespace arena {

namespace {

// Writes `text` to `path` through a temporary file and a rename, so a reader never sees half.
bool write_atomically(const std::filesystem::path& path, const std::string& text) {
  if (replace_problem(path)) return false;
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) return false;
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  return !ec;
}

// The match config as `arena match --config` reads it: the spec's "match" object without
// half_s (which is --half-s).
Json replay_config(const TournamentSpec& spec) {
  Json j = spec.match_json.is_object() ? spec.match_json : Json::object();
  j.erase("half_s");
  return j;
}

std::filesystem::path log_path(const std::filesystem::path& out_dir, const MatchJob& job,
                               const TournamentSpec& spec) {
  return match_log_path(out_dir, job.index, spec.teams[job.yellow].name, spec.teams[job.blue].name,
                        job.seed);
}

// A match the harness flags for --logs failures: it failed, or a team could not calibrate.
bool is_failure(const MatchSummary& s) {
  return std::any_of(s.perception.begin(), s.perception.end(), [](const PerceptionReport& r) {
    return r.calibration.status != "ok" && r.calibration.status != "not_run";
  });
}

struct Finished {
  Json entry;
  double wall_s = 0.0;
};

Finished play_one(const TournamentSpec& spec, const MatchJob& job, const TournamentOptions& o) {
  Finished f;
  Stopwatch watch;
  MatchSetup setup;
  setup.yellow = spec.teams[job.yellow].as_yellow;
  setup.blue = spec.teams[job.blue].as_blue;
  setup.config = spec.match;
  try {
    const Scenario scenario = match_scenario(setup, job.seed);
    MatchSummary summary;
    if (o.logs == KeepLogs::kNone) {
      NullLogSink sink;
      summary = run_scenario(scenario, job.seed, sink);
    } else {
      const std::filesystem::path path =
          log_file_path(log_path(o.out_dir, job, spec), o.log_compression);
      FileLogSink sink(path, o.log_compression);
      summary = run_scenario(scenario, job.seed, sink);
      const bool written = sink.close();
      if (!written) throw std::runtime_error(path.string() + ": write failed");
      std::error_code ec;
      if (o.logs == KeepLogs::kFailures && !is_failure(summary)) std::filesystem::remove(path, ec);
    }
    f.entry = match_entry(spec, job, summary);
  } catch (const std::exception& e) {
    f.entry = failed_match_entry(spec, job, e.what());
  }
  f.wall_s = watch.lap_s();
  return f;
}

std::string duration_text(double s) {
  char buffer[32];
  const long total = static_cast<long>(s + 0.5);
  if (total >= 3600) {
    std::snprintf(buffer, sizeof buffer, "%ldh%02ldm", total / 3600, total / 60 % 60);
  } else {
    std::snprintf(buffer, sizeof buffer, "%ldm%02lds", total / 60, total % 60);
  }
  return buffer;
}

// Progress: matches done, rate, time left; a bar redrawn in place on a terminal.
class Progress {
 public:
  Progress(const TournamentOptions& o, int total, int skipped)
      : out_(o.progress),
        terminal_(o.progress_is_terminal),
        total_(total),
        done_(skipped),
        skipped_(skipped) {}

  void match_done(const Json& entry) {
    ++done_;
    if (out_ == nullptr) return;
    const double elapsed = clock_.seconds();
    const int played = done_ - skipped_;
    const double rate = elapsed > 0 ? played / elapsed : 0.0;  // matches per second
    const double left = rate > 0 ? (total_ - done_) / rate : 0.0;
    char head[96];
    std::snprintf(head, sizeof head, "%d/%d, %.1f matches/min, %s left", done_, total_, rate * 60,
                  duration_text(left).c_str());
    if (terminal_) {
      constexpr int kWidth = 30;
      const int filled = total_ > 0 ? done_ * kWidth / total_ : kWidth;
      *out_ << "\r[" << std::string(static_cast<std::size_t>(filled), '#')
            << std::string(static_cast<std::size_t>(kWidth - filled), '.') << "] " << head << "   "
            << std::flush;
      if (done_ == total_) *out_ << "\n";
    } else {
      *out_ << "match " << head << ": " << describe(entry) << "\n" << std::flush;
    }
  }

 private:
  static std::string describe(const Json& e) {
    const std::string seed = " (seed " + std::to_string(e.at("seed").get<std::uint64_t>()) + ")";
    if (e.contains("error"))
      return e.at("key").get<std::string>() + " failed: " + e.at("error").get<std::string>();
    return e.at("yellow").get<std::string>() + " " +
           std::to_string(e.at("score").at("yellow").get<int>()) + ":" +
           std::to_string(e.at("score").at("blue").get<int>()) + " " +
           e.at("blue").get<std::string>() + seed;
  }
  struct Clock {
    Stopwatch watch;
    double total = 0.0;
    double seconds() { return total += watch.lap_s(); }
  };

  std::ostream* out_;
  bool terminal_;
  int total_;
  int done_;
  int skipped_;
  Clock clock_;
};

// The worker pool: threads take the next job, play it and hand its entry to the caller's
// thread, which appends in index order.
class Pool {
 public:
  Pool(const TournamentSpec& spec, const std::vector<MatchJob>& todo, const TournamentOptions& o)
      : spec_(spec), todo_(todo), options_(o) {
    const int n = std::max(1, std::min<int>(o.jobs, static_cast<int>(todo.size())));
    for (int i = 0; i < n; ++i) threads_.emplace_back([this] { work(); });
  }
  ~Pool() {
    stop_ = true;
    for (std::thread& t : threads_) t.join();
  }
  // The next finished match, waiting for one.
  Finished next() {
    std::unique_lock lock(mutex_);
    ready_.wait(lock, [this] { return !finished_.empty(); });
    Finished f = std::move(finished_.front());
    finished_.pop_front();
    return f;
  }

 private:
  void work() {
    while (!stop_) {
      const std::size_t i = next_++;
      if (i >= todo_.size()) return;
      Finished f = play_one(spec_, todo_[i], options_);
      {
        std::lock_guard lock(mutex_);
        finished_.push_back(std::move(f));
      }
      ready_.notify_one();
    }
  }

  const TournamentSpec& spec_;
  const std::vector<MatchJob>& todo_;
  const TournamentOptions& options_;
  std::atomic<std::size_t> next_{0};
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<Finished> finished_;
  std::vector<std::thread> threads_;
};

JournalHeader journal_header(const TournamentSpec& spec, const std::optional<Shard>& shard,
                             std::size_t matches) {
  JournalHeader h;
  h.spec_digest = spec.digest;
  h.fields["name"] = spec.name;
  h.fields["matches"] = matches;
  if (shard) h.fields["shard"] = to_string(*shard);
  return h;
}

std::optional<InputError> prepare_dir(const TournamentSpec& spec, const TournamentOptions& o) {
  std::error_code ec;
  std::filesystem::create_directories(o.out_dir, ec);
  if (!ec && o.logs != KeepLogs::kNone) std::filesystem::create_directories(o.out_dir / "logs", ec);
  if (ec)
    return InputError(o.out_dir.string() + ": cannot create the output folder: " + ec.message());
  if (!o.resume && std::filesystem::exists(journal_path(o.out_dir))) {
    return InputError(journal_path(o.out_dir).string() +
                      " already exists: pass --resume to continue that tournament, or choose "
                      "another --out");
  }
  if (!write_atomically(o.out_dir / "match.json", replay_config(spec).dump(2) + "\n"))
    return InputError((o.out_dir / "match.json").string() + ": cannot write");
  return std::nullopt;
}

}  // namespace

std::string replay_command(const TournamentSpec& spec, const Json& entry,
                           const std::filesystem::path& dir) {
  auto path_of = [&](const Json& name) {
    for (const SpecTeam& t : spec.teams)
      if (t.name == name.get<std::string>()) return shell_word(t.path.string());
    return shell_word(name.get<std::string>());
  };
  return "arena match --yellow " + path_of(entry.at("yellow")) + " --blue " +
         path_of(entry.at("blue")) + " --config " + shell_word((dir / "match.json").string()) +
         " --half-s " + format_number(spec.match.world.referee.half_duration_s) + " --seed " +
         std::to_string(entry.at("seed").get<std::uint64_t>());
}

std::filesystem::path match_log_path(const std::filesystem::path& out_dir, std::int64_t index,
                                     const std::string& yellow, const std::string& blue,
                                     std::uint64_t seed) {
  return out_dir / "logs" /
         (std::to_string(index) + "-" + yellow + "-vs-" + blue + "-seed" + std::to_string(seed) +
          ".jsonl");
}

std::optional<KeepLogs> keep_logs_from(std::string_view name) {
  if (name == "none") return KeepLogs::kNone;
  if (name == "all") return KeepLogs::kAll;
  if (name == "failures") return KeepLogs::kFailures;
  return std::nullopt;
}

Standings journal_standings(const std::vector<Json>& entries, const std::string& spec_digest) {
  std::vector<MatchOutcome> outcomes;
  for (const Json& e : entries)
    if (std::optional<MatchOutcome> o = outcome_of(e)) outcomes.push_back(*o);
  sim::wire::RandomStream rng(0, "standings/" + spec_digest);
  return compute_standings(outcomes, rng);
}

Result<TournamentResult> run_tournament(const TournamentSpec& spec, const TournamentOptions& o) {
  Stopwatch watch;
  if (std::optional<InputError> e = prepare_dir(spec, o)) return *e;
  const std::vector<MatchJob> all = match_jobs(spec);
  const std::vector<MatchJob> slice = o.shard ? shard_jobs(all, *o.shard) : all;
  Result<JournalWriter> opened =
      JournalWriter::open(journal_path(o.out_dir), journal_header(spec, o.shard, all.size()));
  if (!opened.ok()) return opened.error();
  JournalWriter writer = std::move(opened.value());

  std::vector<MatchJob> todo;
  for (const MatchJob& j : slice)
    if (!writer.contains(j.key)) todo.push_back(j);
  TournamentResult result;
  result.journal = writer.path();
  result.matches = static_cast<int>(slice.size());
  result.skipped = result.matches - static_cast<int>(todo.size());

  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);  // once, before any worker plans
  std::vector<std::int64_t> expected;
  for (const MatchJob& j : todo) expected.push_back(j.index);
  OrderedAppender appender(writer, expected);
  Progress progress(o, result.matches, result.skipped);
  {
    Pool pool(spec, todo, o);
    for (std::size_t k = 0; k < todo.size(); ++k) {
      Finished f = pool.next();
      progress.match_done(f.entry);
      const Result<std::size_t> appended = appender.offer(std::move(f.entry));
      if (!appended.ok()) return appended.error();  // the pool stops and joins on the way out
      ++result.played;
    }
  }

  Result<Journal> journal = read_journal(writer.path());
  if (!journal.ok()) return journal.error();
  std::vector<Json> entries;
  for (const JournalEntry& e : journal.value().entries) {
    const bool known = e.index >= 0 && e.index < static_cast<std::int64_t>(all.size());
    const MatchJob* job = known ? &all[static_cast<std::size_t>(e.index)] : nullptr;
    if (const auto key = job ? identity_mismatch(spec, *job, e.value) : std::string("index")) {
      return InputError(writer.path().string() + ":" + std::to_string(e.line) + ": key '" + *key +
                        "' is not that of match " + std::to_string(e.index) +
                        " of the spec (the line was edited; arena verify replays lines)");
    }
    if (e.value.contains("error")) ++result.failed;
    entries.push_back(e.value);
  }
  if (!journal.value().entries.empty())
    result.example_replay = replay_command(spec, journal.value().entries.front().value, o.out_dir);
  result.standings = journal_standings(entries, spec.digest);
  if (!write_atomically(o.out_dir / "standings.json", to_json(result.standings).dump(2) + "\n"))
    return InputError((o.out_dir / "standings.json").string() + ": cannot write");
  result.wall_s = watch.lap_s();
  return result;
}

Result<TournamentSpec> default_tournament(const std::filesystem::path& root) {
  // One-minute halves and four seeds (24 matches): about 70 s on two cores, enough to
  // see the opponent styles apart and to exercise every part of the harness.
  constexpr std::string_view kSpec = R"({
    "name": "default",
    "teams": ["playbooks/teams/cmdragons.json", "playbooks/teams/wall.json",
              "playbooks/teams/man_to_man.json", "playbooks/teams/press.json"],
    "pairings": [["cmdragons", "wall"], ["cmdragons", "man_to_man"], ["cmdragons", "press"]],
    "seeds": {"from": 1, "to": 4},
    "match": {"half_s": 60, "referee": {"half_time_break_s": 2}}
  })";
  return parse_tournament_spec(kSpec, "<built-in default tournament>", root);
}

}  // namespace arena
