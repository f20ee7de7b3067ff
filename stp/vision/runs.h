// The first stage of CMVision's low level (Bruce, Balch and Veloso 2000; paper, section 2.2.1):
// every pixel of a UYVY camera frame is thresholded through the colour table and each row is
// run-length encoded in the same pass. A run is a maximal horizontal stretch of one colour
// class; background (kNoColour) stretches are not stored, so a mostly green field gives few
// runs and the region stage (regions.h) has little to merge.
//
// Speed: most of a frame is background (carpet, floor, robot tops) or the inside of a long run
// (a white wall). Such stretches are passed over eight pixels at a time, with SIMD compares
// against the table's uniform boxes for the current class (colour_table.h). The other pixels
// are read as UYVY pairs whose chroma part of the table index is computed once for both. The
// encoder keeps its run buffer between frames: once it has grown to the busiest frame seen,
// encoding allocates nothing.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "sim/wire/camera_frame.h"
#include "stp/vision/colour_table.h"

namespace stp::vision {

struct Run {
  std::int32_t x_begin_px = 0;  // first pixel of the run
  std::int32_t x_end_px = 0;    // one past its last pixel
  std::int32_t y_px = 0;        // the row
  ColourClass colour = kNoColour;

  std::int32_t width_px() const { return x_end_px - x_begin_px; }
  bool operator==(const Run&) const = default;
};

enum class SegmentStatus : unsigned char {
  kOk,
  kBadFrame,  // width not positive and even, height not positive, or wrong byte count
};

class RunEncoder {
 public:
  // Replaces the previous frame's runs. A bad frame leaves no runs and a 0 x 0 image.
  [[nodiscard]] SegmentStatus encode(const ColourTable& table, const sim::wire::CameraFrame& f);

  // All runs, row by row, left to right in each row.
  std::span<const Run> runs() const { return {runs_.data(), run_count_}; }
  // Index into runs() of row y's first run; row_begin(height_px()) == runs().size().
  std::size_t row_begin(int y) const { return static_cast<std::size_t>(row_begin_[y]); }
  std::span<const Run> row(int y) const {
    return runs().subspan(row_begin(y), row_begin(y + 1) - row_begin(y));
  }
  int width_px() const { return width_px_; }
  int height_px() const { return height_px_; }

 private:
  void reset(int width_px, int height_px);
  Run* room_for_row();

  std::vector<Run> runs_;  // its size is the capacity; run_count_ of them are this frame's
  std::size_t run_count_ = 0;
  std::vector<std::int32_t> row_begin_ = {0};
  int width_px_ = 0;
  int height_px_ = 0;
};

// True when the frame's size fields and byte count describe a UYVY image.
bool is_valid_uyvy(const sim::wire::CameraFrame& frame);

}  // namespace stp::vision
