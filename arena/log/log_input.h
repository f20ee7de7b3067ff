// A match log opened for reading, plain or zstd-compressed (log_compression.h): an std::istream
// of the plain bytes, so that every reader walks its lines with std::getline whichever form is
// on disk. The form is told by the file's first bytes (the zstd frame magic), not by its name.
//
// A compressed log that is corrupt (bad data, a wrong checksum) or truncated (its frame cut
// short) throws InputError out of the read that meets the problem, naming the file:
// "LOG: the compressed log is truncated (...)". A plain log keeps std::ifstream's behaviour.
#pragma once

#include <filesystem>
#include <istream>
#include <memory>
#include <streambuf>

namespace arena {

class LogInput : public std::istream {
 public:
  // Opens `path`; a file that cannot be opened leaves the stream failed (!*this), as an
  // std::ifstream does.
  explicit LogInput(const std::filesystem::path& path);
  ~LogInput() override;
  LogInput(LogInput&&) noexcept;
  LogInput(const LogInput&) = delete;
  LogInput& operator=(const LogInput&) = delete;

  bool compressed() const { return compressed_; }

 private:
  std::unique_ptr<std::streambuf> buffer_;
  bool compressed_ = false;
};

// Whether `path` starts with the zstd frame magic (false for a file that cannot be read).
bool is_zstd_file(const std::filesystem::path& path);

}  // namespace arena
