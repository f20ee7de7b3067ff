// The replay page's string table (docs/replay-page.md): each distinct text of the log (phases,
// referee characters, tactic lines, skills, play names, event kinds and details) is written once
// and referred to by its index from the integer columns (replay_columns.h). It grows with the
// distinct texts, not with the match length.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace arena {

class ReplayStrings {
 public:
  // The index of `text`, added when new.
  std::int32_t index(std::string_view text);
  const std::vector<std::string>& texts() const { return texts_; }

 private:
  struct Hash {
    using is_transparent = void;
    std::size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
  };
  std::unordered_map<std::string, std::int32_t, Hash, std::equal_to<>> indices_;
  std::vector<std::string> texts_;
};

}  // namespace arena
