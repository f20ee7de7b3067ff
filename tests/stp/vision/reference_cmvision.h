// A plain reference implementation of the classic CMVision low level (Bruce, Balch and Veloso
// 2000; paper, section 2.2.1), for the side-by-side benchmark (tests/bench/
// vision_side_by_side_bench.cpp) and its agreement test: the four passes as the 2000 paper
// describes them, with none of the project's shortcuts (stp/vision/runs.h fuses thresholding
// with run-length encoding and skips uniform stretches with SIMD compares).
//
// 1. threshold: every pixel of the UYVY frame through the colour table into a full class image;
// 2. run-length encoding of every row of the class image, background runs included;
// 3. union-find of same-class runs that share a column in adjacent rows (4-connectivity),
//    the earlier run in raster order becoming the root, as CMVision does;
// 4. region extraction: area, centroid, bounding box per root, then per colour by area.
//
// It uses the project's colour table and region type so that the two chains can be compared
// region by region; the buffers are kept between frames, as a real vision loop would.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "sim/wire/camera_frame.h"
#include "stp/vision/colour_table.h"
#include "stp/vision/regions.h"

namespace stp::vision::testing {

class ReferenceCmvision {
 public:
  // The regions of `frame` (a valid UYVY frame), grouped by colour in Paint order, each colour
  // largest first, equal areas in raster order of their first pixel: RegionExtractor::all()'s
  // order.
  const std::vector<Region>& segment(const ColourTable& table, const sim::wire::CameraFrame& f) {
    threshold(table, f);
    encode(f.width_px, f.height_px);
    connect();
    extract();
    return regions_;
  }

 private:
  struct RleRun {
    std::int32_t x_begin, x_end, y;
    ColourClass colour;
    std::int32_t parent;
  };

  void threshold(const ColourTable& table, const sim::wire::CameraFrame& f) {
    classes_.resize(static_cast<std::size_t>(f.width_px) * static_cast<std::size_t>(f.height_px));
    for (std::size_t pair = 0; pair < classes_.size() / 2; ++pair) {
      const std::uint8_t* p = f.uyvy.data() + 4 * pair;  // U Y0 V Y1
      classes_[2 * pair] = table.classify(p[1], p[0], p[2]);
      classes_[2 * pair + 1] = table.classify(p[3], p[0], p[2]);
    }
  }

  void encode(int width, int height) {
    runs_.clear();
    row_begin_.assign(1, 0);
    for (std::int32_t y = 0; y < height; ++y) {
      const ColourClass* row = classes_.data() + static_cast<std::size_t>(y) * width;
      for (std::int32_t x = 0; x < width;) {
        std::int32_t end = x + 1;
        while (end < width && row[end] == row[x]) ++end;
        runs_.push_back({x, end, y, row[x], static_cast<std::int32_t>(runs_.size())});
        x = end;
      }
      row_begin_.push_back(static_cast<std::int32_t>(runs_.size()));
    }
  }

  // With path halving, as CMVision compresses its parent chains.
  std::int32_t root(std::int32_t i) {
    while (runs_[static_cast<std::size_t>(i)].parent != i) {
      std::int32_t& p = runs_[static_cast<std::size_t>(i)].parent;
      p = runs_[static_cast<std::size_t>(p)].parent;
      i = p;
    }
    return i;
  }

  void connect() {
    for (std::size_t y = 1; y + 1 < row_begin_.size(); ++y) {
      std::int32_t a = row_begin_[y - 1], b = row_begin_[y];
      while (a < row_begin_[y] && b < row_begin_[y + 1]) {
        const RleRun& above = runs_[static_cast<std::size_t>(a)];
        const RleRun& below = runs_[static_cast<std::size_t>(b)];
        if (above.colour != kNoColour && above.colour == below.colour &&
            above.x_begin < below.x_end && below.x_begin < above.x_end) {
          const std::int32_t ra = root(a), rb = root(b);
          runs_[static_cast<std::size_t>(std::max(ra, rb))].parent = std::min(ra, rb);
        }
        const bool advance_a = above.x_end <= below.x_end, advance_b = below.x_end <= above.x_end;
        a += advance_a ? 1 : 0;
        b += advance_b ? 1 : 0;
      }
    }
  }

  void extract() {
    regions_.clear();
    index_.assign(runs_.size(), -1);
    for (std::size_t i = 0; i < runs_.size(); ++i) {
      const RleRun& r = runs_[i];
      if (r.colour == kNoColour) continue;
      const auto top = static_cast<std::size_t>(root(static_cast<std::int32_t>(i)));
      if (index_[top] < 0) {
        index_[top] = static_cast<std::int32_t>(regions_.size());
        regions_.push_back(
            {*paint_of(r.colour), 0, 0.0, 0.0, r.x_begin, r.y, r.x_end - 1, r.y, r.x_begin, 0});
      }
      Region& g = regions_[static_cast<std::size_t>(index_[top])];
      const int w = r.x_end - r.x_begin;
      g.area_px += w;
      g.centroid_x_px += w * (r.x_begin + r.x_end) / 2.0;  // sum of pixel centres, for now
      g.centroid_y_px += w * (r.y + 0.5);
      g.x_min_px = std::min(g.x_min_px, r.x_begin);
      g.x_max_px = std::max(g.x_max_px, r.x_end - 1);
      g.y_max_px = r.y;
      ++g.run_count;
    }
    for (Region& g : regions_) {
      g.centroid_x_px /= g.area_px;
      g.centroid_y_px /= g.area_px;
    }
    std::sort(regions_.begin(), regions_.end(), [](const Region& l, const Region& r) {
      if (l.paint != r.paint) return l.paint < r.paint;
      if (l.area_px != r.area_px) return l.area_px > r.area_px;
      if (l.y_min_px != r.y_min_px) return l.y_min_px < r.y_min_px;
      return l.first_x_px < r.first_x_px;
    });
  }

  std::vector<ColourClass> classes_;
  std::vector<RleRun> runs_;
  std::vector<std::int32_t> row_begin_;
  std::vector<std::int32_t> index_;  // root run -> region
  std::vector<Region> regions_;
};

}  // namespace stp::vision::testing
