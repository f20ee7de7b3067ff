// Writes 8-bit RGB images as PNG files, for `arena frame` (what a team's camera saw): the
// PNG specification's chunks (ISO/IEC 15948), with the image rows filtered (Sub) and deflated
// and the chunks' CRC-32 computed by zlib.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sim/wire/camera_frame.h"

namespace arena {

struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3, row-major
};

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb&) const = default;
};

// BT.601 conversion of one pixel (full-range Y, U and V centred on 128).
Rgb yuv_to_rgb(int y, int u, int v);
// The same for a whole UYVY camera frame.
RgbImage to_rgb(const sim::wire::CameraFrame& frame);

// False (with `error` set) when the file cannot be written.
bool write_png(const std::string& path, const RgbImage& image, std::string& error);

}  // namespace arena
