// The SSL log file's header and records; see ssl_log_file.h.
#include "arena/ssl/ssl_log_file.h"

#include <array>
#include <cstdio>

#include <zlib.h>

namespace arena::ssl {

namespace {

template <typename T>
std::array<char, sizeof(T)> big_endian(T v) {
  std::array<char, sizeof(T)> bytes{};
  auto u = static_cast<std::make_unsigned_t<T>>(v);
  for (std::size_t i = 0; i < sizeof(T); ++i) {
    bytes[sizeof(T) - 1 - i] = static_cast<char>(u & 0xff);
    u >>= 8;
  }
  return bytes;
}

template <typename T>
T from_big_endian(const unsigned char* bytes) {
  std::make_unsigned_t<T> u = 0;
  for (std::size_t i = 0; i < sizeof(T); ++i) u = (u << 8) | bytes[i];
  return static_cast<T>(u);
}

bool ends_with_gz(const std::filesystem::path& path) {
  return path.extension() == ".gz";
}

// A record larger than this is no record of ours (a detection frame is a few hundred bytes):
// the size field of a corrupt file.
constexpr std::int32_t kMaxMessageBytes = 64 << 20;

}  // namespace

SslLogWriter::SslLogWriter(const std::filesystem::path& path, std::optional<bool> gzip)
    : path_(path), gzip_(gzip.value_or(ends_with_gz(path))) {
  file_ = gzip_ ? static_cast<void*>(gzopen(path.c_str(), "wb1"))
                : static_cast<void*>(std::fopen(path.c_str(), "wb"));
  if (file_ == nullptr) throw InputError(path.string() + ": cannot create the file");
  put(kLogFileMagic.data(), kLogFileMagic.size());
  put(big_endian(kLogFileVersion).data(), sizeof(std::int32_t));
}

SslLogWriter::~SslLogWriter() {
  if (file_ == nullptr) return;
  if (gzip_) {
    gzclose(static_cast<gzFile>(file_));
  } else {
    std::fclose(static_cast<std::FILE*>(file_));
  }
}

void SslLogWriter::put(const void* data, std::size_t size) {
  if (failed_ || size == 0) return;
  if (gzip_) {
    failed_ = gzwrite(static_cast<gzFile>(file_), data, static_cast<unsigned>(size)) !=
              static_cast<int>(size);
  } else {
    failed_ = std::fwrite(data, 1, size, static_cast<std::FILE*>(file_)) != size;
  }
}

void SslLogWriter::write(std::int64_t receive_time_ns, MessageType type, std::string_view message) {
  put(big_endian(receive_time_ns).data(), sizeof(std::int64_t));
  put(big_endian(static_cast<std::int32_t>(type)).data(), sizeof(std::int32_t));
  put(big_endian(static_cast<std::int32_t>(message.size())).data(), sizeof(std::int32_t));
  put(message.data(), message.size());
  ++records_;
}

void SslLogWriter::close() {
  if (file_ == nullptr) return;
  const int status =
      gzip_ ? gzclose(static_cast<gzFile>(file_)) : std::fclose(static_cast<std::FILE*>(file_));
  file_ = nullptr;
  if (failed_ || status != 0) throw InputError(path_.string() + ": could not write every byte");
}

SslLogReader::SslLogReader(const std::filesystem::path& path) : path_(path) {
  file_ = gzopen(path.c_str(), "rb");
  if (file_ == nullptr) throw InputError(path.string() + ": cannot open the file");
  // A constructor that throws runs no destructor: close the file here, or zlib's buffers leak.
  try {
    check_header();
  } catch (...) {
    gzclose(static_cast<gzFile>(file_));
    file_ = nullptr;
    throw;
  }
}

void SslLogReader::check_header() {
  std::array<unsigned char, 16> header{};
  if (get(header.data(), header.size()) != header.size() ||
      std::string_view(reinterpret_cast<const char*>(header.data()), kLogFileMagic.size()) !=
          kLogFileMagic) {
    throw InputError(path_.string() + ": not an SSL log file (it does not start with \"" +
                     std::string(kLogFileMagic) + "\" and a version)");
  }
  const auto version = from_big_endian<std::int32_t>(header.data() + kLogFileMagic.size());
  if (version != kLogFileVersion) {
    throw InputError(path_.string() + ": SSL log file version " + std::to_string(version) +
                     ", this reader reads version 1");
  }
}

SslLogReader::~SslLogReader() {
  if (file_ != nullptr) gzclose(static_cast<gzFile>(file_));
}

std::size_t SslLogReader::get(void* data, std::size_t size) {
  const int n = gzread(static_cast<gzFile>(file_), data, static_cast<unsigned>(size));
  const std::size_t got = n < 0 ? 0 : static_cast<std::size_t>(n);
  offset_ += static_cast<std::int64_t>(got);
  return got;
}

std::optional<LogRecord> SslLogReader::next() {
  const std::int64_t start = offset_;
  std::array<unsigned char, 16> head{};
  const std::size_t got = get(head.data(), head.size());
  if (got == 0) return std::nullopt;
  const std::string where = path_.string() + ": record at byte " + std::to_string(start);
  if (got != head.size()) throw InputError(where + ": cut short in its 16-byte head");
  LogRecord record;
  record.receive_time_ns = from_big_endian<std::int64_t>(head.data());
  record.type = from_big_endian<std::int32_t>(head.data() + 8);
  const auto size = from_big_endian<std::int32_t>(head.data() + 12);
  if (size < 0 || size > kMaxMessageBytes) {
    throw InputError(where + ": message size " + std::to_string(size) + " outside [0, " +
                     std::to_string(kMaxMessageBytes) + "]");
  }
  record.message.resize(static_cast<std::size_t>(size));
  if (get(record.message.data(), record.message.size()) != record.message.size()) {
    throw InputError(where + ": cut short, its message has fewer than " + std::to_string(size) +
                     " bytes");
  }
  return record;
}

}  // namespace arena::ssl
