// One team's vision (paper, section 2.2.1): a camera frame in, the frame's detections out.
// The low level (colour table, runs, regions: CMVision) finds coloured blobs; the high level
// finds the ball, the team's own robots (id and heading from its marker pattern set) and the
// opponents (centre markers only), and puts them on the field through the team's calibrated
// camera model.
#pragma once

#include <vector>

#include "sim/wire/camera_frame.h"
#include "sim/wire/camera_model.h"
#include "sim/wire/detection_frame.h"
#include "sim/wire/marker_pattern.h"
#include "sim/wire/team_colour.h"
#include "stp/vision/ball_finder.h"
#include "stp/vision/colour_table.h"
#include "stp/vision/colour_thresholds.h"
#include "stp/vision/image_geometry.h"
#include "stp/vision/regions.h"
#include "stp/vision/robot_finder.h"

namespace stp::vision {

struct VisionConfig {
  ColourThresholds thresholds = default_colour_thresholds();
  sim::wire::PatternSet pattern = sim::wire::default_pattern_set();
  BallFinderConfig ball;
  RobotFinderConfig robots;
};

// Raw counts of one frame, for the match log.
struct VisionCounts {
  int regions = 0;  // all coloured regions
  int balls = 0;
  int own = 0;
  int opponents = 0;
  bool operator==(const VisionCounts&) const = default;
};

class Vision {
 public:
  Vision(const VisionConfig& config, sim::wire::TeamColour team,
         const sim::wire::CameraModel& camera);

  // The model found by calibration replaces the setup guess.
  void set_camera(const sim::wire::CameraModel& camera) { geometry_ = ImageGeometry(camera); }
  const ImageGeometry& geometry() const { return geometry_; }

  sim::wire::DetectionFrame process(const sim::wire::CameraFrame& frame);
  const VisionCounts& counts() const { return counts_; }
  const Segmenter& segmenter() const { return segmenter_; }
  const ColourTable& table() const { return table_; }

 private:
  VisionConfig config_;
  sim::wire::TeamColour team_;
  ColourTable table_;
  ImageGeometry geometry_;
  Segmenter segmenter_;
  std::vector<sim::wire::Paint> marker_paints_;
  VisionCounts counts_;
};

}  // namespace stp::vision
