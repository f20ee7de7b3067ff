// Runs the `arena` executable from a test and captures its exit code and output, for the tests
// of the command line (exit codes, messages, files written).
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

namespace arena::testing {

struct Outcome {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

inline Outcome run_arena(const std::string& args) {
  const std::string command = std::string("'") + STP_ARENA_BINARY + "' " + args + " 2>&1";
  Outcome outcome;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return outcome;
  std::array<char, 4096> buffer{};
  while (const std::size_t n = std::fread(buffer.data(), 1, buffer.size(), pipe)) {
    outcome.output.append(buffer.data(), n);
  }
  const int status = ::pclose(pipe);
  outcome.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return outcome;
}

// Single quotes for the shell (GCC 12 warns falsely on "'" + std::string here: -Wrestrict).
inline std::string quoted(const std::filesystem::path& p) {
  std::string text(1, '\'');
  text += p.string();
  text += '\'';
  return text;
}

}  // namespace arena::testing
