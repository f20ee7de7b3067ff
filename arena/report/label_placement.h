// Where text labels go beside the things they name, so that no label leaves the picture or
// covers another label (`arena render`'s tactic labels; the replay page's script does the same
// in arena/report/replay/labels.js). A small greedy placement: labels are placed in order, each
// at the first of its candidate positions around its anchor (right, left, above, below, the four
// diagonals, then the same ring farther out) that lies inside the bounds and overlaps no label
// placed before it and no obstacle (the robots). When every candidate is taken, the label goes
// to the free place nearest its anchor on a grid over the bounds (a quarter of its width by half
// its height), covering obstacles as little as possible; only when the grid has no free place
// either does it take the candidate that overlaps least. Labels may cover an obstacle, and cover
// each other only when the bounds are full, but never leave the picture.
//
// Coordinates are the picture's: x to the right, y down, boxes by their top-left corner.
#pragma once

#include <vector>

namespace arena {

struct LabelBox {
  double x = 0.0;  // left
  double y = 0.0;  // top
  double w = 0.0;
  double h = 0.0;
};

// The overlap area of two boxes (0 when they only touch).
double overlap_area(const LabelBox& a, const LabelBox& b);
bool inside(const LabelBox& box, const LabelBox& bounds);

struct LabelRequest {
  double anchor_x = 0.0;  // the centre of the thing named
  double anchor_y = 0.0;
  double anchor_radius = 0.0;  // labels keep this far from the centre, plus gap
  double w = 0.0;              // the label's size
  double h = 0.0;
  double gap = 0.0;
};

// One box per request, in order. Labels wider or taller than the bounds are clamped to the
// bounds' top-left corner.
std::vector<LabelBox> place_labels(const std::vector<LabelRequest>& labels, const LabelBox& bounds,
                                   const std::vector<LabelBox>& obstacles);

}  // namespace arena
