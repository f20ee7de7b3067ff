// The two teams are named by the colour of their centre markers (paper, section 2.2.1).
#pragma once

#include <string_view>

namespace sim::wire {

enum class TeamColour { kYellow, kBlue };

inline constexpr TeamColour kBothTeams[] = {TeamColour::kYellow, TeamColour::kBlue};

constexpr TeamColour opponent(TeamColour c) {
  return c == TeamColour::kYellow ? TeamColour::kBlue : TeamColour::kYellow;
}
constexpr std::string_view to_string(TeamColour c) {
  return c == TeamColour::kYellow ? "yellow" : "blue";
}
constexpr int index(TeamColour c) {
  return c == TeamColour::kYellow ? 0 : 1;
}

}  // namespace sim::wire
