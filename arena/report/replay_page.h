// The replay page of a match log (`arena view`, docs/replay-page.md): one self-contained HTML
// file (no network, works from file://) with the page's style and script, embedded in the
// binary at build time from arena/report/replay/, and the log's frames as compact columns of
// integers (replay_columns.h) with a string table (replay_strings.h).
//
// The page is written while the log is read: the header and one chunk of frames at a time, so
// memory stays flat in the match length. The browser joins the chunks when the page opens.
#pragma once

#include <cstddef>
#include <filesystem>
#include <ostream>

#include "arena/io/json_reader.h"

namespace arena {

// Frames per chunk of the page's data: a minute of play at 30 Hz.
inline constexpr std::size_t kReplayChunkFrames = 1800;

// Writes the page of `log` to `out`; returns the number of frames. Throws InputError for a log
// that cannot be read (naming the file, line and key).
std::size_t write_replay_page(const std::filesystem::path& log, std::ostream& out);

// Writes the page into `page` (through `page`.part, renamed when complete, so that no reader
// sees half a page); the number of frames, or the error.
Result<std::size_t> write_replay_page_file(const std::filesystem::path& log,
                                           const std::filesystem::path& page);

// Where `arena view` writes the page of `log` by default: DIR/view.html for DIR/log.jsonl or
// DIR/log.jsonl.zst (a match or scenario folder), else the log's name with .html for .jsonl or
// .jsonl.zst (a tournament's logs/3-a-vs-b-seed1.jsonl.zst gives logs/3-a-vs-b-seed1.html).
std::filesystem::path replay_page_path(const std::filesystem::path& log);

}  // namespace arena
