// PNG output; see png_writer.h.
#include "arena/io/png_writer.h"

#include <algorithm>
#include <array>
#include <fstream>

namespace arena {

namespace {

std::uint32_t crc32(const std::uint8_t* data, size_t n, std::uint32_t crc = 0) {
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xedb88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  crc = ~crc;
  for (size_t i = 0; i < n; ++i) crc = table[(crc ^ data[i]) & 0xff] ^ (crc >> 8);
  return ~crc;
}

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<std::uint8_t>(v >> s));
}

void put_chunk(std::vector<std::uint8_t>& out, const char* type,
               const std::vector<std::uint8_t>& data) {
  put_u32(out, static_cast<std::uint32_t>(data.size()));
  std::vector<std::uint8_t> body(type, type + 4);
  body.insert(body.end(), data.begin(), data.end());
  out.insert(out.end(), body.begin(), body.end());
  put_u32(out, crc32(body.data(), body.size()));
}

// A zlib stream of stored deflate blocks (at most 65535 bytes each).
std::vector<std::uint8_t> zlib_stored(const std::vector<std::uint8_t>& raw) {
  std::vector<std::uint8_t> z{0x78, 0x01};
  size_t pos = 0;
  do {
    const size_t len = std::min<size_t>(65535, raw.size() - pos);
    const bool last = pos + len == raw.size();
    z.push_back(last ? 1 : 0);
    z.push_back(static_cast<std::uint8_t>(len & 0xff));
    z.push_back(static_cast<std::uint8_t>(len >> 8));
    z.push_back(static_cast<std::uint8_t>(~len & 0xff));
    z.push_back(static_cast<std::uint8_t>((~len >> 8) & 0xff));
    z.insert(z.end(), raw.begin() + pos, raw.begin() + pos + len);
    pos += len;
  } while (pos < raw.size());
  std::uint32_t a = 1, b = 0;
  for (std::uint8_t byte : raw) {
    a = (a + byte) % 65521;
    b = (b + a) % 65521;
  }
  put_u32(z, (b << 16) | a);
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
    raw.push_back(0);  // filter type: none
    const auto* line = &image.rgb[static_cast<size_t>(row) * image.width * 3];
    raw.insert(raw.end(), line, line + image.width * 3);
  }
  std::vector<std::uint8_t> png{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::vector<std::uint8_t> header;
  put_u32(header, static_cast<std::uint32_t>(image.width));
  put_u32(header, static_cast<std::uint32_t>(image.height));
  header.insert(header.end(), {8, 2, 0, 0, 0});  // 8-bit RGB, deflate, no filter, no interlace
  put_chunk(png, "IHDR", header);
  put_chunk(png, "IDAT", zlib_stored(raw));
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
