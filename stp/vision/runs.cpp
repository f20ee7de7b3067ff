// Thresholding and run-length encoding of a UYVY frame; see runs.h.
#include "stp/vision/runs.h"

#include <algorithm>

namespace stp::vision {
namespace {

// Closes the open run (if it has a colour) at `x` and opens one of colour `c` there.
inline Run* switch_run(Run* out, ColourClass& open, std::int32_t& begin, std::int32_t x,
                       std::int32_t y, ColourClass c) {
  if (open != kNoColour) *out++ = Run{begin, x, y, open};
  open = c;
  begin = x;
  return out;
}

// One row: `pairs` points at the row's first byte (U0 Y0 V0 Y1 ...). Writes at most `width`
// runs from `out` and returns the end of what it wrote. The loop has no bounds checks: the
// frame was validated and the caller made room for a full row of one-pixel runs.
Run* encode_row(const ColourTable& table, const std::uint8_t* pairs, std::int32_t width,
                std::int32_t y, Run* out) {
  ColourClass open = kNoColour;
  std::int32_t begin = 0;
  for (std::int32_t x = 0; x < width; x += 2, pairs += 4) {
    const int chroma = ColourTable::chroma_index(pairs[0], pairs[2]);
    // Inside background, a pair whose chroma has no colour at any Y changes nothing.
    if (open == kNoColour && !table.chroma_has_colour(chroma)) continue;
    const ColourClass c0 = table.at(ColourTable::index(chroma, pairs[1]));
    const ColourClass c1 = table.at(ColourTable::index(chroma, pairs[3]));
    if (c0 != open) out = switch_run(out, open, begin, x, y, c0);
    if (c1 != open) out = switch_run(out, open, begin, x + 1, y, c1);
  }
  if (open != kNoColour) *out++ = Run{begin, width, y, open};
  return out;
}

}  // namespace

bool is_valid_uyvy(const sim::wire::CameraFrame& frame) {
  if (frame.width_px <= 0 || frame.width_px % 2 != 0 || frame.height_px <= 0) return false;
  const auto bytes = static_cast<std::size_t>(frame.width_px) *
                     static_cast<std::size_t>(frame.height_px) * 2;
  return frame.uyvy.size() == bytes;
}

SegmentStatus RunEncoder::encode(const ColourTable& table, const sim::wire::CameraFrame& f) {
  if (!is_valid_uyvy(f)) {
    reset(0, 0);
    return SegmentStatus::kBadFrame;
  }
  reset(f.width_px, f.height_px);
  const std::size_t stride = static_cast<std::size_t>(f.width_px) * 2;
  for (int y = 0; y < height_px_; ++y) {
    Run* row_start = room_for_row();
    Run* row_end = encode_row(table, f.uyvy.data() + stride * static_cast<std::size_t>(y),
                              width_px_, y, row_start);
    run_count_ += static_cast<std::size_t>(row_end - row_start);
    row_begin_[static_cast<std::size_t>(y) + 1] = static_cast<std::int32_t>(run_count_);
  }
  return SegmentStatus::kOk;
}

void RunEncoder::reset(int width_px, int height_px) {
  width_px_ = width_px;
  height_px_ = height_px;
  run_count_ = 0;
  row_begin_.resize(static_cast<std::size_t>(height_px) + 1);
  row_begin_[0] = 0;
}

// A row holds at most width_px_ runs (each pixel a run of a colour unlike its neighbours');
// growing here, once per row, keeps the pixel loop free of capacity checks.
Run* RunEncoder::room_for_row() {
  const auto width = static_cast<std::size_t>(width_px_);
  if (runs_.size() - run_count_ < width) {
    runs_.resize(std::max(2 * runs_.size(), run_count_ + width));
  }
  return runs_.data() + run_count_;
}

}  // namespace stp::vision
