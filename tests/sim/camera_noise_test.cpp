// The camera's noise tile and per-frame noise pass (sim/camera_noise.h): the tile carries the
// configured sigmas on the right bytes of UYVY, the rows of a frame start on pixel pairs at
// distinct places in the tile and move from frame to frame, the same stream gives the same tile,
// and the pass saturates and puts the brightness jitter on Y only, identically in its SIMD body and
// its byte-by-byte tail.
#include "sim/camera_noise.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

namespace sim {
namespace {

TEST(NoiseTileTest, CarriesTheYSigmaOnYBytesAndTheChromaSigmaOnUAndV) {
  const NoiseTile tile(1280, 4.0, 3.0, wire::RandomStream(3, "yellow/camera"));
  ASSERT_EQ(tile.size(), NoiseTile::kTileBytes + 1280);
  const std::int8_t* n = tile.data();
  double sum[2] = {0, 0}, sum2[2] = {0, 0};
  for (std::size_t i = 0; i < tile.size(); ++i) {
    sum[i % 2] += n[i];
    sum2[i % 2] += n[i] * n[i];
  }
  const double count = tile.size() / 2.0;
  // Rounding to whole grey levels adds 1/12 to the variance: sqrt(16 + 1/12), sqrt(9 + 1/12).
  EXPECT_NEAR(std::sqrt(sum2[1] / count), 4.010, 0.05);
  EXPECT_NEAR(std::sqrt(sum2[0] / count), 3.014, 0.05);
  EXPECT_NEAR(sum[1] / count, 0.0, 0.05);
  EXPECT_NEAR(sum[0] / count, 0.0, 0.05);
}

TEST(NoiseTileTest, RowsOfAFrameStartOnPixelPairsAtDistinctPlacesThatMoveBetweenFrames) {
  const std::size_t row_bytes = 1280;
  const NoiseTile tile(row_bytes, 4.0, 3.0, wire::RandomStream(1, "a"));
  wire::RandomStream frames(1, "frames");
  std::size_t largest = 0;
  std::set<const std::int8_t*> first_rows;
  for (int k = 0; k < 200; ++k) {
    const std::size_t offset = tile.draw_offset(frames);
    largest = std::max(largest, offset);
    std::set<const std::int8_t*> starts;
    for (int v = 0; v < 480; ++v) {
      const std::int8_t* row = tile.row(offset, v);
      const auto at = static_cast<std::size_t>(row - tile.data());
      EXPECT_EQ(at % 4, 0u);                   // a U byte: byte roles keep
      ASSERT_LE(at + row_bytes, tile.size());  // the whole row is inside the tile
      starts.insert(row);
    }
    EXPECT_EQ(starts.size(), 480u) << "no two rows of a frame share their noise";
    first_rows.insert(tile.row(offset, 0));
  }
  EXPECT_GT(largest, NoiseTile::kTileBytes * 9 / 10);  // the whole tile is used
  EXPECT_GT(first_rows.size(), 190u);                  // and frames differ
}

TEST(NoiseTileTest, SameStreamGivesTheSameTileAndAnotherSeedDoesNot) {
  const NoiseTile a(4096, 4.0, 3.0, wire::RandomStream(5, "yellow/camera"));
  const NoiseTile b(4096, 4.0, 3.0, wire::RandomStream(5, "yellow/camera"));
  const NoiseTile c(4096, 4.0, 3.0, wire::RandomStream(6, "yellow/camera"));
  const std::size_t n = a.size();
  EXPECT_EQ(std::vector<std::int8_t>(a.data(), a.data() + n),
            std::vector<std::int8_t>(b.data(), b.data() + n));
  EXPECT_NE(std::vector<std::int8_t>(a.data(), a.data() + n),
            std::vector<std::int8_t>(c.data(), c.data() + n));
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
