// Log sinks; see log_sink.h.
#include "arena/log/log_sink.h"

#include "arena/log/zstd_compressor.h"

namespace arena {

namespace {

// What FileLogSink gathers before it writes: some 40 frame lines of acting teams.
constexpr std::size_t kLogBatchBytes = 256 * 1024;

}  // namespace

FileLogSink::FileLogSink(const std::filesystem::path& path, LogCompression compression)
    : out_(path, std::ios::binary | std::ios::trunc) {
  pending_.reserve(kLogBatchBytes + 16 * 1024);
  if (compression == LogCompression::kZstd) compressor_ = std::make_unique<ZstdCompressor>();
}

FileLogSink::~FileLogSink() {
  if (!out_.is_open()) return;
  write_pending();
  write_end();
}

void FileLogSink::write_bytes(std::string_view bytes) {
  if (out_ && !bytes.empty()) out_.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

void FileLogSink::write_pending() {
  if (compressor_ == nullptr) {
    write_bytes(pending_);
  } else if (!pending_.empty()) {
    compressed_.clear();
    compressor_->compress(pending_, compressed_);
    write_bytes(compressed_);
  }
  pending_.clear();
}

void FileLogSink::write_end() {
  if (compressor_ == nullptr) return;
  compressed_.clear();
  compressor_->finish(compressed_);
  write_bytes(compressed_);
  compressor_.reset();  // the frame is closed: a second end would write nothing valid
}

void FileLogSink::write(std::string_view bytes) {
  pending_ += bytes;
  if (pending_.size() >= kLogBatchBytes) write_pending();
}

bool FileLogSink::close() {
  if (!out_.is_open()) return false;
  write_pending();
  write_end();
  out_.flush();
  const bool good = static_cast<bool>(out_);
  out_.close();
  return good && !out_.fail();
}

}  // namespace arena
