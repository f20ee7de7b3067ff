// The header line of a match log (docs/log-format.md, versions 1 to 4) read back: the scenario's
// name and seed, who drove each team and the resolved match config, whose field, robot and ball
// sizes the pictures of the log are drawn with (`arena render`, `arena view`).
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>

#include "arena/io/json_reader.h"
#include "arena/log/log_input.h"
#include "sim/world.h"

namespace arena {

struct LogHeader {
  int version = 0;
  std::string scenario;
  std::uint64_t seed = 0;
  // Per colour, yellow first: "none", "idle", the playbook's name, or "tactics" for a team that
  // acts by fixed tactics.
  std::array<std::string, 2> teams{"none", "none"};
  sim::WorldConfig config;
};

// One line of the log as JSON; a syntax error is an InputError "LOG:LINE:COL: ...".
Json parse_log_line(const std::string& text, const std::filesystem::path& log, std::int64_t line);

// Throws InputError naming `name` (the file and line, "LOG:1") and the key.
LogHeader read_log_header(const Json& line, const std::string& name);

// A log opened for reading line by line, its header line read; plain or compressed
// (log_input.h), and a corrupt or truncated compressed log throws InputError from a read.
struct OpenLog {
  LogInput in;  // at line 2, the first frame line
  LogHeader header;
};
// Throws InputError for a folder, a file that cannot be opened, an empty file and a bad header.
OpenLog open_log(const std::filesystem::path& log);

}  // namespace arena
