// One frame line of a match log read back into a field picture (`arena render LOG --frame K`):
// the header line gives the field, robot and ball sizes (its resolved config) and the
// scenario's name and seed; frame line K (0-based, counting the lines after the header) gives
// the true ball and robots and, for each acting team, each robot's tactic, skill, path, aim and
// target (docs/log-format.md, versions 2 and 3; a version 2 log has no robot reports).
//
// Only the header and line K are parsed, so a frame of a long log is found fast. Readers of
// the log ignore keys they do not know (the format's rule), so nothing here is strict about
// extra keys; a missing or mistyped key is an InputError naming the file, the line and the key
// ("LOG:5: key 'robots[0].x': missing (this key is required)"), as is a line that is not JSON
// ("LOG:5:12: syntax error ...") and a K out of range.
#pragma once

#include <cstdint>
#include <filesystem>

#include "arena/io/json_reader.h"
#include "arena/report/field_svg.h"

namespace arena {

Result<FieldPicture> read_log_frame(const std::filesystem::path& log, std::int64_t frame);

}  // namespace arena
