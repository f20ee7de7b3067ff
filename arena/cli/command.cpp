// What the subcommands share; see command.h.
#include "arena/cli/command.h"

#include <charconv>
#include <iostream>

namespace arena::cli {

namespace {

std::optional<std::uint64_t> parse_seed(const std::string& text) {
  std::uint64_t value = 0;
  const char* last = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), last, value);
  if (text.empty() || ec != std::errc() || ptr != last) return std::nullopt;
  return value;
}

}  // namespace

int bad_input(const std::string& message) {
  std::cerr << "arena: error: " << message << "\n";
  return kExitBadInput;
}

SeedOption::SeedOption(CLI::App& command, const std::string& description)
    : option_(command.add_option("--seed", text_, description)) {}

bool SeedOption::read(std::optional<std::uint64_t>& seed) const {
  if (option_->count() == 0) return true;
  seed = parse_seed(text_);
  if (seed) return true;
  std::cerr << "arena: error: --seed: expected an integer from 0 to 18446744073709551615, got '"
            << text_ << "'\n";
  return false;
}

}  // namespace arena::cli
