// Log file names by compression; see log_compression.h.
#include "arena/log/log_compression.h"

#include <system_error>

namespace arena {

std::optional<LogCompression> log_compression_from(std::string_view name) {
  if (name == "none") return LogCompression::kNone;
  if (name == "zstd") return LogCompression::kZstd;
  return std::nullopt;
}

std::string_view to_string(LogCompression compression) {
  return compression == LogCompression::kZstd ? "zstd" : "none";
}

std::filesystem::path log_file_path(const std::filesystem::path& plain,
                                    LogCompression compression) {
  if (compression == LogCompression::kNone) return plain;
  std::filesystem::path path = plain;
  path += ".zst";
  return path;
}

std::optional<std::filesystem::path> find_log_file(const std::filesystem::path& plain) {
  std::error_code ec;
  if (std::filesystem::exists(plain, ec)) return plain;
  const std::filesystem::path compressed = log_file_path(plain, LogCompression::kZstd);
  if (std::filesystem::exists(compressed, ec)) return compressed;
  return std::nullopt;
}

std::filesystem::path plain_log_path(const std::filesystem::path& log) {
  return log.extension() == ".zst" ? log.parent_path() / log.stem() : log;
}

}  // namespace arena
