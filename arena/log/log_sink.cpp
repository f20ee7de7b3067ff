// Log sinks; see log_sink.h.
#include "arena/log/log_sink.h"

namespace arena {

namespace {

// What FileLogSink gathers before it writes: some 40 frame lines of acting teams.
constexpr std::size_t kLogBatchBytes = 256 * 1024;

}  // namespace

FileLogSink::FileLogSink(const std::filesystem::path& path)
    : out_(path, std::ios::binary | std::ios::trunc) {
  pending_.reserve(kLogBatchBytes + 16 * 1024);
}

FileLogSink::~FileLogSink() {
  if (out_.is_open()) write_pending();
}

void FileLogSink::write_pending() {
  if (out_ && !pending_.empty()) {
    out_.write(pending_.data(), static_cast<std::streamsize>(pending_.size()));
  }
  pending_.clear();
}

void FileLogSink::write(std::string_view bytes) {
  pending_ += bytes;
  if (pending_.size() >= kLogBatchBytes) write_pending();
}

bool FileLogSink::close() {
  if (!out_.is_open()) return false;
  write_pending();
  out_.flush();
  const bool good = static_cast<bool>(out_);
  out_.close();
  return good && !out_.fail();
}

}  // namespace arena
