// Union-find merging of runs into regions, region statistics and per-colour sorting; see
// regions.h.
#include "stp/vision/regions.h"

#include <algorithm>

namespace stp::vision {

void RegionExtractor::extract(const RunEncoder& encoded) {
  const std::span<const Run> runs = encoded.runs();
  parent_.resize(runs.size());
  label_.resize(runs.size());
  for (std::size_t i = 0; i < runs.size(); ++i) parent_[i] = static_cast<std::int32_t>(i);
  merge_rows(encoded);
  accumulate(runs);
  sort_by_colour();
}

std::span<const Region> RegionExtractor::regions(sim::wire::Paint paint) const {
  const int c = colour_class(paint);
  if (c >= kColourClassCount) return {};
  const auto begin = static_cast<std::size_t>(class_begin_[static_cast<std::size_t>(c)]);
  const auto end = static_cast<std::size_t>(class_begin_[static_cast<std::size_t>(c) + 1]);
  return std::span<const Region>(regions_).subspan(begin, end - begin);
}

// Walks each pair of adjacent rows with two cursors, as CMVision does: the run that ends
// first cannot overlap anything further right in the other row, so it is the one to advance.
void RegionExtractor::merge_rows(const RunEncoder& encoded) {
  const std::span<const Run> runs = encoded.runs();
  for (int y = 1; y < encoded.height_px(); ++y) {
    auto a = static_cast<std::int32_t>(encoded.row_begin(y - 1));
    const auto a_end = static_cast<std::int32_t>(encoded.row_begin(y));
    auto b = a_end;
    const auto b_end = static_cast<std::int32_t>(encoded.row_begin(y + 1));
    while (a < a_end && b < b_end) {
      const Run& above = runs[static_cast<std::size_t>(a)];
      const Run& below = runs[static_cast<std::size_t>(b)];
      // Half-open intervals that share a column: 4-connected.
      if (above.colour == below.colour && above.x_begin_px < below.x_end_px &&
          below.x_begin_px < above.x_end_px) {
        unite(a, b);
      }
      if (above.x_end_px <= below.x_end_px) ++a;
      if (below.x_end_px <= above.x_end_px) ++b;
    }
  }
}

// Path halving: every visited run is pointed at its grandparent, which keeps trees flat
// without a second pass or recursion.
std::int32_t RegionExtractor::find_root(std::int32_t i) {
  while (parent_[static_cast<std::size_t>(i)] != i) {
    auto& p = parent_[static_cast<std::size_t>(i)];
    p = parent_[static_cast<std::size_t>(p)];
    i = p;
  }
  return i;
}

// Union by index: the earlier run (in raster order) becomes the root.
void RegionExtractor::unite(std::int32_t a, std::int32_t b) {
  const std::int32_t ra = find_root(a);
  const std::int32_t rb = find_root(b);
  if (ra < rb) {
    parent_[static_cast<std::size_t>(rb)] = ra;
  } else if (rb < ra) {
    parent_[static_cast<std::size_t>(ra)] = rb;
  }
}

// One pass in run order. A run's parent is never after it, and every earlier run already
// points straight at its root when we reach it, so parent_[parent_[i]] is the root of run i.
void RegionExtractor::accumulate(std::span<const Run> runs) {
  accumulators_.clear();
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const Run& r = runs[i];
    const auto p = static_cast<std::size_t>(parent_[i]);
    if (p == i) {
      label_[i] = static_cast<std::int32_t>(accumulators_.size());
      accumulators_.push_back(
          {r.colour, 0, 0, 0, 0, r.x_begin_px, r.x_end_px - 1, r.y_px, r.y_px, r.x_begin_px});
    } else {
      const std::int32_t root = parent_[p];
      parent_[i] = root;
      label_[i] = label_[static_cast<std::size_t>(root)];
    }
    Accumulator& a = accumulators_[static_cast<std::size_t>(label_[i])];
    const std::int64_t w = r.width_px();
    a.run_count += 1;
    a.area += w;
    a.sum_2x += w * (static_cast<std::int64_t>(r.x_begin_px) + r.x_end_px);  // sum of 2x + 1
    a.sum_2y += w * (2 * static_cast<std::int64_t>(r.y_px) + 1);
    a.x_min = std::min(a.x_min, r.x_begin_px);
    a.x_max = std::max(a.x_max, r.x_end_px - 1);
    a.y_max = r.y_px;  // runs come in row order
  }
}

// A counting sort by colour (stable, so raster order survives within a colour), then each
// colour's regions by area; the tie-break on the first pixel makes the order total.
void RegionExtractor::sort_by_colour() {
  class_begin_.fill(0);
  for (const Accumulator& a : accumulators_) ++class_begin_[a.colour + 1u];
  for (std::size_t c = 1; c < class_begin_.size(); ++c) class_begin_[c] += class_begin_[c - 1];
  std::array<std::int32_t, kColourClassCount + 1> next = class_begin_;
  regions_.resize(accumulators_.size());
  for (const Accumulator& a : accumulators_) {
    const double twice_area = 2.0 * static_cast<double>(a.area);
    regions_[static_cast<std::size_t>(next[a.colour]++)] = Region{
        .paint = *paint_of(a.colour),
        .area_px = static_cast<int>(a.area),
        .centroid_x_px = static_cast<double>(a.sum_2x) / twice_area,
        .centroid_y_px = static_cast<double>(a.sum_2y) / twice_area,
        .x_min_px = a.x_min,
        .y_min_px = a.y_min,
        .x_max_px = a.x_max,
        .y_max_px = a.y_max,
        .first_x_px = a.first_x,
        .run_count = a.run_count,
    };
  }
  const auto larger_first = [](const Region& l, const Region& r) {
    if (l.area_px != r.area_px) return l.area_px > r.area_px;
    if (l.y_min_px != r.y_min_px) return l.y_min_px < r.y_min_px;
    return l.first_x_px < r.first_x_px;
  };
  for (std::size_t c = 0; c + 1 < class_begin_.size(); ++c) {
    std::sort(regions_.begin() + class_begin_[c], regions_.begin() + class_begin_[c + 1],
              larger_first);
  }
}

SegmentStatus Segmenter::segment(const ColourTable& table, const sim::wire::CameraFrame& f) {
  const SegmentStatus status = runs_.encode(table, f);
  regions_.extract(runs_);
  return status;
}

}  // namespace stp::vision
