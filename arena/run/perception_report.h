// The perception error report of one team: the team's belief judged
// against ground truth, for summary.json and the CLI.
//
// What is scored, and when:
// - At every frame line of the log (time t), the team's belief at t (what it would act on,
//   predicted through the latency) against the truth at t. Frame lines before the second frame
//   reached the team are counted as warm-up and not scored: a single frame gives positions but
//   no velocities, so a track's first prediction is off by its speed times the latency.
// - Ball: position error over the lines where the belief's ball is `seen` (a detection was used
//   in the last frame), and separately over the lines where it is not (predicted, or believed
//   on a dribbler); lines with no ball in the belief at all are counted as missing.
// - Own robots, matched by id: position error and heading error (wrapped to (-pi, pi]) of each
//   robot on the field that the belief has; a robot the belief lacks is counted as missing. A
//   line has its ids right when every own robot on the field is in the belief under its id,
//   within one robot radius of the truth, and the belief names no other id. The position error
//   is also split by situation: a robot in contact, its true centre within 1 cm of
//   touching a wall line of the field or another robot (of either team), and a free one.
// - Opponents: each true opponent is matched to the nearest believed opponent (several may pick
//   the same one, as in a crowd the nearest is what a team acts on); none within one robot
//   diameter is a missing opponent and is not in the position error.
// - Detections, before tracking: each delivered frame's detections against the truth at its
//   capture time (what vision, or the detections mode's noise, alone gets wrong). The best ball
//   detection against the ball; each own-robot detection's id is right when the nearest own
//   robot has that id and lies within one robot radius, and then its position and heading
//   errors are counted; each opponent detection against the nearest opponent. In the
//   detections mode these errors are the configured noise: an RMS distance of sqrt(2) sigma
//   (sigma per axis) and an RMS heading error of sigma.
// - Calibration: the team's camera model against the true one (the arena knows it): status,
//   reprojection RMS, the distance between the estimated and the true optical centre, and how
//   far apart the two models put points at robot-top height (what perception inherits).
// - Timing: the wall time of the team's perception per delivered frame (render + vision +
//   tracking), from PerceptionTiming.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "arena/io/json_reader.h"
#include "arena/io/perception_config.h"
#include "arena/run/profile.h"
#include "sim/truth.h"
#include "sim/wire/camera_model.h"
#include "sim/wire/detection_frame.h"
#include "sim/wire/field_geometry.h"
#include "sim/wire/team_colour.h"
#include "stp/team.h"
#include "stp/tracking/tracked_world.h"

namespace arena {

// Root mean square of errors (metres or radians), with their count, largest value and
// percentiles. The RMS of a whole match is ruled by a few large errors (a kick or a ball the
// referee placed, seen through the latency), so the median and the 95th percentile say what is
// typical. They come from a histogram of 0.5 mm (or 0.5 mrad) bins up to 0.5: exact to a bin,
// deterministic, and small; an error beyond the last bin counts as the largest error.
struct ErrorStats {
  static constexpr double kBin = 0.0005;
  static constexpr int kBins = 1000;
  std::int64_t count = 0;
  double sum_sq = 0.0;
  double max = 0.0;
  std::vector<std::int64_t> histogram;  // kBins + 1 counts once the first error is added
  void add(double error);
  double rms() const;  // 0 when there are no samples
  // The smallest bin edge below which at least a fraction q of the errors lie (at most max);
  // 0 when there are no samples.
  double percentile(double q) const;
};

struct CalibrationCheck {
  bool ran = false;     // false in the detections mode: there is no camera to calibrate
  std::string status;   // calibration_status_name(), "not_run" when !ran
  double rms_px = 0.0;  // reprojection error the team reports
  int samples = 0;
  double position_error_m = 0.0;   // |estimated optical centre - true optical centre|
  double field_error_max_m = 0.0;  // plane_disagreement at robot-top height, over the field
  double field_error_rms_m = 0.0;
};

struct PerceptionReport {
  sim::wire::TeamColour team = sim::wire::TeamColour::kYellow;
  PerceptionMode mode = PerceptionMode::kPixels;
  std::int64_t frame_lines = 0;   // scored
  std::int64_t warmup_lines = 0;  // before the second delivered frame: not scored

  std::int64_t ball_seen_lines = 0;
  std::int64_t ball_missing_lines = 0;  // no ball in the belief at all
  ErrorStats ball_seen_m;
  ErrorStats ball_unseen_m;

  std::int64_t own_expected = 0;  // (line, robot on the field) pairs
  std::int64_t own_missing = 0;
  std::int64_t own_ids_correct_lines = 0;
  ErrorStats own_position_m;
  ErrorStats own_theta_rad;
  ErrorStats own_free_m;     // own_position_m of the robots touching nothing
  ErrorStats own_contact_m;  // and of those touching a wall or a robot

  std::int64_t opponents_expected = 0;
  std::int64_t opponents_missing = 0;
  ErrorStats opponent_position_m;

  // Detections of the delivered frames, at their capture times.
  ErrorStats ball_detection_m;
  std::int64_t own_detections = 0;
  std::int64_t own_detections_correct = 0;
  ErrorStats own_detection_m;  // of the detections with the right id
  ErrorStats own_detection_theta_rad;
  ErrorStats opponent_detection_m;

  CalibrationCheck calibration;
  PerceptionTiming timing;

  double ball_seen_fraction() const;
  double own_ids_correct_fraction() const;   // of scored lines
  double own_detection_id_fraction() const;  // of own detections (1 when there were none)
  double perception_s_per_frame() const;     // render + vision + tracking per delivered frame
};

// Accumulates a report over a run.
class PerceptionScorer {
 public:
  // `robot_radius_m` sets the matching distances (one radius for own robots and detections,
  // one diameter for opponents); it and `field`'s walls say which robots are in contact.
  PerceptionScorer(sim::wire::TeamColour team, PerceptionMode mode, double robot_radius_m,
                   const sim::wire::FieldGeometry& field = {});

  // A frame line: the truth at t and the team's belief at t.
  void add_frame_line(const sim::WorldTruth& truth, const stp::tracking::TrackedWorld& belief);
  // A delivered frame's detections and the truth at its capture time.
  void add_detections(const sim::wire::DetectionFrame& detections,
                      const sim::WorldTruth& truth_at_capture);

  const PerceptionReport& report() const { return report_; }
  PerceptionReport& report() { return report_; }

 private:
  void score_ball(const sim::BallTruth& truth, const stp::tracking::BallBelief& ball);
  void score_own(const sim::WorldTruth& truth, const stp::tracking::TrackedWorld& belief);
  void score_opponents(const sim::WorldTruth& truth, const stp::tracking::TrackedWorld& belief);
  void score_own_detection(const sim::wire::RobotDetection& d, const sim::WorldTruth& truth);

  bool in_contact(const sim::WorldTruth& truth, const sim::RobotTruth& robot) const;

  double robot_radius_m_;
  sim::wire::FieldGeometry field_;
  std::int64_t frames_delivered_ = 0;  // add_detections() calls
  PerceptionReport report_;
};

// The team's calibration judged against the true camera model.
CalibrationCheck check_calibration(const stp::CalibrationReport& team_report,
                                   const sim::wire::CameraModel& truth,
                                   const sim::wire::FieldGeometry& field, double robot_height_m);

Json to_json(const PerceptionReport& report);

}  // namespace arena
