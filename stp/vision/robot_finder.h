// The high-level robot finder (paper, section 2.2.1): centre markers in the team colours, at
// robot-top height. Around each of the team's own centre markers, the identification markers
// are gathered and matched against the team's pattern set, giving id, position and heading
// (pattern_matcher.h). Opponents' patterns are unknown, so they are reported by their centre
// marker only: position, no id, no orientation.
#pragma once

#include <span>
#include <vector>

#include "sim/wire/detection_frame.h"
#include "sim/wire/marker_pattern.h"
#include "sim/wire/team_colour.h"
#include "stp/vision/image_geometry.h"
#include "stp/vision/regions.h"

namespace stp::vision {

struct RobotFinderConfig {
  double top_height_m = 0.15;           // robot tops (paper, Fig. 3: 15 cm tall)
  double centre_min_area_ratio = 0.35;  // of the centre marker's expected area
  double centre_max_area_ratio = 2.5;
  double marker_min_area_ratio = 0.25;  // of an id marker's expected area
  double marker_max_area_ratio = 3.0;
  double marker_search_radius_m = 0.075;  // id markers lie within this of the centre
  double max_fit_error_m = 0.012;         // a worse fit is not the pattern
  double min_separation_m = 0.12;         // two centre markers closer than this are one robot
};

struct RobotsFound {
  std::vector<sim::wire::RobotDetection> own;  // by id, at most one per id
  std::vector<sim::wire::RobotDetection> opponents;
};

// `marker_regions`: the regions of each paint the pattern set uses (each list largest first).
RobotsFound find_robots(std::span<const Region> own_centres,
                        std::span<const Region> opponent_centres,
                        std::span<const std::span<const Region>> marker_regions,
                        const ImageGeometry& geometry, const sim::wire::PatternSet& pattern,
                        const RobotFinderConfig& config);

}  // namespace stp::vision
