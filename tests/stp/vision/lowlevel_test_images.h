// Small hand-drawn UYVY images for the CMVision low-level tests (runs_test.cpp,
// regions_test.cpp). A picture is a list of equal-length rows of characters, one per pixel.
//
// In a UYVY pair the two pixels share their chroma, so a test that wants pixel-exact shapes
// cannot paint the real colours pixel by pixel. The "luma" table below classifies by Y alone
// (U and V are left at 128), which lets every pixel carry its own class.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sim/wire/camera_frame.h"
#include "stp/vision/colour_table.h"
#include "stp/vision/colour_thresholds.h"

namespace stp::vision::test_images {

// '.' background, 'o' orange, 'y' yellow, 'b' blue: each a band of Y.
inline ColourTable luma_table() {
  using sim::wire::Paint;
  const auto band = [](Paint p, std::uint8_t lo, std::uint8_t hi) {
    return ColourThreshold{.paint = p,
                           .shape = ThresholdShape::kBox,
                           .box = {.y_min = lo, .y_max = hi},
                           .ellipsoid = {}};
  };
  ColourThresholds t;
  t.classes = {band(Paint::kOrange, 64, 127), band(Paint::kYellow, 128, 191),
               band(Paint::kBlue, 192, 255)};
  return ColourTable(t);
}

inline std::uint8_t luma_of(char c) {
  switch (c) {
    case 'o':
      return 96;
    case 'y':
      return 160;
    case 'b':
      return 224;
    default:
      return 16;
  }
}

inline sim::wire::CameraFrame luma_frame(const std::vector<std::string>& rows) {
  sim::wire::CameraFrame f;
  f.height_px = static_cast<int>(rows.size());
  f.width_px = rows.empty() ? 0 : static_cast<int>(rows[0].size());
  for (const std::string& row : rows) {
    for (std::size_t x = 0; x + 1 < row.size(); x += 2) {
      f.uyvy.insert(f.uyvy.end(), {128, luma_of(row[x]), 128, luma_of(row[x + 1])});
    }
  }
  return f;
}

}  // namespace stp::vision::test_images
