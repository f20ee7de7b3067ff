// The camera's sensor noise without a random draw per pixel (for speed): a tile of signed
// Gaussian bytes, drawn once per camera from its own stream, with the Y sigma on the Y bytes and
// the chroma sigma on the U and V bytes of UYVY. Each frame draws one offset; row v of the frame
// reads the tile from that offset plus v times a fixed step (modulo the tile), always a multiple
// of 4 so that byte roles keep. So every pixel of a frame gets its own sample of the configured
// distribution, the pattern moves from frame to frame, and only the offset is drawn per frame.
// The tile is 128 kB, not a frame's size: it stays in the caches between the frames of a match,
// where a frame-sized tile (600 kB) was read from memory at every frame.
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
  static constexpr std::size_t kTileBytes = 1 << 17;
  // Rows k apart start k * kRowStep apart: 7919 is prime, so the rows of a frame (fewer than
  // kTileBytes / 4 of them) start at distinct offsets.
  static constexpr std::size_t kRowStep = 4 * 7919;
  static constexpr int kLimit = 100;  // grey levels; far beyond 4 sigma

  NoiseTile() = default;
  // Draws the tile from a copy of `stream`: the tile is fixed per camera. `row_bytes`: the
  // bytes of one image row, read from any offset in the tile.
  NoiseTile(std::size_t row_bytes, double y_sigma, double uv_sigma, wire::RandomStream stream)
      : tile_(kTileBytes + row_bytes) {
    for (std::size_t i = 0; i < tile_.size(); ++i) {
      const double sigma = (i % 2 == 1) ? y_sigma : uv_sigma;  // UYVY: odd bytes are Y
      const long n = std::clamp(std::lround(stream.normal() * sigma), -long{kLimit}, long{kLimit});
      tile_[i] = static_cast<std::int8_t>(n);
    }
  }

  // A frame's offset into the tile, from a draw of the frame's stream.
  std::size_t draw_offset(wire::RandomStream& stream) const {
    return 4 * static_cast<std::size_t>(stream.below(kTileBytes / 4));
  }
  // The noise of row v of the frame with that offset, byte for byte.
  const std::int8_t* row(std::size_t offset, int v) const {
    return tile_.data() + (offset + static_cast<std::size_t>(v) * kRowStep) % kTileBytes;
  }
  std::size_t size() const { return tile_.size(); }
  const std::int8_t* data() const { return tile_.data(); }

 private:
  std::vector<std::int8_t> tile_;
};

// out = clamp(clamp(background + noise) + jitter on the Y bytes) for `n` bytes of UYVY (n even:
// whole pixels, starting on a U byte); jitter is clamped to +-127 grey levels.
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
