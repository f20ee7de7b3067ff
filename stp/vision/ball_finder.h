// The high-level ball finder (paper, section 2.2.1): among the orange regions, those whose
// size and shape fit a golf ball at that place in the image, best first. A ball hidden under a
// robot's edge or on a dribbler leaves no region, or a sliver too small to pass, and is
// reported as not seen; the tracker then keeps it (stp/tracking).
#pragma once

#include <span>
#include <vector>

#include "sim/wire/detection_frame.h"
#include "stp/vision/image_geometry.h"
#include "stp/vision/regions.h"

namespace stp::vision {

struct BallFinderConfig {
  double radius_m = 0.0215;     // the ball's centre is this high above the carpet
  double min_area_ratio = 0.3;  // of a full disc's area at that place: smaller is a sliver
  double max_area_ratio = 3.0;  // larger: smeared balls are longer, but not this much
  double max_elongation = 4.0;  // bounding box length over width (smear at 4 m/s is about 2)
  int max_candidates = 3;
};

std::vector<sim::wire::BallDetection> find_balls(std::span<const Region> orange,
                                                 const ImageGeometry& geometry,
                                                 const BallFinderConfig& config);

}  // namespace stp::vision
