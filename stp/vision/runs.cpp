// Thresholding and run-length encoding of a UYVY frame; see runs.h.
#include "stp/vision/runs.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace stp::vision {
namespace {

constexpr std::int32_t kBlockPx = 8;  // pixels per block test: 16 bytes, 4 UYVY pairs

// A 16-byte block of pixels (U Y V Y, four times) and the byte-wise tests on it: SSE2 where the
// compiler has it (every x86-64), plain loops elsewhere; both give the same answers.
#if defined(__SSE2__)
using Block = __m128i;
inline Block load_block(const std::uint8_t* p) {
  return _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
}
// Zero bytes where lo <= x <= hi: the saturating differences vanish exactly inside.
inline Block outside(Block x, Block lo, Block hi) {
  return _mm_or_si128(_mm_subs_epu8(lo, x), _mm_subs_epu8(x, hi));
}
inline Block either(Block a, Block b) {
  return _mm_or_si128(a, b);
}
inline bool all_zero(Block v) {
  return _mm_movemask_epi8(_mm_cmpeq_epi8(v, _mm_setzero_si128())) == 0xFFFF;
}
#else
using Block = std::array<std::uint8_t, 16>;
inline Block load_block(const std::uint8_t* p) {
  Block b;
  std::memcpy(b.data(), p, b.size());
  return b;
}
inline Block outside(const Block& x, const Block& lo, const Block& hi) {
  Block r;
  for (std::size_t i = 0; i < r.size(); ++i) r[i] = x[i] < lo[i] || x[i] > hi[i];
  return r;
}
inline Block either(const Block& a, const Block& b) {
  Block r;
  for (std::size_t i = 0; i < r.size(); ++i) r[i] = a[i] | b[i];
  return r;
}
inline bool all_zero(const Block& v) {
  return std::all_of(v.begin(), v.end(), [](std::uint8_t b) { return b == 0; });
}
#endif

// The table's uniform boxes of each class as byte-wise bounds of a block.
struct ClassBlocks {
  Block lo[ColourTable::kMaxUniformBoxes];  // plain arrays: std::array<__m128i> would drop
  Block hi[ColourTable::kMaxUniformBoxes];  // the vector type's alignment attribute
  std::size_t count = 0;
};
using BlockBoxes = std::array<ClassBlocks, kColourClassCount>;

BlockBoxes block_boxes_of(const ColourTable& table) {
  BlockBoxes out{};
  for (int c = 0; c < kColourClassCount; ++c) {
    ClassBlocks& cb = out[static_cast<std::size_t>(c)];
    for (const YuvBox& b : table.uniform_boxes(static_cast<ColourClass>(c))) {
      std::array<std::uint8_t, 16> lo{}, hi{};
      for (std::size_t i = 0; i < 16; i += 4) {
        lo[i] = b.u_min, lo[i + 1] = b.y_min, lo[i + 2] = b.v_min, lo[i + 3] = b.y_min;
        hi[i] = b.u_max, hi[i + 1] = b.y_max, hi[i + 2] = b.v_max, hi[i + 3] = b.y_max;
      }
      cb.lo[cb.count] = load_block(lo.data());
      cb.hi[cb.count] = load_block(hi.data());
      ++cb.count;
    }
  }
  return out;
}

// Passes over the blocks from `x` on that lie wholly in one of the class's boxes: they change
// nothing (background stays background, an open run stays open). Two blocks at a time in the
// first box (open carpet, the inside of a white wall), then single blocks in any box.
inline std::int32_t pass_uniform_blocks(const ClassBlocks& cb, const std::uint8_t* row,
                                        std::int32_t x, std::int32_t width) {
  if (cb.count == 0) return x;
  while (x + 2 * kBlockPx <= width &&
         all_zero(either(outside(load_block(row + 2 * x), cb.lo[0], cb.hi[0]),
                         outside(load_block(row + 2 * x + 16), cb.lo[0], cb.hi[0])))) {
    x += 2 * kBlockPx;
  }
  while (x + kBlockPx <= width) {
    const Block b = load_block(row + 2 * x);
    bool uniform = false;
    for (std::size_t i = 0; i < cb.count && !uniform; ++i) {
      uniform = all_zero(outside(b, cb.lo[i], cb.hi[i]));
    }
    if (!uniform) break;
    x += kBlockPx;
  }
  return x;
}

// A pair as one little-endian word U | Y0 << 8 | V << 16 | Y1 << 24, so that the table indices
// come from a few shifts and masks.
inline std::uint32_t load_pair(const std::uint8_t* p) {
  if constexpr (std::endian::native == std::endian::little) {
    std::uint32_t w;
    std::memcpy(&w, p, sizeof w);
    return w;
  } else {
    return p[0] | (p[1] << 8) | (p[2] << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
  }
}
static_assert(ColourTable::kYBits == 4 && ColourTable::kUBits == 6 && ColourTable::kVBits == 6,
              "the pair word masks below assume the 4/6/6 table");

// The row being encoded: the open run and where the next run is written.
struct RowEncoder {
  Run* out;
  std::int32_t y;
  ColourClass open = kNoColour;
  std::int32_t begin = 0;

  void switch_to(ColourClass c, std::int32_t x) {
    if (open != kNoColour) *out++ = Run{begin, x, y, open};
    open = c;
    begin = x;
  }
  // The pair at x, x + 1: its chroma part of the index once, then each pixel's Y.
  void pair(const ColourTable& table, std::uint32_t w, std::int32_t x) {
    const auto chroma_part = static_cast<int>(((w & 0xFCu) << 8) | ((w >> 14) & 0x3F0u));
    if (open == kNoColour && !table.chroma_has_colour(chroma_part >> ColourTable::kYBits)) return;
    const ColourClass c0 = table.at(chroma_part | static_cast<int>((w >> 12) & 0xFu));
    const ColourClass c1 = table.at(chroma_part | static_cast<int>(w >> 28));
    if (c0 != open) switch_to(c0, x);
    if (c1 != open) switch_to(c1, x + 1);
  }
};

// One row: `row` points at the row's first byte. Writes at most `width` runs from `out` and
// returns the end of what it wrote. No bounds checks inside: the frame was validated and the
// caller made room for a full row of one-pixel runs. Uniform blocks are passed over; the
// pairs of a block that is not uniform are looked up one by one.
Run* encode_row(const ColourTable& table, const BlockBoxes& boxes, const std::uint8_t* row,
                std::int32_t width, std::int32_t y, Run* out) {
  RowEncoder e{out, y};
  std::int32_t x = 0;
  while (x < width) {
    x = pass_uniform_blocks(boxes[e.open], row, x, width);
    if (x >= width) break;
    const std::int32_t stop = std::min(x + kBlockPx, width);
    for (; x < stop; x += 2) e.pair(table, load_pair(row + 2 * x), x);
  }
  e.switch_to(kNoColour, width);
  return e.out;
}

}  // namespace

bool is_valid_uyvy(const sim::wire::CameraFrame& frame) {
  if (frame.width_px <= 0 || frame.width_px % 2 != 0 || frame.height_px <= 0) return false;
  const auto bytes =
      static_cast<std::size_t>(frame.width_px) * static_cast<std::size_t>(frame.height_px) * 2;
  return frame.uyvy.size() == bytes;
}

SegmentStatus RunEncoder::encode(const ColourTable& table, const sim::wire::CameraFrame& f) {
  if (!is_valid_uyvy(f)) {
    reset(0, 0);
    return SegmentStatus::kBadFrame;
  }
  reset(f.width_px, f.height_px);
  const BlockBoxes boxes = block_boxes_of(table);
  const std::size_t stride = static_cast<std::size_t>(f.width_px) * 2;
  for (int y = 0; y < height_px_; ++y) {
    Run* row_start = room_for_row();
    Run* row_end = encode_row(table, boxes, f.uyvy.data() + stride * static_cast<std::size_t>(y),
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
