// The second stage of CMVision's low level (Bruce, Balch and Veloso 2000; paper, section
// 2.2.1): runs of the same colour class that overlap in vertically adjacent rows are merged
// into connected regions with union-find, then each region's area, centroid and bounding box
// are gathered in one pass over the runs, and the regions are listed per colour sorted by
// area. The high level (ball, robot markers) reads these lists.
//
// Choices (the first three as CMVision makes them):
// - 4-connectivity: runs join when their pixel intervals share at least one column, so two
//   blobs that touch only at a corner stay apart. Markers are printed discs several pixels
//   wide, so nothing real is split; diagonal noise pixels are not glued onto a marker.
// - Union by index with path compression (halving): the root of a region is always its first
//   run in raster order, so labels do not depend on the order of unions, and a final pass in
//   run order finds every root in one step.
// - Colours never merge across classes; background has no runs and so no regions.
// - Sorting: per colour by area, largest first; equal areas in raster order of the region's
//   first pixel (top row, leftmost), which is unique, so the order is fully determined.
//
// RegionExtractor and Segmenter keep every buffer between frames: in steady state a frame
// allocates nothing.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "sim/wire/camera_frame.h"
#include "sim/wire/paint.h"
#include "stp/vision/colour_table.h"
#include "stp/vision/runs.h"

namespace stp::vision {

// Pixel coordinates: x to the right, y down, pixel (i, j) covers [i, i + 1) x [j, j + 1), so
// its centre is (i + 0.5, j + 0.5).
struct Region {
  sim::wire::Paint paint = sim::wire::Paint::kOrange;
  int area_px = 0;
  double centroid_x_px = 0.0;  // mean of the pixel centres
  double centroid_y_px = 0.0;
  int x_min_px = 0, y_min_px = 0;  // bounding box, inclusive pixel indices
  int x_max_px = 0, y_max_px = 0;
  int first_x_px = 0;  // the region's first pixel in raster order is (first_x_px, y_min_px)
  int run_count = 0;

  int width_px() const { return x_max_px - x_min_px + 1; }
  int height_px() const { return y_max_px - y_min_px + 1; }
  bool operator==(const Region&) const = default;
};

class RegionExtractor {
 public:
  // Replaces the previous frame's regions with those of `encoded`.
  void extract(const RunEncoder& encoded);

  // Regions of one colour, largest first; empty for paints with no threshold.
  std::span<const Region> regions(sim::wire::Paint paint) const;
  // All regions, grouped by colour class in Paint order, each group sorted as above.
  std::span<const Region> all() const { return regions_; }

 private:
  struct Accumulator {
    ColourClass colour;
    std::int32_t run_count;
    std::int64_t area, sum_2x, sum_2y;  // sums of 2x + 1 and 2y + 1 over pixels: exact
    std::int32_t x_min, x_max, y_min, y_max, first_x;
  };

  void merge_rows(const RunEncoder& encoded);
  std::int32_t find_root(std::int32_t i);
  void unite(std::int32_t a, std::int32_t b);
  void accumulate(std::span<const Run> runs);
  void sort_by_colour();

  std::vector<std::int32_t> parent_;  // union-find over runs; parent_[i] <= i always
  std::vector<std::int32_t> label_;   // run -> accumulator
  std::vector<Accumulator> accumulators_;
  std::vector<Region> regions_;
  std::array<std::int32_t, kColourClassCount + 1> class_begin_{};
};

// The whole low level on one frame: threshold + runs, then regions.
class Segmenter {
 public:
  [[nodiscard]] SegmentStatus segment(const ColourTable& table, const sim::wire::CameraFrame& f);

  const RunEncoder& runs() const { return runs_; }
  const RegionExtractor& regions() const { return regions_; }
  std::span<const Region> regions(sim::wire::Paint paint) const { return regions_.regions(paint); }

 private:
  RunEncoder runs_;
  RegionExtractor regions_;
};

}  // namespace stp::vision
