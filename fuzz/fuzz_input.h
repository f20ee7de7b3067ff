// What every fuzz target shares (libFuzzer, scripts/fuzz): the input as text, and a file holding
// it for the readers that take a path. A reader may reject any input with arena::InputError (or
// a parse result with errors): that is the behaviour under test. Any other exception, a crash, a
// hang or a sanitizer report is a finding.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace fuzz {

inline std::string_view text_of(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// The input written to a file of its own (one per process, in memory when /dev/shm exists).
inline std::filesystem::path as_file(std::string_view text, const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::exists("/dev/shm") ? "/dev/shm" : std::filesystem::temp_directory_path();
  const std::filesystem::path folder = dir / ("stp-arena-fuzz-" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  const std::filesystem::path path = folder / name;
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(text.data(), static_cast<long>(text.size()));
  return path;
}

}  // namespace fuzz
