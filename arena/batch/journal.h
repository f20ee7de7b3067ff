// The tournament journal (DESIGN.md section 6): DIR/results.jsonl, an
// append-only JSON Lines file that a killed tournament resumes from and that shards merge into.
//
//   line 1   {"format":"stp-arena-journal","version":1,"spec_digest":"<hex>", caller's fields}
//   line 2.. one finished match per line: a JSON object built by the caller with at least an
//            integer "index" (the match's position in the tournament's deterministic match list)
//            and a string "key" (unique per match, e.g. "cmdragons|wall|yellow|seed=7")
//
// Crash safety: every line goes out as one write(2) of the whole line and its '\n' on an
// O_APPEND descriptor, then fdatasync. A process killed mid-write can leave only a torn last
// line (no '\n', or not valid JSON at the very end); readers ignore it and report it, and a
// writer reopening the journal cuts it off before appending. A new journal is written under a
// temporary name and linked into place, so a journal never exists without its header. A
// writer holds an flock on the file, so two runs never append to one journal at once.
//
// Canonical bytes: entries are dumped with their object keys sorted at every depth (nlohmann's
// std::map-ordered json), so a line's bytes depend only on its values. The header keeps
// format, version and spec_digest first (so that `head -1` says what the file is) and the
// caller's fields after them, sorted the same way. This is what makes merged shards and
// `--jobs 2` byte-identical to a single `--jobs 1` run (DESIGN.md section 4).
//
// Errors are InputErrors naming the file (and the line, 1-based, the header being line 1),
// returned as Results at this boundary; only canonical_dump() throws (an InputError).
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "arena/io/json_reader.h"

namespace arena {

inline constexpr std::string_view kJournalFormat = "stp-arena-journal";
inline constexpr int kJournalVersion = 1;
inline constexpr std::string_view kJournalFileName = "results.jsonl";

// DIR/results.jsonl.
std::filesystem::path journal_path(const std::filesystem::path& dir);

// `value` dumped on one line with the keys of every object sorted (byte order). Throws
// InputError when a string is not valid UTF-8 (nlohmann cannot dump it).
std::string canonical_dump(const Json& value);

// What the header line says besides its format and version.
struct JournalHeader {
  std::string spec_digest;  // digest of the tournament spec; resuming requires the same one
  // The caller's further fields (an object); a shard's journal carries {"shard": "K/N"}.
  // "format", "version" and "spec_digest" are reserved.
  Json fields = Json::object();
};

// One finished match, as read back.
struct JournalEntry {
  int line = 0;  // 1-based line of the file (the header is line 1)
  std::int64_t index = 0;
  std::string key;
  Json value;  // the whole line, "index" and "key" included
};

struct Journal {
  JournalHeader header;
  std::vector<JournalEntry> entries;  // in file order
  // The end of the last complete line; the file's bytes after it (torn_bytes of them) are a
  // torn last line that is ignored.
  std::uint64_t complete_bytes = 0;
  std::uint64_t torn_bytes = 0;
  bool torn() const { return torn_bytes > 0; }
};

// Parses a journal's text (`file` names it in messages). A torn last line is ignored and
// counted; a malformed line anywhere else, a second entry with the same key or the same
// index, or a header that is not a version 1 journal's is an InputError naming the line.
Result<Journal> parse_journal(std::string_view text, std::string_view file);
// The same for a file.
Result<Journal> read_journal(const std::filesystem::path& path);

// The lines of DIR's journal as JSON values, in file order; none when it cannot be read. For
// the commands that report a journal they have just written.
std::vector<Json> journal_entries(const std::filesystem::path& dir);

// Appends to one journal; see the top of this file. Move-only; closing releases the lock.
class JournalWriter {
 public:
  // Creates the journal with `header`, or opens an existing one for resume: its spec_digest
  // (and its "shard" field, if either header has one) must equal `header`'s, a torn tail is
  // truncated away, and keys() lists the matches already recorded so the caller can skip them.
  // The folder must exist.
  static Result<JournalWriter> open(const std::filesystem::path& path, const JournalHeader& header);

  JournalWriter(JournalWriter&& other) noexcept;
  JournalWriter& operator=(JournalWriter&& other) noexcept;
  JournalWriter(const JournalWriter&) = delete;
  JournalWriter& operator=(const JournalWriter&) = delete;
  ~JournalWriter();

  // Appends one entry (an object with an integer "index" >= 0 and a non-empty string "key",
  // neither already in the journal) canonically dumped, and syncs it to disk. Returns the
  // 1-based line it went to. On an I/O error the file is cut back to its previous end; if even
  // that fails, the writer refuses every later append.
  Result<int> append(const Json& entry);

  const std::filesystem::path& path() const { return path_; }
  // The header of the file (on resume, the one found in it).
  const JournalHeader& header() const { return header_; }
  // Keys and indices recorded so far, those found on opening included.
  const std::set<std::string, std::less<>>& keys() const { return keys_; }
  const std::set<std::int64_t>& indices() const { return indices_; }
  bool contains(std::string_view key) const { return keys_.find(key) != keys_.end(); }
  // Bytes of a torn last line that open() cut off (0 when there was none).
  std::uint64_t truncated_bytes() const { return truncated_bytes_; }

 private:
  JournalWriter() = default;
  void close_fd();

  std::filesystem::path path_;
  int fd_ = -1;
  bool broken_ = false;     // a failed append could not be rolled back
  std::uint64_t size_ = 0;  // bytes in the file: the end of its last complete line
  int lines_ = 0;           // lines in the file, the header included
  JournalHeader header_;
  std::set<std::string, std::less<>> keys_;
  std::set<std::int64_t> indices_;
  std::uint64_t truncated_bytes_ = 0;
};

// Merges shard journals into `output`: every header must have the first one's spec_digest and
// the same fields apart from "shard", no key and no index may be in two inputs (each is an
// InputError naming the files), and the output holds the common header without "shard" and
// every entry ordered by index, canonically dumped. Torn tails of the inputs are ignored.
// The output is written under a temporary name and renamed into place, so a refused or failed
// merge leaves no output file. Returns the merged journal as it was written.
// Unless `partial`, the inputs must be shards 1/N to N/N of one run, each once (or one unsharded
// journal).
Result<Journal> merge_journals(std::span<const std::filesystem::path> inputs,
                               const std::filesystem::path& output, bool partial = false);

// Appends entries to a journal in increasing index order whatever order they arrive in: runs
// that finish matches in parallel offer each entry when its match is done, and the journal's
// bytes are those of playing the matches one after another (`--jobs 2` equals `--jobs 1`).
// Entries whose turn has not come are held in memory. Not thread-safe: offer from one thread.
class OrderedAppender {
 public:
  // `expected`: the indices of the matches this run plays (any order; duplicates ignored).
  // `writer` must outlive the appender.
  OrderedAppender(JournalWriter& writer, std::vector<std::int64_t> expected);

  // Takes the entry of a finished match (its "index" must be expected and not offered before)
  // and appends it and every held entry whose turn follows. Returns how many lines were
  // appended by this call. After an append error the entry that failed is still held.
  Result<std::size_t> offer(Json entry);

  // Entries waiting for an earlier index.
  std::size_t held() const { return held_.size(); }
  // Every expected entry has been appended.
  bool finished() const { return next_ == expected_.size(); }

 private:
  JournalWriter& writer_;
  std::vector<std::int64_t> expected_;  // sorted, unique
  std::size_t next_ = 0;                // expected_[next_] is the next index to append
  std::map<std::int64_t, Json> held_;
};

}  // namespace arena
