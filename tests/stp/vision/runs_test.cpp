// Thresholding and run-length encoding (stp/vision/runs.cpp) on hand-drawn frames: runs are
// exact, background is not stored, bad frames are refused without throwing, and the encoder
// reuses its buffers across frames.
#include "stp/vision/runs.h"

#include <gtest/gtest.h>

#include <vector>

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

Runs all_runs(const RunEncoder& e) { return {e.runs().begin(), e.runs().end()}; }

TEST(RunEncoderTest, EncodesEachRowIntoRunsOfOneColourAndSkipsBackground) {
  const ColourTable table = luma_table();
  RunEncoder encoder;
  ASSERT_EQ(encoder.encode(table, luma_frame({"..ooo.yy..",  //
                                              "..........",  //
                                              "bbb......o"})),
            SegmentStatus::kOk);
  EXPECT_EQ(encoder.width_px(), 10);
  EXPECT_EQ(encoder.height_px(), 3);
  const Runs expected = {
      {2, 5, 0, kO}, {6, 8, 0, kY}, {0, 3, 2, kB}, {9, 10, 2, kO}};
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

}  // namespace
}  // namespace stp::vision
