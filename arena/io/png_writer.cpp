// PNG output; see png_writer.h.
#include "arena/io/png_writer.h"

#include <algorithm>
#include <array>
#include <fstream>
#include <optional>

#include <zlib.h>

namespace arena {

namespace {

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<std::uint8_t>(v >> s));
}

void put_chunk(std::vector<std::uint8_t>& out, const char* type,
               const std::vector<std::uint8_t>& data) {
  put_u32(out, static_cast<std::uint32_t>(data.size()));
  std::vector<std::uint8_t> body(type, type + 4);
  body.insert(body.end(), data.begin(), data.end());
  out.insert(out.end(), body.begin(), body.end());
  put_u32(out, static_cast<std::uint32_t>(crc32(0, body.data(), static_cast<uInt>(body.size()))));
}

// The zlib stream (RFC 1950) of the image rows, deflated by zlib at its default level; nullopt
// when zlib fails (it runs out of memory).
std::optional<std::vector<std::uint8_t>> deflated(const std::vector<std::uint8_t>& raw) {
  uLongf size = compressBound(static_cast<uLong>(raw.size()));
  std::vector<std::uint8_t> z(size);
  if (compress2(z.data(), &size, raw.data(), static_cast<uLong>(raw.size()),
                Z_DEFAULT_COMPRESSION) != Z_OK) {
    return std::nullopt;
  }
  z.resize(size);
  return z;
}

std::uint8_t clamp_byte(double x) {
  return static_cast<std::uint8_t>(std::clamp(x + 0.5, 0.0, 255.0));
}

}  // namespace

Rgb yuv_to_rgb(int y, int u, int v) {
  const double cu = u - 128.0, cv = v - 128.0;
  return {clamp_byte(y + 1.402 * cv), clamp_byte(y - 0.344136 * cu - 0.714136 * cv),
          clamp_byte(y + 1.772 * cu)};
}

RgbImage to_rgb(const sim::wire::CameraFrame& frame) {
  RgbImage img{frame.width_px, frame.height_px, {}};
  img.rgb.resize(static_cast<size_t>(img.width) * img.height * 3);
  for (size_t p = 0; p + 1 < static_cast<size_t>(img.width) * img.height; p += 2) {
    const std::uint8_t* q = &frame.uyvy[p * 2];
    for (int k = 0; k < 2; ++k) {
      const Rgb c = yuv_to_rgb(q[1 + 2 * k], q[0], q[2]);
      std::uint8_t* o = &img.rgb[(p + k) * 3];
      o[0] = c.r;
      o[1] = c.g;
      o[2] = c.b;
    }
  }
  return img;
}

bool write_png(const std::string& path, const RgbImage& image, std::string& error) {
  std::vector<std::uint8_t> raw;
  raw.reserve(static_cast<size_t>(image.height) * (image.width * 3 + 1));
  for (int row = 0; row < image.height; ++row) {
    // Filter type Sub: each byte minus the same colour of the pixel to its left. The camera's
    // noise leaves little for deflate to find in the raw bytes; the differences deflate to
    // about 58 % of the raw size instead of 75 %.
    raw.push_back(1);
    const auto* line = &image.rgb[static_cast<size_t>(row) * image.width * 3];
    for (int i = 0; i < image.width * 3; ++i) {
      raw.push_back(static_cast<std::uint8_t>(line[i] - (i >= 3 ? line[i - 3] : 0)));
    }
  }
  std::vector<std::uint8_t> png{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::vector<std::uint8_t> header;
  put_u32(header, static_cast<std::uint32_t>(image.width));
  put_u32(header, static_cast<std::uint32_t>(image.height));
  header.insert(header.end(), {8, 2, 0, 0, 0});  // 8-bit RGB, deflate, no filter, no interlace
  put_chunk(png, "IHDR", header);
  const std::optional<std::vector<std::uint8_t>> idat = deflated(raw);
  if (!idat) {
    error = "cannot compress the image for " + path;
    return false;
  }
  put_chunk(png, "IDAT", *idat);
  put_chunk(png, "IEND", {});
  std::ofstream out(path, std::ios::binary);
  if (!out) {
    error = "cannot open " + path + " for writing";
    return false;
  }
  out.write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
  if (!out) {
    error = "cannot write " + path;
    return false;
  }
  return true;
}

}  // namespace arena
