// The SSL log file, the format the RoboCup Small Size League's log recorders and players share
// (ssl-logtools, ssl-log-player, the game controller's recorder): the 12 bytes "SSL_LOG_FILE",
// a big-endian int32 version (1), then records, each a big-endian int64 receive time in
// nanoseconds, an int32 message type and an int32 size, followed by that many bytes of one
// protobuf message. A file whose name ends in ".gz" is gzip-compressed as a whole through zlib,
// as the league's tools read it.
//
// SslLogWriter streams records to the file as they come (memory does not grow with the match);
// SslLogReader reads them back one at a time, for the tests and for anyone checking an export.
// A short, truncated or foreign file is an InputError naming the file and the byte offset.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "arena/io/json_reader.h"

namespace arena::ssl {

inline constexpr std::string_view kLogFileMagic = "SSL_LOG_FILE";
inline constexpr std::int32_t kLogFileVersion = 1;

// The message types of the league's log format that this project writes.
enum class MessageType : std::int32_t {
  kBlank = 0,
  kUnknown = 1,
  kVision2010 = 2,     // SSL_WrapperPacket of the 2010 schema
  kRefbox2013 = 3,     // Referee
  kVision2014 = 4,     // SSL_WrapperPacket
  kVisionTracker = 5,  // TrackerWrapperPacket
  kIndex2021 = 6,
};

struct LogRecord {
  std::int64_t receive_time_ns = 0;
  std::int32_t type = 0;  // a MessageType, or another the reader does not know
  std::string message;    // the protobuf bytes
};

class SslLogWriter {
 public:
  // Opens `path` for writing and writes the file header; gzip when `gzip` says so, or else when
  // the name ends in ".gz". Throws InputError when the file cannot be created.
  explicit SslLogWriter(const std::filesystem::path& path, std::optional<bool> gzip = {});
  ~SslLogWriter();
  SslLogWriter(const SslLogWriter&) = delete;
  SslLogWriter& operator=(const SslLogWriter&) = delete;

  void write(std::int64_t receive_time_ns, MessageType type, std::string_view message);
  // Flushes and closes; throws InputError when the bytes could not all be written.
  void close();
  std::int64_t records() const { return records_; }

 private:
  void put(const void* data, std::size_t size);

  std::filesystem::path path_;
  void* file_ = nullptr;  // a zlib gzFile, or a FILE*
  bool gzip_ = false;
  bool failed_ = false;
  std::int64_t records_ = 0;
};

class SslLogReader {
 public:
  // Opens `path` (gzip or not, told by its first bytes) and checks the header; throws
  // InputError naming the file when it is not an SSL log file of version 1.
  explicit SslLogReader(const std::filesystem::path& path);
  ~SslLogReader();
  SslLogReader(const SslLogReader&) = delete;
  SslLogReader& operator=(const SslLogReader&) = delete;

  // The next record, or nothing at the end of the file; a record cut short is an InputError.
  std::optional<LogRecord> next();

 private:
  std::size_t get(void* data, std::size_t size);
  void check_header();

  std::filesystem::path path_;
  void* file_ = nullptr;  // a zlib gzFile: it reads plain files too
  std::int64_t offset_ = 0;
};

}  // namespace arena::ssl
