// A subcommand of the `arena` program (main.cpp) and what the subcommands share: each file of
// cli/ registers one subcommand with its own options and gives back how to run it once the
// command line is parsed; bad input ends with "arena: error: ..." on stderr and exit code 2.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

namespace arena::cli {

inline constexpr int kExitBadInput = 2;
inline constexpr int kExitInternal = 1;

struct Command {
  CLI::App* app = nullptr;   // the subcommand, parsed() when it was given
  std::function<int()> run;  // runs it with the parsed options; the exit code
};

// Prints "arena: error: MESSAGE" to stderr; kExitBadInput.
int bad_input(const std::string& message);

// A --seed option read as text: CLI11 would wrap "-1" around to 2^64 - 1 and saturate
// overflows, so the value is parsed by read().
class SeedOption {
 public:
  SeedOption(CLI::App& command, const std::string& description);
  SeedOption(const SeedOption&) = delete;  // the option writes into text_
  SeedOption& operator=(const SeedOption&) = delete;
  // Parses the text into `seed` when the option was given (else leaves it); false, after
  // printing the error, for a value that is not an integer from 0 to 2^64 - 1.
  bool read(std::optional<std::uint64_t>& seed) const;

 private:
  std::string text_;
  CLI::Option* option_ = nullptr;
};

}  // namespace arena::cli
