// The high-level ball finder (paper, section 2.2.1): among the orange regions, those whose
// size and shape fit a golf ball at that place in the image, best first.
//
// A ball beside a robot is partly hidden under the robot's edge (the robot is 150 mm tall, so
// off the camera's axis its top covers the carpet beyond its footprint) or under its dribbler
// housing. What shows is a sliver, sometimes cut in two by the housing. Pieces of orange closer
// together than merge_distance_m are one ball and are merged (areas summed, centroids weighted
// by area). A sliver down to min_area_ratio of a full disc is still reported: its centroid is
// off the ball's centre by up to about half a radius, toward the visible side, which is far
// better than no sighting at all, and its confidence says so. The confidence is the visible
// fraction of the ball: the region's area over a whole ball's at that place, at most 1 (a ball
// smeared by its motion is larger, but its centroid is good); tracking widens its measurement
// noise by it (stp/tracking/ball_filter.h). Less than that, or a ball on a dribbler, leaves no
// detection, and the tracker keeps the ball.
#pragma once

#include <span>
#include <vector>

#include "sim/wire/detection_frame.h"
#include "stp/vision/image_geometry.h"
#include "stp/vision/regions.h"

namespace stp::vision {

struct BallFinderConfig {
  double radius_m = 0.0215;  // the ball's centre is this high above the carpet
  // A whole ball's orange region covers this fraction of its disc: the pixels of its
  // anti-aliased edge fall outside the orange thresholds (over the field, on both default
  // cameras: 0.62 to 0.95, mean 0.81).
  double whole_area_ratio = 0.8;
  // Of a full disc's area at that place (about 40 px at the field's centre, a whole ball's
  // region about 32): a sliver of 10 % is 4 px, which colour noise does not make on its own
  // (no orange appears away from the ball in whole matches).
  double min_area_ratio = 0.1;
  double max_area_ratio = 3.0;  // larger: smeared balls are longer, but not this much
  double max_elongation = 4.0;  // bounding box length over width (smear at 4 m/s is about 2)
  // Centre to centre: pieces of one ball cut by a housing are less than a diameter apart.
  double merge_distance_m = 0.043;
  int max_candidates = 3;
};

std::vector<sim::wire::BallDetection> find_balls(std::span<const Region> orange,
                                                 const ImageGeometry& geometry,
                                                 const BallFinderConfig& config);

}  // namespace stp::vision
