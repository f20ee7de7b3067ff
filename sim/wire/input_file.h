// The one rule for reading an input file whole (a config, a scenario, a tournament spec, a team
// config, a playbook, a play, a journal): it must be a regular file (a symbolic link is followed
// to one) no larger than a stated limit. A device, a pipe or a folder is refused by name before
// anything is read, so `--config /dev/zero` (or a link to it) ends with a message instead of
// gigabytes of memory and std::bad_alloc. The limit is checked on the bytes read too, so a file
// that grows while it is read cannot pass it either.
//
// It sits beside the wire types because both sides of the wall read input files: the brain reads
// its own play files and playbooks, and the harness everything else.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

namespace sim::wire {

// Files written by hand (configs, scenarios, specs, team configs, playbooks, plays): 64 MiB.
inline constexpr std::uintmax_t kMaxInputFileBytes = std::uintmax_t{64} << 20;
// Journals, written by the harness one line per match (about 2 KB): 1 GiB, half a million matches.
inline constexpr std::uintmax_t kMaxJournalBytes = std::uintmax_t{1} << 30;

// "is larger than the limit of 67108864 bytes (64 MiB)".
inline std::string larger_than(std::uintmax_t limit) {
  std::string text = "is larger than the limit of " + std::to_string(limit) + " bytes";
  if (limit >= (std::uintmax_t{1} << 20)) text += " (" + std::to_string(limit >> 20) + " MiB)";
  return text;
}

// Why `path` cannot be read as an input file, or none: "is a directory", "is not a regular file
// (a device, a pipe or a socket)", "cannot open file", or larger_than(limit).
inline std::optional<std::string> input_file_problem(const std::filesystem::path& path,
                                                     std::uintmax_t limit) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (status.type() == std::filesystem::file_type::not_found) return "cannot open file";
  if (ec) return "cannot open file (" + ec.message() + ")";
  if (std::filesystem::is_directory(status)) return "is a directory";
  if (!std::filesystem::is_regular_file(status)) {
    return "is not a regular file (a device, a pipe or a socket)";
  }
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) return "cannot open file (" + ec.message() + ")";
  if (size > limit) return larger_than(limit);
  return std::nullopt;
}

// Reads the whole file into `text`; false with the reason in `error` (as above, or "cannot read
// file").
inline bool read_input_file(const std::filesystem::path& path, std::string& text,
                            std::string& error, std::uintmax_t limit = kMaxInputFileBytes) {
  if (const std::optional<std::string> problem = input_file_problem(path, limit)) {
    error = *problem;
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = "cannot open file";
    return false;
  }
  text.clear();
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (text.size() > limit) {
      error = larger_than(limit);
      return false;
    }
  }
  if (in.bad()) {
    error = "cannot read file";
    return false;
  }
  return true;
}

}  // namespace sim::wire
