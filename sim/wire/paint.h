// The colours of the Small-Size world (paper, section 2.2.1: "everything in the SSL is color
// coded"): carpet, lines and walls, the orange ball, black robot tops, the two team colours and
// the paints teams use for their identification markers. The camera renders each paint as a
// YUV value (sim/camera.h); a team's vision maps pixels back to paints with its thresholds.
#pragma once

#include <array>
#include <optional>
#include <string_view>

namespace sim::wire {

enum class Paint : unsigned char {
  kCarpet,  // green field carpet
  kWhite,   // lines and walls
  kOrange,  // the ball
  kBlack,   // robot tops and sides
  kYellow,  // a team's centre marker
  kBlue,    // the other team's centre marker
  kPink,    // identification markers
  kLightGreen,
  kCyan,
  kFloor,  // grey floor outside the walls
};

inline constexpr int kPaintCount = 10;

inline constexpr std::array<std::string_view, kPaintCount> kPaintNames = {
    "carpet", "white", "orange", "black", "yellow", "blue", "pink", "light_green", "cyan", "floor"};

constexpr std::string_view to_string(Paint p) {
  return kPaintNames[static_cast<int>(p)];
}

constexpr std::optional<Paint> paint_from_string(std::string_view s) {
  for (int i = 0; i < kPaintCount; ++i) {
    if (kPaintNames[i] == s) return static_cast<Paint>(i);
  }
  return std::nullopt;
}

}  // namespace sim::wire
