// Building the colour lookup table from thresholds; see colour_table.h.
#include "stp/vision/colour_table.h"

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

}  // namespace

ColourTable::ColourTable() = default;

ColourTable::ColourTable(const ColourThresholds& thresholds) {
  for (int ui = 0; ui < (1 << kUBits); ++ui) {
    for (int vi = 0; vi < (1 << kVBits); ++vi) {
      const int chroma = (ui << kVBits) | vi;
      for (int yi = 0; yi < (1 << kYBits); ++yi) {
        const ColourClass c = class_at(thresholds, cell_centre(yi, kYBits),
                                       cell_centre(ui, kUBits), cell_centre(vi, kVBits));
        set_cell((chroma << kYBits) | yi, c);
      }
    }
  }
}

void ColourTable::set_cell(int index, ColourClass c) {
  table_[index] = c;
  if (c != kNoColour) chroma_any_[index >> kYBits] = 1;
}

}  // namespace stp::vision
