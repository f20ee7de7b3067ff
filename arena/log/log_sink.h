// Where the lines of a match log go (match_log.h): a file, plain or zstd-compressed
// (log_compression.h), a string (tests, digests without files), or nowhere. The digest is
// computed by MatchLog over the plain bytes whichever sink is used.
#pragma once

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <string_view>

#include "arena/log/log_compression.h"

namespace arena {

class ZstdCompressor;  // zstd_compressor.h

// Where the lines of a log go.
class LogSink {
 public:
  virtual ~LogSink() = default;
  virtual void write(std::string_view bytes) = 0;
};

// Keeps the log in memory (tests, digests without files).
class StringLogSink : public LogSink {
 public:
  void write(std::string_view bytes) override { text_ += bytes; }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

// Writes the log to a file, compressed or not; ok() tells whether every write so far succeeded
// (the file opened, and no batch handed to it failed).
class FileLogSink : public LogSink {
 public:
  explicit FileLogSink(const std::filesystem::path& path,
                       LogCompression compression = LogCompression::kNone);
  ~FileLogSink() override;  // writes what is still pending when close() was not called
  FileLogSink(const FileLogSink&) = delete;
  FileLogSink& operator=(const FileLogSink&) = delete;
  void write(std::string_view bytes) override;
  bool ok() const { return static_cast<bool>(out_); }
  // Writes what is pending, flushes and closes; false when anything failed.
  bool close();

 private:
  void write_bytes(std::string_view bytes);
  void write_pending();
  void write_end();  // closes the zstd frame of a compressed log

  // Lines not yet handed to the stream, written in batches of about 256 kB: std::ofstream
  // passes every write of 1 kB or more straight to the system, so a frame line of acting teams
  // was a writev(2) of its own.
  std::string pending_;
  std::unique_ptr<ZstdCompressor> compressor_;  // null for a plain log
  std::string compressed_;                      // a batch's compressed bytes
  std::ofstream out_;
};

// Discards the lines (a run whose log nobody reads, e.g. `arena frame`); the digest is still
// computed.
class NullLogSink : public LogSink {
 public:
  void write(std::string_view) override {}
};

}  // namespace arena
