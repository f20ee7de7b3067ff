// Thresholding and run-length encoding (stp/vision/runs.cpp) on hand-drawn frames: runs are
// exact, background is not stored, bad frames are refused without throwing, and the encoder
// reuses its buffers across frames.
#include "stp/vision/runs.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "sim/wire/random_stream.h"

#include "stp/vision/colour_thresholds.h"
#include "tests/stp/vision/lowlevel_test_images.h"

namespace stp::vision {
namespace {

using sim::wire::Paint;
using test_images::luma_frame;
using test_images::luma_table;

const ColourClass kO = colour_class(Paint::kOrange);
const ColourClass kY = colour_class(Paint::kYellow);
const ColourClass kB = colour_class(Paint::kBlue);

// Inside a TEST body the name Run is GoogleTest's Test::Run, so the tests say Runs.
using Runs = std::vector<Run>;

Runs all_runs(const RunEncoder& e) {
  return {e.runs().begin(), e.runs().end()};
}

TEST(RunEncoderTest, EncodesEachRowIntoRunsOfOneColourAndSkipsBackground) {
  const ColourTable table = luma_table();
  RunEncoder encoder;
  ASSERT_EQ(encoder.encode(table, luma_frame({"..ooo.yy..",  //
                                              "..........",  //
                                              "bbb......o"})),
            SegmentStatus::kOk);
  EXPECT_EQ(encoder.width_px(), 10);
  EXPECT_EQ(encoder.height_px(), 3);
  const Runs expected = {{2, 5, 0, kO}, {6, 8, 0, kY}, {0, 3, 2, kB}, {9, 10, 2, kO}};
  EXPECT_EQ(all_runs(encoder), expected);
  EXPECT_EQ(encoder.row(0).size(), 2u);
  EXPECT_TRUE(encoder.row(1).empty());
  EXPECT_EQ(encoder.row(2).size(), 2u);
  EXPECT_EQ(encoder.row_begin(3), 4u);
}

TEST(RunEncoderTest, TouchingColoursGiveSeparateRunsInsideAPixelPair) {
  const ColourTable table = luma_table();
  RunEncoder encoder;
  ASSERT_EQ(encoder.encode(table, luma_frame({"oyyb.o"})), SegmentStatus::kOk);
  const Runs expected = {{0, 1, 0, kO}, {1, 3, 0, kY}, {3, 4, 0, kB}, {5, 6, 0, kO}};
  EXPECT_EQ(all_runs(encoder), expected);
}

TEST(RunEncoderTest, AlternatingPixelsFillARowWithOnePixelRuns) {
  const ColourTable table = luma_table();
  std::string row;
  for (int i = 0; i < 64; ++i) row += i % 2 ? 'y' : 'o';
  RunEncoder encoder;
  ASSERT_EQ(encoder.encode(table, luma_frame({row, row, row})), SegmentStatus::kOk);
  ASSERT_EQ(encoder.runs().size(), 3u * 64u);
  for (const auto& r : encoder.runs()) EXPECT_EQ(r.width_px(), 1);
  EXPECT_EQ(encoder.runs().back(), (Runs::value_type{63, 64, 2, kY}));
}

TEST(RunEncoderTest, BadFramesAreRefusedAndLeaveNoRuns) {
  const ColourTable table = luma_table();
  RunEncoder encoder;
  ASSERT_EQ(encoder.encode(table, luma_frame({"oooo"})), SegmentStatus::kOk);
  ASSERT_EQ(encoder.runs().size(), 1u);

  sim::wire::CameraFrame odd_width = luma_frame({"oooo"});
  odd_width.width_px = 3;
  EXPECT_EQ(encoder.encode(table, odd_width), SegmentStatus::kBadFrame);
  EXPECT_TRUE(encoder.runs().empty());
  EXPECT_EQ(encoder.height_px(), 0);

  sim::wire::CameraFrame short_data = luma_frame({"oooo", "oooo"});
  short_data.uyvy.pop_back();
  EXPECT_EQ(encoder.encode(table, short_data), SegmentStatus::kBadFrame);

  sim::wire::CameraFrame empty;
  empty.width_px = 0;
  empty.height_px = 0;
  EXPECT_EQ(encoder.encode(table, empty), SegmentStatus::kBadFrame);
}

TEST(RunEncoderTest, ANewFrameReplacesTheRunsOfTheLastOne) {
  const ColourTable table = luma_table();
  RunEncoder encoder;
  ASSERT_EQ(encoder.encode(table, luma_frame({"oyoyoyoy", "oyoyoyoy"})), SegmentStatus::kOk);
  ASSERT_EQ(encoder.runs().size(), 16u);
  ASSERT_EQ(encoder.encode(table, luma_frame({"..bb"})), SegmentStatus::kOk);
  const Runs expected = {{2, 4, 0, kB}};
  EXPECT_EQ(all_runs(encoder), expected);
}

// The real colours through the default table: each pixel pair carries one paint.
TEST(RunEncoderTest, DefaultTableFindsPaintedPairsOnCarpet) {
  const ColourTable table(default_colour_thresholds());
  struct Yuv {
    std::uint8_t y, u, v;
  };
  const Yuv carpet{87, 102, 95}, orange{135, 52, 214}, black{30, 128, 128}, blue{69, 213, 100};
  const std::vector<Yuv> pairs = {carpet, orange, orange, carpet, black, blue, black, carpet};
  sim::wire::CameraFrame f;
  f.width_px = 16;
  f.height_px = 1;
  for (const Yuv& p : pairs) f.uyvy.insert(f.uyvy.end(), {p.u, p.y, p.v, p.y});
  RunEncoder encoder;
  ASSERT_EQ(encoder.encode(table, f), SegmentStatus::kOk);
  const Runs expected = {{2, 6, 0, kO}, {10, 12, 0, kB}};
  EXPECT_EQ(all_runs(encoder), expected);
}

// The reference: classify every pixel on its own, then cut each row into runs.
Runs reference_runs(const ColourTable& table, const sim::wire::CameraFrame& f) {
  Runs out;
  for (int y = 0; y < f.height_px; ++y) {
    ColourClass open = kNoColour;
    int begin = 0;
    for (int x = 0; x <= f.width_px; ++x) {
      ColourClass c = kNoColour;
      if (x < f.width_px) {
        const std::uint8_t* pair =
            &f.uyvy[static_cast<std::size_t>((y * f.width_px + x / 2 * 2) * 2)];
        c = table.classify(pair[x % 2 ? 3 : 1], pair[0], pair[2]);
      }
      if (c == open) continue;
      if (open != kNoColour) out.push_back({begin, x, y, open});
      open = c;
      begin = x;
    }
  }
  return out;
}

// Frames of noisy paints in random patches, with edges between them at every alignment to
// the encoder's 8-pixel blocks, and patches of arbitrary bytes.
sim::wire::CameraFrame random_frame(sim::wire::RandomStream& rng, int width, int height) {
  struct Yuv {
    double y, u, v;
  };
  const std::vector<Yuv> paints = {{87, 102, 95},  {87, 102, 95},   {87, 102, 95},  {90, 128, 128},
                                   {30, 128, 128}, {230, 128, 128}, {135, 52, 214}, {204, 30, 153},
                                   {69, 213, 100}, {144, 148, 207}, {186, 68, 81},  {156, 170, 46}};
  const auto level = [](double v) {
    return static_cast<std::uint8_t>(std::clamp(std::round(v), 0.0, 255.0));
  };
  sim::wire::CameraFrame f;
  f.width_px = width;
  f.height_px = height;
  for (int y = 0; y < height; ++y) {
    int x = 0;
    while (x < width) {
      const int len = 2 * (1 + static_cast<int>(rng.below(12)));
      const bool arbitrary = rng.bernoulli(0.05);
      const Yuv p = paints[rng.below(paints.size())];
      for (int k = 0; k < len && x < width; k += 2, x += 2) {
        if (arbitrary) {
          for (int b = 0; b < 4; ++b) f.uyvy.push_back(static_cast<std::uint8_t>(rng.below(256)));
          continue;
        }
        f.uyvy.insert(f.uyvy.end(), {level(p.u + rng.normal(0, 3)), level(p.y + rng.normal(0, 4)),
                                     level(p.v + rng.normal(0, 3)), level(p.y + rng.normal(0, 4))});
      }
    }
  }
  return f;
}

// The uniform boxes only let the encoder pass over pixels; whatever they are, the runs must
// be those of classifying every pixel. Tables with the default boxes, without background
// hints, with hints partly inside a colour (one box per hint), with an ellipsoid, and empty.
TEST(RunEncoderTest, RandomFramesGiveTheRunsOfPixelByPixelClassification) {
  ColourThresholds no_hints = default_colour_thresholds();
  no_hints.background_hints.clear();
  ColourThresholds hint_in_a_colour = default_colour_thresholds();
  hint_in_a_colour.background_hints = {
      {.y = 135, .u = 52, .v = 214}, {.y = 87, .u = 102, .v = 95}, {.y = 250, .u = 250, .v = 250}};
  ColourThresholds ellipsoid = default_colour_thresholds();
  ellipsoid.classes[0].shape = ThresholdShape::kEllipsoid;
  ellipsoid.classes[0].ellipsoid = {
      .y = 135, .u = 52, .v = 214, .y_radius = 60, .u_radius = 25, .v_radius = 25};
  const std::vector<ColourTable> tables = {ColourTable(default_colour_thresholds()),
                                           ColourTable(no_hints), ColourTable(hint_in_a_colour),
                                           ColourTable(ellipsoid), ColourTable()};
  EXPECT_EQ(tables[0].uniform_boxes(kNoColour).size(), 1u);
  EXPECT_TRUE(tables[1].uniform_boxes(kNoColour).empty());
  EXPECT_EQ(tables[2].uniform_boxes(kNoColour).size(), 2u);
  sim::wire::RandomStream rng(11, "runs_test");
  RunEncoder encoder;
  for (int trial = 0; trial < 100; ++trial) {
    const int width = 2 * (1 + static_cast<int>(rng.below(60)));
    const int height = 1 + static_cast<int>(rng.below(8));
    const sim::wire::CameraFrame f = random_frame(rng, width, height);
    for (const ColourTable& table : tables) {
      ASSERT_EQ(encoder.encode(table, f), SegmentStatus::kOk);
      ASSERT_EQ(all_runs(encoder), reference_runs(table, f)) << "trial " << trial;
    }
  }
}

}  // namespace
}  // namespace stp::vision
