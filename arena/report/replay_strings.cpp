// The replay page's string table; see replay_strings.h.
#include "arena/report/replay_strings.h"

namespace arena {

std::int32_t ReplayStrings::index(std::string_view text) {
  const auto found = indices_.find(text);
  if (found != indices_.end()) return found->second;
  const auto i = static_cast<std::int32_t>(texts_.size());
  texts_.emplace_back(text);
  indices_.emplace(std::string(text), i);
  return i;
}

}  // namespace arena
