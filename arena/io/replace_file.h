// The rule for an output written through a temporary file and a rename (a JUnit summary,
// standings, a merged journal): the rename replaces whatever the name points at, so it may only
// replace a regular file, or nothing. A device (`--junit /dev/null`, which as root would replace
// /dev/null itself), a symbolic link, a pipe or a folder is refused before anything is written.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace arena {

// Why `path` must not be replaced by a rename, or none when it is absent or a regular file.
std::optional<std::string> replace_problem(const std::filesystem::path& path);

}  // namespace arena
