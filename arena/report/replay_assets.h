// The replay page's own files (arena/report/replay/: its markup, style and script), embedded
// into the binary at build time (embed_asset.cmake), so the page needs no installed files.
#pragma once

#include <string_view>

namespace arena {

std::string_view replay_page_markup();  // replay/replay.html, the body's elements
std::string_view replay_page_style();   // replay/replay.css
std::string_view replay_page_script();  // replay/labels.js and replay/replay.js

}  // namespace arena
