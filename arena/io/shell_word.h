// Words for a POSIX shell, for the replay commands the arena prints and writes into its reports
// (arena match lines that reproduce a match from its seed and config).
#pragma once

#include <string>

namespace arena {

// As it is when made of letters, digits and / . _ - + only, otherwise in single quotes (a quote
// inside written '\'').
std::string shell_word(const std::string& text);

}  // namespace arena
