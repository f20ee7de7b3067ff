// The camera's sensor noise without a random draw per pixel (issue 3): a tile of signed
// Gaussian bytes a little longer than a frame, drawn once per camera from its own stream, with
// the Y sigma on the Y bytes and the chroma sigma on the U and V bytes of UYVY. Each frame reads
// the tile from a fresh random offset, a multiple of 4 so that byte roles keep, so every pixel
// of a frame gets its own sample of the configured distribution and the pattern moves from
// frame to frame; only the offset is drawn per frame.
//
// The per-frame pass (add_noise) is the one full-frame pass of the renderer: cached background
// plus noise plus the frame's brightness jitter on Y, saturated, 16 bytes at a time with SSE2
// (every x86-64 has it) and the same integer arithmetic byte by byte elsewhere, so the image is
// identical either way. Header only: sim/CMakeLists.txt lists its sources by name.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "sim/wire/random_stream.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace sim {

class NoiseTile {
 public:
  static constexpr std::size_t kPadBytes = 1 << 16;  // room for the random offset
  static constexpr int kLimit = 100;                 // grey levels; far beyond 4 sigma

  NoiseTile() = default;
  // Draws the tile from a copy of `stream`: the tile is fixed per camera.
  NoiseTile(std::size_t frame_bytes, double y_sigma, double uv_sigma, wire::RandomStream stream)
      : tile_(frame_bytes + kPadBytes) {
    for (std::size_t i = 0; i < tile_.size(); ++i) {
      const double sigma = (i % 2 == 1) ? y_sigma : uv_sigma;  // UYVY: odd bytes are Y
      const long n = std::clamp(std::lround(stream.normal() * sigma), -long{kLimit}, long{kLimit});
      tile_[i] = static_cast<std::int8_t>(n);
    }
  }

  // A frame's window into the tile, from a draw of the frame's stream.
  std::size_t draw_offset(wire::RandomStream& stream) const {
    return 4 * static_cast<std::size_t>(stream.below(kPadBytes / 4));
  }
  // The frame's noise, byte for byte, from `offset`.
  const std::int8_t* window(std::size_t offset) const { return tile_.data() + offset; }

 private:
  std::vector<std::int8_t> tile_;
};

// out = clamp(clamp(background + noise) + jitter on the Y bytes) for a whole UYVY frame of `n`
// bytes; jitter is clamped to +-127 grey levels.
inline void add_noise(const std::uint8_t* background, const std::int8_t* noise, std::size_t n,
                      int jitter, std::uint8_t* out) {
  const int j = std::clamp(jitter, -127, 127);
  std::size_t i = 0;
#if defined(__SSE2__)
  // Bytes biased by -128 are signed, so one saturating signed add clamps the sum to 0..255.
  const __m128i bias = _mm_set1_epi8(static_cast<char>(0x80));
  const __m128i jit = _mm_set1_epi16(static_cast<short>(static_cast<std::uint16_t>(j) << 8));
  for (; i + 16 <= n; i += 16) {
    __m128i x =
        _mm_xor_si128(_mm_loadu_si128(reinterpret_cast<const __m128i*>(background + i)), bias);
    x = _mm_adds_epi8(x, _mm_loadu_si128(reinterpret_cast<const __m128i*>(noise + i)));
    x = _mm_adds_epi8(x, jit);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + i), _mm_xor_si128(x, bias));
  }
#endif
  for (; i < n; ++i) {
    int x = std::clamp(background[i] + noise[i], 0, 255);
    if (i & 1) x = std::clamp(x + j, 0, 255);
    out[i] = static_cast<std::uint8_t>(x);
  }
}

}  // namespace sim
