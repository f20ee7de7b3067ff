// How a match log is stored on disk (docs/log-format.md, "Compressed logs"): as plain JSON Lines
// (`log.jsonl`) or as one zstd frame of the same bytes (`log.jsonl.zst`). The log's digest is
// always that of the plain bytes, so a compressed log and a plain one of the same match have
// the same `log_digest`. Readers tell the two forms apart by the file's first bytes
// (log_input.h), not by its name.
#pragma once

#include <filesystem>
#include <optional>
#include <string_view>

namespace arena {

enum class LogCompression { kNone, kZstd };

// "none" or "zstd", as the --log-compress flag spells them.
std::optional<LogCompression> log_compression_from(std::string_view name);
std::string_view to_string(LogCompression compression);

// Where a log meant for `plain` (a name ending in .jsonl) is written: `plain` itself, or with
// ".zst" appended.
std::filesystem::path log_file_path(const std::filesystem::path& plain, LogCompression compression);

// The log kept for `plain`: `plain` when it exists, else plain + ".zst" when that exists.
std::optional<std::filesystem::path> find_log_file(const std::filesystem::path& plain);

// `log` without a trailing ".zst" (the name a page or a message derives from).
std::filesystem::path plain_log_path(const std::filesystem::path& log);

}  // namespace arena
