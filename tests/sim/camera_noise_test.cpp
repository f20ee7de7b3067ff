// The camera's noise tile and per-frame noise pass (sim/camera_noise.h): the tile carries the
// configured sigmas on the right bytes of UYVY, each frame's window starts on a pixel pair
// within the pad, the same stream gives the same tile, and the pass saturates and puts the
// brightness jitter on Y only, identically in its SIMD body and its byte-by-byte tail.
#include "sim/camera_noise.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace sim {
namespace {

TEST(NoiseTileTest, CarriesTheYSigmaOnYBytesAndTheChromaSigmaOnUAndV) {
  const std::size_t bytes = 640 * 480 * 2;
  const NoiseTile tile(bytes, 4.0, 3.0, wire::RandomStream(3, "yellow/camera"));
  const std::int8_t* n = tile.window(0);
  double sum[2] = {0, 0}, sum2[2] = {0, 0};
  for (std::size_t i = 0; i < bytes; ++i) {
    sum[i % 2] += n[i];
    sum2[i % 2] += n[i] * n[i];
  }
  const double count = bytes / 2.0;
  // Rounding to whole grey levels adds 1/12 to the variance: sqrt(16 + 1/12), sqrt(9 + 1/12).
  EXPECT_NEAR(std::sqrt(sum2[1] / count), 4.010, 0.03);
  EXPECT_NEAR(std::sqrt(sum2[0] / count), 3.014, 0.03);
  EXPECT_NEAR(sum[1] / count, 0.0, 0.03);
  EXPECT_NEAR(sum[0] / count, 0.0, 0.03);
}

TEST(NoiseTileTest, WindowsStartOnAPixelPairWithinThePad) {
  const NoiseTile tile(1024, 4.0, 3.0, wire::RandomStream(1, "a"));
  wire::RandomStream frames(1, "frames");
  std::size_t largest = 0;
  for (int k = 0; k < 2000; ++k) {
    const std::size_t offset = tile.draw_offset(frames);
    EXPECT_EQ(offset % 4, 0u);
    ASSERT_LT(offset, NoiseTile::kPadBytes);
    largest = std::max(largest, offset);
  }
  EXPECT_GT(largest, NoiseTile::kPadBytes * 9 / 10);  // the whole pad is used
}

TEST(NoiseTileTest, SameStreamGivesTheSameTileAndAnotherSeedDoesNot) {
  const NoiseTile a(4096, 4.0, 3.0, wire::RandomStream(5, "yellow/camera"));
  const NoiseTile b(4096, 4.0, 3.0, wire::RandomStream(5, "yellow/camera"));
  const NoiseTile c(4096, 4.0, 3.0, wire::RandomStream(6, "yellow/camera"));
  const std::size_t n = 4096 + NoiseTile::kPadBytes;
  EXPECT_EQ(std::vector<std::int8_t>(a.window(0), a.window(0) + n),
            std::vector<std::int8_t>(b.window(0), b.window(0) + n));
  EXPECT_NE(std::vector<std::int8_t>(a.window(0), a.window(0) + n),
            std::vector<std::int8_t>(c.window(0), c.window(0) + n));
}

TEST(AddNoiseTest, SaturatesAndPutsTheJitterOnYBytesOnly) {
  // 37 bytes: two 16-byte blocks and a 5-byte tail, all with the pattern of one UYVY pair:
  // U 0 - 10 -> 0, Y 250 + 10 -> 255, V 128 + 3 -> 131, Y 5 - 3 -> 2, then jitter on Y.
  constexpr std::size_t n = 37;
  const std::uint8_t bg_pair[4] = {0, 250, 128, 5};
  const std::int8_t noise_pair[4] = {-10, 10, 3, -3};
  std::vector<std::uint8_t> bg(n), out(n);
  std::vector<std::int8_t> noise(n);
  for (std::size_t i = 0; i < n; ++i) bg[i] = bg_pair[i % 4], noise[i] = noise_pair[i % 4];
  const int plus[4] = {0, 255, 131, 6};   // jitter +4: Y 2 -> 6, Y 255 stays
  const int minus[4] = {0, 249, 131, 0};  // jitter -6: Y 255 -> 249, Y 2 -> 0
  add_noise(bg.data(), noise.data(), n, 4, out.data());
  for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(out[i], plus[i % 4]) << "byte " << i;
  add_noise(bg.data(), noise.data(), n, -6, out.data());
  for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(out[i], minus[i % 4]) << "byte " << i;
}

}  // namespace
}  // namespace sim
