// Which outputs a rename may replace; see replace_file.h.
#include "arena/io/replace_file.h"

namespace arena {

std::optional<std::string> replace_problem(const std::filesystem::path& path) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::symlink_status(path, ec);
  if (status.type() == std::filesystem::file_type::not_found) return std::nullopt;
  if (ec) return "cannot check the output (" + ec.message() + ")";
  if (std::filesystem::is_regular_file(status)) return std::nullopt;
  return std::string(std::filesystem::is_symlink(status) ? "is a symbolic link"
                     : std::filesystem::is_directory(status)
                         ? "is a directory"
                         : "is not a regular file (a device, a pipe or a socket)") +
         "; it is written through a temporary file renamed over it, so it must be a regular file "
         "or absent";
}

}  // namespace arena
