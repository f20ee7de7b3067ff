// Union-find regions (stp/vision/regions.cpp) on hand-drawn frames: shapes merge exactly as
// 4-connectivity says, areas, centroids and bounding boxes are exact, colours never merge,
// the per-colour lists are sorted by area, and random images agree with a flood fill.
#include "stp/vision/regions.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "sim/wire/random_stream.h"
#include "tests/stp/vision/lowlevel_test_images.h"

namespace stp::vision {
namespace {

using sim::wire::Paint;
using test_images::luma_frame;
using test_images::luma_table;

std::vector<Region> segment(const std::vector<std::string>& rows, Paint paint) {
  Segmenter s;
  EXPECT_EQ(s.segment(luma_table(), luma_frame(rows)), SegmentStatus::kOk);
  const auto r = s.regions(paint);
  return {r.begin(), r.end()};
}

TEST(RegionExtractorTest, AnLShapeIsOneRegionWithExactStatistics) {
  const auto regions = segment({"......",  //
                                ".o....",  //
                                ".o....",  //
                                ".ooo..",  //
                                "......"},
                               Paint::kOrange);
  ASSERT_EQ(regions.size(), 1u);
  const Region& r = regions[0];
  EXPECT_EQ(r.paint, Paint::kOrange);
  EXPECT_EQ(r.area_px, 5);
  // Pixel centres (1.5,1.5) (1.5,2.5) (1.5,3.5) (2.5,3.5) (3.5,3.5).
  EXPECT_DOUBLE_EQ(r.centroid_x_px, 10.5 / 5.0);
  EXPECT_DOUBLE_EQ(r.centroid_y_px, 14.5 / 5.0);
  EXPECT_EQ(r.x_min_px, 1);
  EXPECT_EQ(r.x_max_px, 3);
  EXPECT_EQ(r.y_min_px, 1);
  EXPECT_EQ(r.y_max_px, 3);
  EXPECT_EQ(r.width_px(), 3);
  EXPECT_EQ(r.height_px(), 3);
  EXPECT_EQ(r.first_x_px, 1);
  EXPECT_EQ(r.run_count, 3);
}

TEST(RegionExtractorTest, BlobsTouchingOnlyAtACornerStaySeparate) {
  const auto regions = segment({"oo....",  //
                                "oo....",  //
                                "..oo..",  //
                                "..oo.."},
                               Paint::kOrange);
  ASSERT_EQ(regions.size(), 2u);
  EXPECT_EQ(regions[0].area_px, 4);
  EXPECT_DOUBLE_EQ(regions[0].centroid_x_px, 1.0);
  EXPECT_DOUBLE_EQ(regions[0].centroid_y_px, 1.0);
  EXPECT_DOUBLE_EQ(regions[1].centroid_x_px, 3.0);
  EXPECT_DOUBLE_EQ(regions[1].centroid_y_px, 3.0);
}

TEST(RegionExtractorTest, AUShapeMergesItsArmsThroughTheBottom) {
  // The arms are separate regions until the last row joins them.
  const auto regions = segment({"o...o.",  //
                                "o...o.",  //
                                "o...o.",  //
                                "ooooo."},
                               Paint::kOrange);
  ASSERT_EQ(regions.size(), 1u);
  EXPECT_EQ(regions[0].area_px, 11);
  EXPECT_EQ(regions[0].x_min_px, 0);
  EXPECT_EQ(regions[0].x_max_px, 4);
  EXPECT_EQ(regions[0].y_min_px, 0);
  EXPECT_EQ(regions[0].y_max_px, 3);
  EXPECT_DOUBLE_EQ(regions[0].centroid_x_px, 2.5);
  EXPECT_EQ(regions[0].first_x_px, 0);
}

TEST(RegionExtractorTest, ACombJoinsManyTeethThroughChainsOfUnions) {
  // Teeth join pairwise at different depths, then all at the bottom.
  const auto regions = segment({"o.o.o.o.o.o.o.o.",  //
                                "ooo.ooo.ooo.ooo.",  //
                                "o...o...o...o...",  //
                                "ooooo...ooooo...",  //
                                "o.......o.......",  //
                                "ooooooooo......."},
                               Paint::kOrange);
  ASSERT_EQ(regions.size(), 1u);
  EXPECT_EQ(regions[0].area_px, 8 + 12 + 4 + 10 + 2 + 9);
}

TEST(RegionExtractorTest, ColoursNeverMergeAcrossClasses) {
  Segmenter s;
  ASSERT_EQ(s.segment(luma_table(), luma_frame({"oooyyy",  //
                                                "oooyyy",  //
                                                "bbbbbb"})),
            SegmentStatus::kOk);
  ASSERT_EQ(s.regions(Paint::kOrange).size(), 1u);
  ASSERT_EQ(s.regions(Paint::kYellow).size(), 1u);
  ASSERT_EQ(s.regions(Paint::kBlue).size(), 1u);
  EXPECT_EQ(s.regions(Paint::kOrange)[0].area_px, 6);
  EXPECT_EQ(s.regions(Paint::kYellow)[0].area_px, 6);
  EXPECT_EQ(s.regions(Paint::kBlue)[0].area_px, 6);
  EXPECT_TRUE(s.regions(Paint::kPink).empty());
  EXPECT_TRUE(s.regions(Paint::kCarpet).empty());
  EXPECT_EQ(s.regions().all().size(), 3u);
}

TEST(RegionExtractorTest, RegionsOfAColourAreSortedByAreaThenRasterOrder) {
  const auto regions = segment({"o.ooo.oo",  //
                                "..ooo...",  //
                                "o.....oo",  //
                                "........",  //
                                "oo.o...o"},
                               Paint::kOrange);
  ASSERT_EQ(regions.size(), 8u);
  std::vector<int> areas;
  for (const Region& r : regions) areas.push_back(r.area_px);
  EXPECT_EQ(areas, (std::vector<int>{6, 2, 2, 2, 1, 1, 1, 1}));
  // Equal areas: top row first, then left to right.
  EXPECT_EQ(regions[1].y_min_px, 0);
  EXPECT_EQ(regions[1].first_x_px, 6);
  EXPECT_EQ(regions[2].y_min_px, 2);
  EXPECT_EQ(regions[3].y_min_px, 4);
  EXPECT_EQ(regions[4].y_min_px, 0);
  EXPECT_EQ(regions[5].y_min_px, 2);
  EXPECT_EQ(regions[6].y_min_px, 4);
  EXPECT_EQ(regions[6].first_x_px, 3);
  EXPECT_EQ(regions[7].first_x_px, 7);
}

TEST(RegionExtractorTest, CentroidIsSubPixelAtPixelCentres) {
  const auto regions = segment({"....",  //
                                "..oo",  //
                                "..o."},
                               Paint::kOrange);
  ASSERT_EQ(regions.size(), 1u);
  EXPECT_DOUBLE_EQ(regions[0].centroid_x_px, (2.5 + 3.5 + 2.5) / 3.0);
  EXPECT_DOUBLE_EQ(regions[0].centroid_y_px, (1.5 + 1.5 + 2.5) / 3.0);
}

TEST(SegmenterTest, ABadFrameLeavesNoRegionsAndTheNextFrameIsFine) {
  Segmenter s;
  const ColourTable table = luma_table();
  ASSERT_EQ(s.segment(table, luma_frame({"oo..", "oo.."})), SegmentStatus::kOk);
  ASSERT_EQ(s.regions(Paint::kOrange).size(), 1u);
  sim::wire::CameraFrame bad = luma_frame({"oo..", "oo.."});
  bad.height_px = 3;
  EXPECT_EQ(s.segment(table, bad), SegmentStatus::kBadFrame);
  EXPECT_TRUE(s.regions().all().empty());
  ASSERT_EQ(s.segment(table, luma_frame({"..y.", "yy.."})), SegmentStatus::kOk);
  EXPECT_EQ(s.regions(Paint::kYellow).size(), 2u);
  EXPECT_TRUE(s.regions(Paint::kOrange).empty());
}

// Steady state: the same frame again reuses every buffer (nothing is reallocated).
TEST(SegmenterTest, KeepsItsBuffersBetweenFrames) {
  Segmenter s;
  const ColourTable table = luma_table();
  const auto big = luma_frame({"o.y.b.o.", "oo..yy..", "b.b.b.b."});
  const auto small = luma_frame({"oo..", "...."});
  ASSERT_EQ(s.segment(table, big), SegmentStatus::kOk);
  const auto* runs = s.runs().runs().data();
  const Region* regions = s.regions().all().data();
  for (int i = 0; i < 3; ++i) {
    ASSERT_EQ(s.segment(table, small), SegmentStatus::kOk);
    ASSERT_EQ(s.segment(table, big), SegmentStatus::kOk);
    EXPECT_EQ(s.runs().runs().data(), runs);
    EXPECT_EQ(s.regions().all().data(), regions);
  }
}

// A reference: 4-connected flood fill of the same picture, one region per component.
struct Component {
  char colour;
  int area;
  long sum_2x, sum_2y;
  int x_min, x_max, y_min, y_max;
};

std::vector<Component> flood_fill(const std::vector<std::string>& rows) {
  const int h = static_cast<int>(rows.size());
  const int w = static_cast<int>(rows[0].size());
  std::vector<int> seen(static_cast<std::size_t>(w * h), 0);
  std::vector<Component> out;
  for (int y0 = 0; y0 < h; ++y0) {
    for (int x0 = 0; x0 < w; ++x0) {
      const char c = rows[y0][x0];
      if (c == '.' || seen[y0 * w + x0]) continue;
      Component comp{c, 0, 0, 0, x0, x0, y0, y0};
      std::vector<std::pair<int, int>> stack = {{x0, y0}};
      seen[y0 * w + x0] = 1;
      while (!stack.empty()) {
        const auto [x, y] = stack.back();
        stack.pop_back();
        comp.area += 1;
        comp.sum_2x += 2 * x + 1;
        comp.sum_2y += 2 * y + 1;
        comp.x_min = std::min(comp.x_min, x);
        comp.x_max = std::max(comp.x_max, x);
        comp.y_max = std::max(comp.y_max, y);
        const int dx[] = {1, -1, 0, 0}, dy[] = {0, 0, 1, -1};
        for (int k = 0; k < 4; ++k) {
          const int nx = x + dx[k], ny = y + dy[k];
          if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
          if (rows[ny][nx] != c || seen[ny * w + nx]) continue;
          seen[ny * w + nx] = 1;
          stack.push_back({nx, ny});
        }
      }
      out.push_back(comp);
    }
  }
  return out;
}

TEST(RegionExtractorTest, RandomPicturesAgreeWithAFloodFill) {
  sim::wire::RandomStream rng(7, "regions_test");
  Segmenter s;  // one segmenter for all pictures: buffers are reused
  const ColourTable table = luma_table();
  const std::string palette = "..oyb";
  for (int trial = 0; trial < 200; ++trial) {
    const int w = 2 * (1 + static_cast<int>(rng.below(20)));
    const int h = 1 + static_cast<int>(rng.below(30));
    std::vector<std::string> rows(static_cast<std::size_t>(h), std::string(w, '.'));
    for (auto& row : rows) {
      for (char& c : row) c = palette[rng.below(palette.size())];
    }
    ASSERT_EQ(s.segment(table, luma_frame(rows)), SegmentStatus::kOk);
    std::vector<Component> expected = flood_fill(rows);
    ASSERT_EQ(s.regions().all().size(), expected.size()) << "trial " << trial;
    for (const Component& comp : expected) {
      const Paint paint = comp.colour == 'o'   ? Paint::kOrange
                          : comp.colour == 'y' ? Paint::kYellow
                                               : Paint::kBlue;
      const auto list = s.regions(paint);
      const auto match = std::find_if(list.begin(), list.end(), [&](const Region& r) {
        return r.y_min_px == comp.y_min && r.x_min_px == comp.x_min && r.x_max_px == comp.x_max &&
               r.y_max_px == comp.y_max && r.area_px == comp.area;
      });
      ASSERT_NE(match, list.end()) << "trial " << trial;
      EXPECT_DOUBLE_EQ(match->centroid_x_px, comp.sum_2x / (2.0 * comp.area));
      EXPECT_DOUBLE_EQ(match->centroid_y_px, comp.sum_2y / (2.0 * comp.area));
    }
    for (Paint p : {Paint::kOrange, Paint::kYellow, Paint::kBlue}) {
      const auto list = s.regions(p);
      for (std::size_t i = 1; i < list.size(); ++i) {
        EXPECT_GE(list[i - 1].area_px, list[i].area_px);
      }
    }
  }
}

}  // namespace
}  // namespace stp::vision
