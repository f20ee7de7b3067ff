// The tournament journal: reading with torn-tail detection, crash-safe appends, resume, merge
// of shards and in-order appending of out-of-order results; see journal.h.
#include "arena/batch/journal.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <fstream>
#include <limits>
#include <sstream>
#include <system_error>
#include <utility>

#include "arena/batch/tournament_spec.h"
#include "arena/io/line_limit.h"
#include "arena/io/replace_file.h"
#include "sim/wire/input_file.h"

namespace arena {

namespace {

constexpr std::string_view kShardField = "shard";

std::string errno_text(int err) {
  return std::error_code(err, std::generic_category()).message();
}

[[noreturn]] void fail_io(const std::string& file, const std::string& what, int err) {
  throw InputError(file + ": " + what + ": " + errno_text(err));
}

// Keys sorted at every depth: nlohmann::json's objects are std::maps, and converting to it
// from the ordered Json sorts them.
nlohmann::json sorted(const Json& value) {
  return nlohmann::json(value);
}

// dump() throws for strings that are not valid UTF-8: the caller's data, so an InputError.
template <typename AnyJson>
std::string dump_line(const AnyJson& value, const std::string& file) {
  try {
    return value.dump() + "\n";
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file + ": cannot write a journal line: " + e.what());
  }
}

std::string header_line(const JournalHeader& header, const std::string& file) {
  Json line = Json::object();
  line["format"] = kJournalFormat;
  line["version"] = kJournalVersion;
  line["spec_digest"] = header.spec_digest;
  // Converting back from the sorted json keeps its order, nested objects included. (The
  // sorted copy is a named local: items() of a temporary would dangle in the loop.)
  const nlohmann::json fields = sorted(header.fields);
  for (const auto& [key, value] : fields.items()) line[key] = Json(value);
  return dump_line(line, file);
}

void check_header(const JournalHeader& header, const std::string& file) {
  if (header.spec_digest.empty()) throw InputError(file + ": the header needs a spec_digest");
  if (!header.fields.is_object()) {
    throw InputError(file + ": header fields must be an object, got " +
                     describe_json(header.fields));
  }
  for (const char* reserved : {"format", "version", "spec_digest"}) {
    if (header.fields.contains(reserved)) {
      throw InputError(file + ": header field '" + reserved + "' is reserved");
    }
  }
}

// Parses one line; `where` is "FILE:LINE". parse_json_text says "NAME:LINE:COL: ..." of the
// text it is given, always line 1 here (a journal line holds no '\n'): the message names the
// journal's line and the column in it instead.
Json parse_line(std::string_view line, const std::string& where) {
  try {
    return parse_json_text(line, where);
  } catch (const InputError& e) {
    std::string message = e.what();
    const std::string first_line = where + ":1:";
    if (message.rfind(first_line, 0) == 0)
      message = where + ":" + message.substr(first_line.size());
    throw InputError(message);
  }
}

struct EntryId {
  std::int64_t index = 0;
  std::string key;
};

// The index and key of an entry; `where` prefixes the messages.
EntryId entry_id(const Json& entry, const std::string& where) {
  if (!entry.is_object()) {
    throw InputError(where + ": expected a journal entry (an object), got " + describe_json(entry));
  }
  EntryId id;
  const auto index = entry.find("index");
  if (index == entry.end()) throw InputError(where + ": key 'index': missing");
  const bool fits = index->is_number_integer() &&
                    !(index->is_number_unsigned() &&
                      index->get<std::uint64_t>() >
                          static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()));
  if (!fits || index->get<std::int64_t>() < 0) {
    throw InputError(where + ": key 'index': expected an integer >= 0, got " +
                     describe_json(*index));
  }
  id.index = index->get<std::int64_t>();
  const auto key = entry.find("key");
  if (key == entry.end()) throw InputError(where + ": key 'key': missing");
  if (!key->is_string() || key->get<std::string>().empty()) {
    throw InputError(where + ": key 'key': expected a non-empty string, got " +
                     describe_json(*key));
  }
  id.key = key->get<std::string>();
  return id;
}

JournalHeader header_from(const Json& line, const std::string& where) {
  if (!line.is_object()) {
    throw InputError(where + ": not a journal header (expected an object, got " +
                     describe_json(line) + ")");
  }
  const auto format = line.find("format");
  if (format == line.end() || !format->is_string() ||
      format->get<std::string>() != kJournalFormat) {
    throw InputError(where + ": not a journal: key 'format' is not \"" +
                     std::string(kJournalFormat) + "\"");
  }
  const auto version = line.find("version");
  if (version == line.end() || !version->is_number_integer() || *version != kJournalVersion) {
    throw InputError(where + ": key 'version': this build reads journal version " +
                     std::to_string(kJournalVersion) + ", got " +
                     (version == line.end() ? std::string("none") : describe_json(*version)));
  }
  const auto digest = line.find("spec_digest");
  if (digest == line.end() || !digest->is_string() || digest->get<std::string>().empty()) {
    throw InputError(where + ": key 'spec_digest': expected a non-empty string");
  }
  JournalHeader header;
  header.spec_digest = digest->get<std::string>();
  for (const auto& [key, value] : line.items()) {
    if (key != "format" && key != "version" && key != "spec_digest") header.fields[key] = value;
  }
  return header;
}

Journal parse_or_throw(std::string_view text, const std::string& file) {
  struct Line {
    std::size_t begin = 0;
    std::size_t size = 0;  // without the '\n'
  };
  std::vector<Line> lines;  // the complete ones
  std::size_t begin = 0;
  const auto check_length = [&file, &lines](std::size_t size) {
    if (size > kMaxLineBytes) {
      throw InputError(file + ":" + std::to_string(lines.size() + 1) + ": " + line_too_long());
    }
  };
  for (std::size_t end = text.find('\n'); end != std::string_view::npos;
       end = text.find('\n', begin)) {
    check_length(end - begin);
    lines.push_back({begin, end - begin});
    begin = end + 1;
  }
  check_length(text.size() - begin);  // a torn last line is no longer than a whole one
  Journal journal;
  journal.torn_bytes = text.size() - begin;
  // A last line that has its '\n' but does not parse is torn too (a line completed over a
  // torn one by a writer that did not truncate, or a file system that left zeros at the end).
  if (journal.torn_bytes == 0 && !lines.empty()) {
    const Line last = lines.back();
    if (!Json::accept(text.substr(last.begin, last.size))) {
      journal.torn_bytes = last.size + 1;
      lines.pop_back();
    }
  }
  journal.complete_bytes = text.size() - journal.torn_bytes;
  if (lines.empty()) throw InputError(file + ": not a journal: no complete header line");

  const auto where = [&file](std::size_t i) { return file + ":" + std::to_string(i + 1); };
  journal.header =
      header_from(parse_line(text.substr(lines[0].begin, lines[0].size), where(0)), where(0));
  std::map<std::string, int, std::less<>> key_lines;
  std::map<std::int64_t, int> index_lines;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    JournalEntry entry;
    entry.line = static_cast<int>(i + 1);
    entry.value = parse_line(text.substr(lines[i].begin, lines[i].size), where(i));
    EntryId id = entry_id(entry.value, where(i));
    if (const auto seen = key_lines.find(id.key); seen != key_lines.end()) {
      throw InputError(where(i) + ": key '" + id.key + "' is already recorded on line " +
                       std::to_string(seen->second));
    }
    if (const auto seen = index_lines.find(id.index); seen != index_lines.end()) {
      throw InputError(where(i) + ": index " + std::to_string(id.index) +
                       " is already recorded on line " + std::to_string(seen->second));
    }
    key_lines.emplace(id.key, entry.line);
    index_lines.emplace(id.index, entry.line);
    entry.index = id.index;
    entry.key = std::move(id.key);
    journal.entries.push_back(std::move(entry));
  }
  return journal;
}

// Writes all of `bytes`: normally one write(2); a short write (a signal, a nearly full disk) is
// continued, which keeps the line contiguous on an O_APPEND descriptor that only this process
// writes (the flock). Returns 0 or the errno.
int write_all(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    if (n == 0) return EIO;
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
  return 0;
}

int sync_data(int fd) {
  while (::fdatasync(fd) != 0) {
    if (errno != EINTR) return errno;
  }
  return 0;
}

int truncate_to(int fd, std::uint64_t size) {
  while (::ftruncate(fd, static_cast<off_t>(size)) != 0) {
    if (errno != EINTR) return errno;
  }
  return 0;
}

std::string read_fd(int fd, const std::string& file) {
  std::string text;
  char buffer[1 << 16];
  for (off_t offset = 0;;) {
    const ssize_t n = ::pread(fd, buffer, sizeof buffer, offset);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail_io(file, "cannot read", errno);
    }
    if (n == 0) return text;
    text.append(buffer, static_cast<std::size_t>(n));
    offset += n;
  }
}

// A new directory entry is durable only once its directory is synced.
void sync_parent_dir(const std::filesystem::path& path) {
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) fail_io(dir.string(), "cannot open folder", errno);
  const int err = ::fsync(fd) == 0 ? 0 : errno;
  ::close(fd);
  if (err != 0 && err != EINVAL) fail_io(dir.string(), "cannot sync folder", err);
}

// Writes `text` to `temp` and syncs it; the caller links or renames it into place.
void write_temp_file(const std::filesystem::path& temp, std::string_view text) {
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail_io(temp.string(), "cannot create", errno);
  int err = write_all(fd, text);
  if (err == 0) err = sync_data(fd);
  if (::close(fd) != 0 && err == 0) err = errno;
  if (err != 0) {
    ::unlink(temp.c_str());
    fail_io(temp.string(), "cannot write", err);
  }
}

std::filesystem::path temp_path(const std::filesystem::path& path, std::string_view what) {
  return path.string() + "." + std::string(what) + "-" + std::to_string(::getpid());
}

// Creates the journal with its header unless it exists. link(2) puts the complete file in
// place without replacing one that another run created meanwhile.
void create_journal(const std::filesystem::path& path, const JournalHeader& header) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) == 0) return;
  if (errno != ENOENT) fail_io(path.string(), "cannot open", errno);
  const std::filesystem::path temp = temp_path(path, "new");
  write_temp_file(temp, header_line(header, path.string()));
  int err = ::link(temp.c_str(), path.c_str()) == 0 ? 0 : errno;
  // File systems without hard links: rename, which is just as atomic but would replace a
  // journal created in the same instant by another run.
  if (err == EPERM || err == ENOTSUP || err == EOPNOTSUPP || err == EXDEV) {
    err = ::rename(temp.c_str(), path.c_str()) == 0 ? 0 : errno;
  }
  ::unlink(temp.c_str());
  if (err != 0 && err != EEXIST) fail_io(path.string(), "cannot create", err);
  sync_parent_dir(path);
}

std::string shard_of(const JournalHeader& header) {
  const auto it = header.fields.find(kShardField);
  return it == header.fields.end() ? "none" : it->dump();
}

// Shards 1/N to N/N, each once: a merge of fewer would write standings over part of the matches.
void check_shard_set(const std::vector<Journal>& journals,
                     std::span<const std::filesystem::path> inputs) {
  const std::string hint = " (give --partial to merge an incomplete set on purpose)";
  std::map<int, std::size_t> by_k;
  int n = 0;
  for (std::size_t i = 0; i < journals.size(); ++i) {
    const auto it = journals[i].header.fields.find(kShardField);
    if (it == journals[i].header.fields.end() || !it->is_string()) {
      if (journals.size() == 1) return;  // one whole, unsharded run
      throw InputError(inputs[i].string() + ": is not a shard (its header has no \"shard\")" +
                       hint);
    }
    const Result<Shard> shard = parse_shard(it->get<std::string>());
    if (!shard.ok()) throw InputError(inputs[i].string() + ": header field 'shard': " + it->dump());
    if (n == 0) n = shard.value().n;
    if (shard.value().n != n) {
      throw InputError(inputs[i].string() + ": is shard " + to_string(shard.value()) + ", but " +
                       inputs[0].string() + " is a shard of " + std::to_string(n) + hint);
    }
    if (const auto seen = by_k.find(shard.value().k); seen != by_k.end()) {
      throw InputError(inputs[i].string() + ": shard " + to_string(shard.value()) + " is also " +
                       inputs[seen->second].string());
    }
    by_k.emplace(shard.value().k, i);
  }
  std::string missing;
  for (int k = 1; k <= n; ++k) {
    if (!by_k.contains(k)) missing += (missing.empty() ? "" : ", ") + to_string(Shard{k, n});
  }
  if (!missing.empty()) throw InputError("shards " + missing + " are missing" + hint);
}

// The fields that must agree between shards: all but "shard".
nlohmann::json common_fields(const JournalHeader& header) {
  nlohmann::json fields = sorted(header.fields);
  fields.erase(std::string(kShardField));
  return fields;
}

}  // namespace

std::filesystem::path journal_path(const std::filesystem::path& dir) {
  return dir / kJournalFileName;
}

std::string canonical_dump(const Json& value) {
  try {
    return sorted(value).dump();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(std::string("cannot write a journal line: ") + e.what());
  }
}

Result<Journal> parse_journal(std::string_view text, std::string_view file) {
  try {
    return parse_or_throw(text, std::string(file));
  } catch (const InputError& e) {
    return e;
  }
}

std::vector<Json> journal_entries(const std::filesystem::path& dir) {
  std::vector<Json> out;
  const Result<Journal> j = read_journal(journal_path(dir));
  if (!j.ok()) return out;
  for (const JournalEntry& e : j.value().entries) out.push_back(e.value);
  return out;
}

Result<Journal> read_journal(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::string text;
  std::string error;
  if (!sim::wire::read_input_file(path, text, error, sim::wire::kMaxJournalBytes)) {
    return InputError(name + ": " + error);
  }
  return parse_journal(text, name);
}

// ---- JournalWriter ----

Result<JournalWriter> JournalWriter::open(const std::filesystem::path& path,
                                          const JournalHeader& header) {
  const std::string name = path.string();
  try {
    check_header(header, name);
    create_journal(path, header);
    JournalWriter writer;
    writer.path_ = path;
    writer.fd_ = ::open(path.c_str(), O_RDWR | O_APPEND | O_CLOEXEC);
    if (writer.fd_ < 0) fail_io(name, "cannot open", errno);
    while (::flock(writer.fd_, LOCK_EX | LOCK_NB) != 0) {
      if (errno == EINTR) continue;
      if (errno == EWOULDBLOCK) throw InputError(name + ": another run is writing this journal");
      fail_io(name, "cannot lock", errno);
    }
    // Read only under the lock: nobody appends between reading and truncating.
    Journal journal = parse_or_throw(read_fd(writer.fd_, name), name);
    if (journal.header.spec_digest != header.spec_digest) {
      throw InputError(name + ": the journal was written for spec_digest " +
                       journal.header.spec_digest + ", not " + header.spec_digest +
                       " (a different tournament spec; resume with the same spec or use a "
                       "new folder)");
    }
    if (shard_of(journal.header) != shard_of(header)) {
      throw InputError(name + ": the journal is for shard " + shard_of(journal.header) + ", not " +
                       shard_of(header));
    }
    if (journal.torn()) {
      int err = truncate_to(writer.fd_, journal.complete_bytes);
      if (err == 0) err = sync_data(writer.fd_);
      if (err != 0) fail_io(name, "cannot cut off its torn last line", err);
      writer.truncated_bytes_ = journal.torn_bytes;
    }
    writer.size_ = journal.complete_bytes;
    writer.lines_ = 1 + static_cast<int>(journal.entries.size());
    writer.header_ = std::move(journal.header);
    for (JournalEntry& entry : journal.entries) {
      writer.keys_.insert(std::move(entry.key));
      writer.indices_.insert(entry.index);
    }
    return Result<JournalWriter>(std::move(writer));
  } catch (const InputError& e) {
    return e;
  }
}

JournalWriter::JournalWriter(JournalWriter&& other) noexcept
    : path_(std::move(other.path_)),
      fd_(std::exchange(other.fd_, -1)),
      broken_(other.broken_),
      size_(other.size_),
      lines_(other.lines_),
      header_(std::move(other.header_)),
      keys_(std::move(other.keys_)),
      indices_(std::move(other.indices_)),
      truncated_bytes_(other.truncated_bytes_) {}

JournalWriter& JournalWriter::operator=(JournalWriter&& other) noexcept {
  if (this != &other) {
    close_fd();
    path_ = std::move(other.path_);
    fd_ = std::exchange(other.fd_, -1);
    broken_ = other.broken_;
    size_ = other.size_;
    lines_ = other.lines_;
    header_ = std::move(other.header_);
    keys_ = std::move(other.keys_);
    indices_ = std::move(other.indices_);
    truncated_bytes_ = other.truncated_bytes_;
  }
  return *this;
}

JournalWriter::~JournalWriter() {
  close_fd();
}

void JournalWriter::close_fd() {
  if (fd_ >= 0) ::close(fd_);  // closing releases the flock
  fd_ = -1;
}

Result<int> JournalWriter::append(const Json& entry) {
  const std::string name = path_.string();
  try {
    if (fd_ < 0) throw InputError(name + ": the journal is not open");
    if (broken_) throw InputError(name + ": an earlier append failed; the journal is closed");
    const EntryId id = entry_id(entry, name + ": appended entry");
    if (contains(id.key)) throw InputError(name + ": key '" + id.key + "' is already recorded");
    if (indices_.count(id.index) != 0) {
      throw InputError(name + ": index " + std::to_string(id.index) + " is already recorded");
    }
    const std::string line = dump_line(sorted(entry), name);
    int err = write_all(fd_, line);
    if (err != 0) {
      // Leave no partial line behind for the next append to complete.
      if (truncate_to(fd_, size_) != 0) broken_ = true;
      fail_io(name, "cannot append", err);
    }
    err = sync_data(fd_);
    if (err != 0) {
      // After a failed sync the page cache no longer says what is on disk; stop here.
      broken_ = true;
      fail_io(name, "cannot sync", err);
    }
    size_ += line.size();
    ++lines_;
    keys_.insert(id.key);
    indices_.insert(id.index);
    return lines_;
  } catch (const InputError& e) {
    return e;
  }
}

// ---- merge ----

Result<Journal> merge_journals(std::span<const std::filesystem::path> inputs,
                               const std::filesystem::path& output, bool partial) {
  try {
    if (inputs.empty()) throw InputError(output.string() + ": no journals to merge");
    std::vector<Journal> journals;
    for (const std::filesystem::path& input : inputs) {
      Result<Journal> read = read_journal(input);
      if (!read.ok()) throw read.error();
      journals.push_back(std::move(read.value()));
    }
    const std::string first = inputs[0].string();
    const nlohmann::json fields = common_fields(journals[0].header);
    for (std::size_t i = 1; i < journals.size(); ++i) {
      const JournalHeader& header = journals[i].header;
      if (header.spec_digest != journals[0].header.spec_digest) {
        throw InputError(inputs[i].string() + ": spec_digest " + header.spec_digest +
                         " differs from " + journals[0].header.spec_digest + " in " + first);
      }
      const nlohmann::json other = common_fields(header);
      if (other != fields) {
        std::string key;  // the first field (in sorted order) that differs
        for (const auto& [k, v] : fields.items()) {
          if (key.empty() && (!other.contains(k) || other.at(k) != v)) key = k;
        }
        for (const auto& [k, v] : other.items()) {
          if (key.empty() && !fields.contains(k)) key = k;
        }
        throw InputError(inputs[i].string() + ": header field '" + key + "' differs from " + first +
                         "'s");
      }
    }

    if (!partial) check_shard_set(journals, inputs);

    struct Source {
      std::size_t input = 0;
      const JournalEntry* entry = nullptr;
    };
    const auto where = [&inputs](const Source& s) {
      return inputs[s.input].string() + " (line " + std::to_string(s.entry->line) + ")";
    };
    std::map<std::string, Source, std::less<>> by_key;
    std::map<std::int64_t, Source> by_index;  // ordered: the output's order
    for (std::size_t i = 0; i < journals.size(); ++i) {
      for (const JournalEntry& entry : journals[i].entries) {
        const Source source{i, &entry};
        if (const auto seen = by_key.find(entry.key); seen != by_key.end()) {
          throw InputError("key '" + entry.key + "' is in both " + where(seen->second) + " and " +
                           where(source));
        }
        if (const auto seen = by_index.find(entry.index); seen != by_index.end()) {
          throw InputError("index " + std::to_string(entry.index) + " is in both " +
                           where(seen->second) + " and " + where(source));
        }
        by_key.emplace(entry.key, source);
        by_index.emplace(entry.index, source);
      }
    }

    Journal merged;
    merged.header.spec_digest = journals[0].header.spec_digest;
    merged.header.fields = Json(fields);
    std::string text = header_line(merged.header, output.string());
    int line = 1;
    for (const auto& [index, source] : by_index) {
      JournalEntry entry = *source.entry;
      entry.line = ++line;
      text += dump_line(sorted(entry.value), output.string());
      merged.entries.push_back(std::move(entry));
    }
    merged.complete_bytes = text.size();

    if (const auto problem = replace_problem(output))
      throw InputError(output.string() + ": " + *problem);
    const std::filesystem::path temp = temp_path(output, "merge");
    write_temp_file(temp, text);
    if (::rename(temp.c_str(), output.c_str()) != 0) {
      const int err = errno;
      ::unlink(temp.c_str());
      fail_io(output.string(), "cannot rename the merged journal into place", err);
    }
    sync_parent_dir(output);
    return merged;
  } catch (const InputError& e) {
    return e;
  }
}

// ---- OrderedAppender ----

OrderedAppender::OrderedAppender(JournalWriter& writer, std::vector<std::int64_t> expected)
    : writer_(writer), expected_(std::move(expected)) {
  std::sort(expected_.begin(), expected_.end());
  expected_.erase(std::unique(expected_.begin(), expected_.end()), expected_.end());
  // An index already in the journal cannot be appended again: nothing waits for it.
  std::erase_if(expected_, [&writer](std::int64_t i) { return writer.indices().count(i) != 0; });
}

Result<std::size_t> OrderedAppender::offer(Json entry) {
  const std::string name = writer_.path().string();
  try {
    const EntryId id = entry_id(entry, name + ": offered entry");
    const auto it = std::lower_bound(expected_.begin(), expected_.end(), id.index);
    if (it == expected_.end() || *it != id.index) {
      throw InputError(name + ": index " + std::to_string(id.index) +
                       " is not expected (not in this run's list, or already in the journal)");
    }
    if (static_cast<std::size_t>(it - expected_.begin()) < next_ || held_.count(id.index) != 0) {
      throw InputError(name + ": index " + std::to_string(id.index) + " was offered twice");
    }
    held_.emplace(id.index, std::move(entry));
  } catch (const InputError& e) {
    return e;
  }
  std::size_t appended = 0;
  while (next_ < expected_.size()) {
    const auto due = held_.find(expected_[next_]);
    if (due == held_.end()) break;
    const Result<int> line = writer_.append(due->second);
    if (!line.ok()) return line.error();
    held_.erase(due);
    ++next_;
    ++appended;
  }
  return appended;
}

}  // namespace arena
