// Building the colour lookup table and its uniform boxes from thresholds; see colour_table.h.
#include "stp/vision/colour_table.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace stp::vision {
namespace {

// The centre of cell `i` of a channel cut to `bits` bits, in 8-bit levels.
constexpr double cell_centre(int i, int bits) {
  const int step = 1 << (8 - bits);
  return i * step + (step - 1) / 2.0;
}

ColourClass class_at(const ColourThresholds& thresholds, double y, double u, double v) {
  for (const ColourThreshold& t : thresholds.classes) {
    if (t.contains(y, u, v)) return colour_class(t.paint);
  }
  return kNoColour;
}

// The cell (per axis: Y, U, V) holding an 8-bit value.
std::array<int, 3> cell_of(double y, double u, double v) {
  const auto cell = [](double level, int bits) {
    const double clamped = std::isfinite(level) ? std::clamp(level, 0.0, 255.0) : 0.0;
    return static_cast<int>(clamped) >> (8 - bits);
  };
  return {cell(y, ColourTable::kYBits), cell(u, ColourTable::kUBits), cell(v, ColourTable::kVBits)};
}

}  // namespace

ColourTable::ColourTable() {
  // One box holds all of YUV space, all background.
  uniform_[kNoColour].boxes[0] = YuvBox{};
  uniform_[kNoColour].count = 1;
}

ColourTable::ColourTable(const ColourThresholds& thresholds) {
  for (int ui = 0; ui < (1 << kUBits); ++ui) {
    for (int vi = 0; vi < (1 << kVBits); ++vi) {
      const int chroma = (ui << kVBits) | vi;
      for (int yi = 0; yi < (1 << kYBits); ++yi) {
        const ColourClass c = class_at(thresholds, cell_centre(yi, kYBits), cell_centre(ui, kUBits),
                                       cell_centre(vi, kVBits));
        set_cell((chroma << kYBits) | yi, c);
      }
    }
  }
  build_background_boxes(thresholds.background_hints);
  build_colour_boxes(thresholds);
}

void ColourTable::set_cell(int index, ColourClass c) {
  table_[index] = c;
  if (c != kNoColour) chroma_any_[index >> kYBits] = 1;
}

bool ColourTable::all_cells_are(ColourClass c, const CellBox& b) const {
  for (int u = b.lo[1]; u <= b.hi[1]; ++u) {
    for (int v = b.lo[2]; v <= b.hi[2]; ++v) {
      const int chroma = (u << kVBits) | v;
      if (c == kNoColour && !chroma_any_[chroma]) continue;  // a whole column of background
      for (int y = b.lo[0]; y <= b.hi[0]; ++y) {
        if (table_[(chroma << kYBits) | y] != c) return false;
      }
    }
  }
  return true;
}

// Adds one layer of cells on each side in turn (Y-, Y+, U-, U+, V-, V+) while the layer is
// uniform. Growing every side a little each round, rather than one side to the end, keeps the
// box round about its seed, where a paint's noise spreads it in every channel.
ColourTable::CellBox ColourTable::grow(ColourClass c, CellBox b) const {
  constexpr std::array<int, 3> kCells = {1 << kYBits, 1 << kUBits, 1 << kVBits};
  bool grew = true;
  while (grew) {
    grew = false;
    for (std::size_t axis = 0; axis < 3; ++axis) {
      for (int side : {-1, 1}) {
        const int next = side < 0 ? b.lo[axis] - 1 : b.hi[axis] + 1;
        if (next < 0 || next >= kCells[axis]) continue;
        CellBox layer = b;
        layer.lo[axis] = layer.hi[axis] = next;
        if (!all_cells_are(c, layer)) continue;
        (side < 0 ? b.lo[axis] : b.hi[axis]) = next;
        grew = true;
      }
    }
  }
  return b;
}

void ColourTable::add_uniform_box(ColourClass c, const CellBox& b) {
  const auto level = [](int cell, int bits, bool high) {
    const int step = 1 << (8 - bits);
    return static_cast<std::uint8_t>(cell * step + (high ? step - 1 : 0));
  };
  const YuvBox box{.y_min = level(b.lo[0], kYBits, false),
                   .y_max = level(b.hi[0], kYBits, true),
                   .u_min = level(b.lo[1], kUBits, false),
                   .u_max = level(b.hi[1], kUBits, true),
                   .v_min = level(b.lo[2], kVBits, false),
                   .v_max = level(b.hi[2], kVBits, true)};
  UniformBoxes& u = uniform_[c];
  for (std::size_t i = 0; i < u.count; ++i) {
    const YuvBox& o = u.boxes[i];
    if (o.y_min <= box.y_min && box.y_max <= o.y_max && o.u_min <= box.u_min &&
        box.u_max <= o.u_max && o.v_min <= box.v_min && box.v_max <= o.v_max) {
      return;  // already covered
    }
  }
  if (u.count < kMaxUniformBoxes) u.boxes[u.count++] = box;
}

// One box grown from the bounding box of all hints when that is pure background (the usual
// case: carpet, floor and black lie close together below white), else one box per hint.
void ColourTable::build_background_boxes(const std::vector<YuvValue>& hints) {
  std::vector<CellBox> seeds;
  for (const YuvValue& h : hints) {
    const std::array<int, 3> cell = cell_of(h.y, h.u, h.v);
    const CellBox seed{cell, cell};
    if (all_cells_are(kNoColour, seed)) seeds.push_back(seed);
  }
  if (seeds.empty()) return;
  CellBox all = seeds.front();
  for (const CellBox& s : seeds) {
    for (std::size_t axis = 0; axis < 3; ++axis) {
      all.lo[axis] = std::min(all.lo[axis], s.lo[axis]);
      all.hi[axis] = std::max(all.hi[axis], s.hi[axis]);
    }
  }
  if (all_cells_are(kNoColour, all)) {
    add_uniform_box(kNoColour, grow(kNoColour, all));
    return;
  }
  for (const CellBox& s : seeds) add_uniform_box(kNoColour, grow(kNoColour, s));
}

// Each colour's box grows from the centre of the first threshold naming it, if the table gave
// that cell this colour (an earlier, overlapping threshold may have taken it).
void ColourTable::build_colour_boxes(const ColourThresholds& thresholds) {
  for (const ColourThreshold& t : thresholds.classes) {
    const ColourClass c = colour_class(t.paint);
    if (c >= kColourClassCount || uniform_[c].count > 0) continue;
    const std::array<int, 3> cell =
        t.shape == ThresholdShape::kBox
            ? cell_of((t.box.y_min + t.box.y_max) / 2.0, (t.box.u_min + t.box.u_max) / 2.0,
                      (t.box.v_min + t.box.v_max) / 2.0)
            : cell_of(t.ellipsoid.y, t.ellipsoid.u, t.ellipsoid.v);
    const CellBox seed{cell, cell};
    if (all_cells_are(c, seed)) add_uniform_box(c, grow(c, seed));
  }
}

}  // namespace stp::vision
