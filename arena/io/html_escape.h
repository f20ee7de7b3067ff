// Escaping of text for XML and HTML: the one helper every page, SVG picture
// and JUnit file of the arena writes names through, so a team or play named `<b>&` shows as
// those characters and never as markup.
//
// The five predefined entities are replaced (& < > " '), which makes the result safe both as
// element text and inside an attribute value quoted with either quote. Control characters that
// XML 1.0 does not allow (below 0x20 but tab and line feed) are dropped: a parser would
// reject the whole file for one of them; carriage returns go too (a parser would turn them into
// line feeds anyway). Bytes from 0x80 up pass through, so
// UTF-8 text stays as it is.
#pragma once

#include <string>
#include <string_view>

namespace arena {

std::string xml_escaped(std::string_view text);

}  // namespace arena
