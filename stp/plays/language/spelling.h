// Text helpers shared by the play-language parsers (tactic_line.h, play_parser.h): case folding,
// the "did you mean" suggestion by edit distance, and the one number format the canonical texts
// print, so that every message and every printed play looks alike.
#pragma once

#include <span>
#include <string>
#include <string_view>

namespace stp::plays {

std::string to_lower(std::string_view s);
std::string to_upper(std::string_view s);
// Levenshtein distance (insertions, deletions, substitutions of one character).
std::size_t edit_distance(std::string_view a, std::string_view b);
// The name nearest to `word`, the first on a tie; empty for no names.
std::string nearest_name(std::string_view word, std::span<const std::string_view> names);
// Up to ten significant digits, no "-0": what a value read from text prints back as.
std::string format_number(double v);

}  // namespace stp::plays
