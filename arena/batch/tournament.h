// Batch tournaments: every match of a spec (tournament_spec.h) played in
// parallel worker threads, each match independent and deterministic, its journal line appended
// in index order (journal.h, OrderedAppender) so that the journal's bytes do not depend on
// --jobs or on scheduling; resumable after a kill; one deterministic slice per --shard.
//
// DIR holds:
//   results.jsonl    the journal: a header with the spec digest (and the shard), one line per match
//   match.json       the match config the matches were played with, for `arena match --config`
//   standings.json   the standings of the matches in the journal (standings.h)
//   logs/            per-match logs, as --logs says (none by default, so big runs do not fill
//   disks)
// Without --resume an existing journal is an error (nothing is overwritten); with it, the matches
// already in the journal are skipped and the rest are played, so a run killed at any moment and
// resumed ends with exactly the journal of an uninterrupted run.
//
// Threads, not processes: a match shares nothing mutable with another (no globals in sim/ or
// stp/; OMPL's console level is the one process-wide setting, set before the workers start).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "arena/batch/standings.h"
#include "arena/batch/tournament_spec.h"
#include "arena/io/json_reader.h"
#include "arena/log/log_compression.h"

namespace arena {

enum class KeepLogs { kNone, kAll, kFailures };
std::optional<KeepLogs> keep_logs_from(std::string_view name);

struct TournamentOptions {
  std::filesystem::path out_dir;
  int jobs = 1;
  std::optional<Shard> shard;
  bool resume = false;
  KeepLogs logs = KeepLogs::kNone;
  LogCompression log_compression = LogCompression::kNone;  // of the kept logs
  // Where progress goes (nothing when null); a terminal gets a redrawn bar, anything else lines.
  std::ostream* progress = nullptr;
  bool progress_is_terminal = false;
  // The spec file as the user named it, for the replay commands (empty: the built-in default).
  std::string spec_source;
};

struct TournamentResult {
  std::filesystem::path journal;
  int matches = 0;  // in this run's slice
  int played = 0;   // by this run
  int skipped = 0;  // already in the journal (--resume)
  int failed = 0;   // matches recorded with an error, in the journal
  Standings standings;
  double wall_s = 0.0;
  std::string example_replay;  // the replay command of the journal's first match
};

// Where a kept match log goes: DIR/logs/<index>-<yellow>-vs-<blue>-seed<seed>.jsonl (the
// journal line's index, team names and seed).
std::filesystem::path match_log_path(const std::filesystem::path& out_dir, std::int64_t index,
                                     const std::string& yellow, const std::string& blue,
                                     std::uint64_t seed);

// The `arena match` command that plays journal line `entry` of a tournament in `dir` again, with
// the same log (DIR/match.json is the match config the tournament wrote).
std::string replay_command(const TournamentSpec& spec, const Json& entry,
                           const std::filesystem::path& dir);

Result<TournamentResult> run_tournament(const TournamentSpec& spec,
                                        const TournamentOptions& options);

// The standings of a journal's matches (failed ones left out), with the spec digest as the
// bootstrap's stream name so the intervals are reproducible from the journal alone.
Standings journal_standings(const std::vector<Json>& entries, const std::string& spec_digest);

// The built-in default tournament (`arena tournament` with no spec): the shipped CMDragons team
// against the three opponent styles, a few seeds, short halves. Team paths are relative to
// `root`, the folder holding playbooks/.
Result<TournamentSpec> default_tournament(const std::filesystem::path& root);

}  // namespace arena
