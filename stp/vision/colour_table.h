// The colour lookup table of CMVision (Bruce, Balch and Veloso 2000) as ssl-vision lays it
// out: a pixel's YUV value, cut to 4 bits of Y and 6 bits each of U and V, indexes 64K one-byte
// colour classes (paper, section 2.2.1: "a threshold mapping from pixel values to symbolic
// color"). Thresholding a pixel is then one load.
//
// Class ids: 0 is "no colour" (background); a Paint p is class p + 1, so every paint can be a
// class and the background needs no paint of its own.
//
// Layout: the index is U:6 | V:6 | Y:4 (Y lowest), not ssl-vision's Y-major order. The two
// pixels of a UYVY pair share U and V, so both of their lookups fall in the same 16-byte row
// of the table, i.e. one cache line; and a second, 4K-entry table answers "can any Y give a
// colour with this U and V?" so that the run encoder skips such pairs with one lookup.
//
// A cell of the table covers 16 Y levels and 4 U and V levels; it takes the class of the first
// threshold that contains the cell's centre (Y 16i + 7.5, U and V 4j + 1.5). Thresholds whose
// bounds sit on cell edges (as the defaults do) are reproduced exactly.
//
// Uniform boxes: for each class the table also grows boxes of YUV space in which every cell
// has that class: for the background, up to four, seeded at the thresholds' background hints;
// for a colour, one, seeded at the centre of its first threshold. A box is grown greedily, one
// layer of cells per side in turn (round robin) while the layer is uniform. The run encoder
// tests eight pixels at a time against the boxes of the class it is in (background or an open
// run) with SIMD compares, and passes over the green field, the black robot tops and the
// inside of long white runs without a lookup. The boxes only decide what may be passed over;
// the class of every pixel is still the table's.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "sim/wire/paint.h"
#include "stp/vision/colour_thresholds.h"

namespace stp::vision {

using ColourClass = std::uint8_t;

inline constexpr ColourClass kNoColour = 0;
inline constexpr int kColourClassCount = sim::wire::kPaintCount + 1;  // with kNoColour

constexpr ColourClass colour_class(sim::wire::Paint p) {
  return static_cast<ColourClass>(static_cast<int>(p) + 1);
}
constexpr std::optional<sim::wire::Paint> paint_of(ColourClass c) {
  if (c == kNoColour || c >= kColourClassCount) return std::nullopt;
  return static_cast<sim::wire::Paint>(c - 1);
}

class ColourTable {
 public:
  static constexpr int kYBits = 4, kUBits = 6, kVBits = 6;
  static constexpr int kSize = 1 << (kYBits + kUBits + kVBits);
  static constexpr int kChromaSize = 1 << (kUBits + kVBits);
  static constexpr std::size_t kMaxUniformBoxes = 4;

  // Every value maps to kNoColour.
  ColourTable();
  // Thresholds are taken as given; a caller that reads them from a file validates them first
  // (an inverted box or a bad radius only makes an empty class here).
  explicit ColourTable(const ColourThresholds& thresholds);

  ColourClass classify(std::uint8_t y, std::uint8_t u, std::uint8_t v) const {
    return table_[index(chroma_index(u, v), y)];
  }

  // The split index the run encoder uses: chroma once per UYVY pair, then Y per pixel.
  static constexpr int chroma_index(std::uint8_t u, std::uint8_t v) {
    return ((u >> (8 - kUBits)) << kVBits) | (v >> (8 - kVBits));
  }
  static constexpr int index(int chroma, std::uint8_t y) {
    return (chroma << kYBits) | (y >> (8 - kYBits));
  }
  ColourClass at(int index) const { return table_[index]; }
  // False when no Y gives a colour with this chroma: the pair is background whatever its Y.
  bool chroma_has_colour(int chroma) const { return chroma_any_[chroma] != 0; }
  // Boxes (8-bit levels, inclusive) inside which every value has class `c`.
  std::span<const YuvBox> uniform_boxes(ColourClass c) const {
    return {uniform_[c].boxes.data(), uniform_[c].count};
  }

  bool operator==(const ColourTable&) const = default;

 private:
  struct CellBox {
    std::array<int, 3> lo, hi;  // cell indices per axis: 0 Y, 1 U, 2 V
  };
  struct UniformBoxes {
    std::array<YuvBox, kMaxUniformBoxes> boxes{};
    std::size_t count = 0;
    bool operator==(const UniformBoxes&) const = default;
  };

  void set_cell(int index, ColourClass c);
  bool all_cells_are(ColourClass c, const CellBox& b) const;
  CellBox grow(ColourClass c, CellBox b) const;
  void add_uniform_box(ColourClass c, const CellBox& b);
  void build_background_boxes(const std::vector<YuvValue>& hints);
  void build_colour_boxes(const ColourThresholds& thresholds);

  std::array<ColourClass, kSize> table_{};
  std::array<std::uint8_t, kChromaSize> chroma_any_{};
  std::array<UniformBoxes, kColourClassCount> uniform_{};
};

}  // namespace stp::vision
