// A match log read as the replay page's columns (replay_columns.h), line by line: the header
// (log_header.h), then every frame line appended to the columns, which are handed on and
// cleared every `chunk_frames` frames, so memory stays flat in the length of the match (one
// line and one chunk of integers are held, never the log's JSON). Versions 1 to 4 are read
// (docs/log-format.md): what an older version lacks (beliefs, robot reports, plays) is simply
// absent. Frame lines are parsed with simdjson, the header with the arena's own JSON reader.
//
// Readers of the log ignore keys they do not know; a missing or mistyped key the page needs is
// an InputError naming the file, the line and the key ("LOG:5: key 'robots[0].x': missing"), as
// is a line that is not JSON or not a frame line.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>

#include "arena/report/log_header.h"
#include "arena/report/replay_columns.h"
#include "arena/report/replay_strings.h"

namespace arena {

struct ReplayLogHandlers {
  std::function<void(const LogHeader&)> header;
  std::function<void(const ReplayColumns&)> chunk;  // at least one frame
};

// Throws InputError. Returns the number of frame lines read.
std::size_t read_replay_log(const std::filesystem::path& log, std::size_t chunk_frames,
                            ReplayStrings& strings, const ReplayLogHandlers& handlers);

}  // namespace arena
