// The perception error report; see perception_report.h for what is scored and when.
#include "arena/run/perception_report.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "arena/io/number_format.h"
#include "sim/wire/angle.h"
#include "stp/vision/calibration.h"

namespace arena {

namespace {

using sim::wire::Vec2;

// A robot whose centre is this close to touching a wall or another robot is in contact: the
// scripted pushes and the scrums of a game keep robots within it, a free robot passing by
// leaves it within a frame or two.
constexpr double kContactGapM = 0.01;

double fraction(std::int64_t part, std::int64_t whole, double if_empty) {
  return whole > 0 ? static_cast<double>(part) / static_cast<double>(whole) : if_empty;
}

const stp::tracking::OwnRobotBelief* find_own(const stp::tracking::TrackedWorld& belief, int id) {
  for (const auto& r : belief.own) {
    if (r.id == id) return &r;
  }
  return nullptr;
}

// The truth's robot of `team` nearest to p, if any.
const sim::RobotTruth* nearest_robot(const sim::WorldTruth& truth, sim::wire::TeamColour team,
                                     Vec2 p) {
  const sim::RobotTruth* best = nullptr;
  double best_d = std::numeric_limits<double>::infinity();
  for (const sim::RobotTruth& r : truth.robots) {
    const double d = (r.pos_m - p).norm();
    if (r.team == team && d < best_d) best = &r, best_d = d;
  }
  return best;
}

Json stats_json(const ErrorStats& s, const char* unit) {
  Json j = Json::object();
  if (s.count == 0) {
    // No sample, no error: null reads as unknown, where 0 would read as perfect.
    for (const char* figure : {"rms_", "max_", "median_", "p95_"})
      j[figure + std::string(unit)] = nullptr;
    j["samples"] = 0;
    return j;
  }
  j[std::string("rms_") + unit] = round_for_log(s.rms());
  j[std::string("max_") + unit] = round_for_log(s.max);
  j[std::string("median_") + unit] = round_for_log(s.percentile(0.5));
  j[std::string("p95_") + unit] = round_for_log(s.percentile(0.95));
  j["samples"] = s.count;
  return j;
}

Json calibration_json(const CalibrationCheck& c) {
  Json j = Json::object();
  j["status"] = c.status;
  if (!c.ran) return j;
  j["rms_px"] = round_for_log(c.rms_px);
  j["samples"] = c.samples;
  j["position_error_m"] = round_for_log(c.position_error_m);
  j["field_error_max_m"] = round_for_log(c.field_error_max_m);
  j["field_error_rms_m"] = round_for_log(c.field_error_rms_m);
  return j;
}

Json timing_json(const PerceptionReport& r) {
  const PerceptionTiming& t = r.timing;
  Json j = Json::object();
  j["frames_captured"] = t.captured;
  j["frames_dropped"] = t.dropped;
  j["frames_processed"] = t.processed;
  j["setup_s"] = round_for_log(t.setup_s);
  j["render_s"] = round_for_log(t.render_s);
  j["vision_s"] = round_for_log(t.vision_s);
  j["tracking_s"] = round_for_log(t.tracking_s);
  j["per_frame_s"] = round_for_log(r.perception_s_per_frame());
  return j;
}

}  // namespace

void ErrorStats::add(double error) {
  ++count;
  sum_sq += error * error;
  max = std::max(max, std::abs(error));
  if (histogram.empty()) histogram.assign(kBins + 1, 0);
  const double bin = std::floor(std::abs(error) / kBin);
  ++histogram[bin < kBins ? static_cast<std::size_t>(bin) : kBins];
}

double ErrorStats::percentile(double q) const {
  if (count == 0) return 0.0;
  const auto need = static_cast<std::int64_t>(std::ceil(q * static_cast<double>(count)));
  std::int64_t seen = 0;
  for (int b = 0; b < kBins; ++b) {
    seen += histogram[static_cast<std::size_t>(b)];
    if (seen >= need) return std::min(max, (b + 1) * kBin);
  }
  return max;
}

double ErrorStats::rms() const {
  return count > 0 ? std::sqrt(sum_sq / static_cast<double>(count)) : 0.0;
}

double PerceptionReport::ball_seen_fraction() const {
  return fraction(ball_seen_lines, frame_lines, 0.0);
}
double PerceptionReport::own_ids_correct_fraction() const {
  return fraction(own_ids_correct_lines, frame_lines, 0.0);
}
double PerceptionReport::own_detection_id_fraction() const {
  return fraction(own_detections_correct, own_detections, 1.0);
}
double PerceptionReport::perception_s_per_frame() const {
  const double total = timing.render_s + timing.vision_s + timing.tracking_s;
  return timing.processed > 0 ? total / static_cast<double>(timing.processed) : 0.0;
}

PerceptionScorer::PerceptionScorer(sim::wire::TeamColour team, PerceptionMode mode,
                                   double robot_radius_m, const sim::wire::FieldGeometry& field)
    : robot_radius_m_(robot_radius_m), field_(field) {
  report_.team = team;
  report_.mode = mode;
}

void PerceptionScorer::add_frame_line(const sim::WorldTruth& truth,
                                      const stp::tracking::TrackedWorld& belief) {
  if (frames_delivered_ < 2) {
    ++report_.warmup_lines;
    return;
  }
  ++report_.frame_lines;
  score_ball(truth.ball, belief.ball);
  score_own(truth, belief);
  score_opponents(truth, belief);
}

void PerceptionScorer::score_ball(const sim::BallTruth& truth,
                                  const stp::tracking::BallBelief& ball) {
  if (!ball.valid) {
    ++report_.ball_missing_lines;
    return;
  }
  const double error = (ball.pos_m - truth.pos_m).norm();
  if (ball.seen) {
    ++report_.ball_seen_lines;
    report_.ball_seen_m.add(error);
  } else {
    report_.ball_unseen_m.add(error);
  }
}

void PerceptionScorer::score_own(const sim::WorldTruth& truth,
                                 const stp::tracking::TrackedWorld& belief) {
  bool ids_right = true;
  int on_field = 0;
  for (const sim::RobotTruth& r : truth.robots) {
    if (r.team != report_.team) continue;
    ++on_field;
    ++report_.own_expected;
    const stp::tracking::OwnRobotBelief* b = find_own(belief, r.id);
    if (b == nullptr) {
      ++report_.own_missing;
      ids_right = false;
      continue;
    }
    const double error = (b->pos_m - r.pos_m).norm();
    report_.own_position_m.add(error);
    (in_contact(truth, r) ? report_.own_contact_m : report_.own_free_m).add(error);
    report_.own_theta_rad.add(sim::wire::wrap_angle(b->theta_rad - r.theta_rad));
    if (error > robot_radius_m_) ids_right = false;
  }
  // Every believed id is one of the robots found above: no extra or phantom ids.
  if (static_cast<int>(belief.own.size()) != on_field) ids_right = false;
  if (ids_right) ++report_.own_ids_correct_lines;
}

bool PerceptionScorer::in_contact(const sim::WorldTruth& truth,
                                  const sim::RobotTruth& robot) const {
  // The wall lines of the playing surface (a goal's mouth counts as wall: the robot is at the
  // goal line, which is where it stops or is stopped).
  const double wall = std::min(field_.half_length() - std::abs(robot.pos_m.x),
                               field_.half_width() - std::abs(robot.pos_m.y));
  if (wall < robot_radius_m_ + kContactGapM) return true;
  for (const sim::RobotTruth& o : truth.robots) {
    if (&o == &robot) continue;
    if ((o.pos_m - robot.pos_m).norm() < 2 * robot_radius_m_ + kContactGapM) return true;
  }
  return false;
}

void PerceptionScorer::score_opponents(const sim::WorldTruth& truth,
                                       const stp::tracking::TrackedWorld& belief) {
  for (const sim::RobotTruth& r : truth.robots) {
    if (r.team == report_.team) continue;
    ++report_.opponents_expected;
    double best = std::numeric_limits<double>::infinity();
    for (const auto& o : belief.opponents) best = std::min(best, (o.pos_m - r.pos_m).norm());
    if (best > 2 * robot_radius_m_) {
      ++report_.opponents_missing;
    } else {
      report_.opponent_position_m.add(best);
    }
  }
}

void PerceptionScorer::add_detections(const sim::wire::DetectionFrame& detections,
                                      const sim::WorldTruth& truth) {
  ++frames_delivered_;
  if (!detections.balls.empty()) {
    report_.ball_detection_m.add((detections.balls.front().pos_m - truth.ball.pos_m).norm());
  }
  for (const sim::wire::RobotDetection& d : detections.own) score_own_detection(d, truth);
  const sim::wire::TeamColour opponent = sim::wire::opponent(report_.team);
  for (const sim::wire::RobotDetection& d : detections.opponents) {
    if (const sim::RobotTruth* r = nearest_robot(truth, opponent, d.pos_m)) {
      report_.opponent_detection_m.add((r->pos_m - d.pos_m).norm());
    }
  }
}

void PerceptionScorer::score_own_detection(const sim::wire::RobotDetection& d,
                                           const sim::WorldTruth& truth) {
  ++report_.own_detections;
  const sim::RobotTruth* r = nearest_robot(truth, report_.team, d.pos_m);
  if (!d.id || r == nullptr || r->id != *d.id) return;
  const double error = (r->pos_m - d.pos_m).norm();
  if (error > robot_radius_m_) return;
  ++report_.own_detections_correct;
  report_.own_detection_m.add(error);
  if (d.theta_rad)
    report_.own_detection_theta_rad.add(sim::wire::wrap_angle(*d.theta_rad - r->theta_rad));
}

CalibrationCheck check_calibration(const stp::CalibrationReport& team_report,
                                   const sim::wire::CameraModel& truth,
                                   const sim::wire::FieldGeometry& field, double robot_height_m) {
  CalibrationCheck c;
  c.ran = true;
  c.status = stp::vision::calibration_status_name(team_report.status);
  c.rms_px = team_report.rms_px;
  c.samples = team_report.samples;
  const sim::wire::Vec3 d = team_report.model.position_m - truth.position_m;
  c.position_error_m = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
  const stp::vision::PlaneDisagreement plane =
      stp::vision::plane_disagreement(truth, team_report.model, field, robot_height_m);
  c.field_error_max_m = plane.max_m;
  c.field_error_rms_m = plane.rms_m;
  return c;
}

Json to_json(const PerceptionReport& r) {
  Json j = Json::object();
  j["mode"] = std::string(to_string(r.mode));
  j["frame_lines"] = r.frame_lines;
  j["warmup_lines"] = r.warmup_lines;

  Json ball = Json::object();
  ball["seen_fraction"] = round_for_log(r.ball_seen_fraction());
  ball["missing_lines"] = r.ball_missing_lines;
  ball["seen"] = stats_json(r.ball_seen_m, "m");
  ball["unseen"] = stats_json(r.ball_unseen_m, "m");
  j["ball"] = std::move(ball);

  Json own = Json::object();
  own["position"] = stats_json(r.own_position_m, "m");
  own["theta"] = stats_json(r.own_theta_rad, "rad");
  own["free"] = stats_json(r.own_free_m, "m");
  own["contact"] = stats_json(r.own_contact_m, "m");
  own["expected"] = r.own_expected;
  own["missing"] = r.own_missing;
  own["ids_correct_fraction"] = round_for_log(r.own_ids_correct_fraction());
  j["own"] = std::move(own);

  Json opponents = Json::object();
  opponents["position"] = stats_json(r.opponent_position_m, "m");
  opponents["expected"] = r.opponents_expected;
  opponents["missing"] = r.opponents_missing;
  j["opponents"] = std::move(opponents);

  Json detections = Json::object();
  detections["ball"] = stats_json(r.ball_detection_m, "m");
  detections["own"] = stats_json(r.own_detection_m, "m");
  detections["own_theta"] = stats_json(r.own_detection_theta_rad, "rad");
  detections["own_count"] = r.own_detections;
  detections["own_id_fraction"] = round_for_log(r.own_detection_id_fraction());
  detections["opponents"] = stats_json(r.opponent_detection_m, "m");
  j["detections"] = std::move(detections);

  j["calibration"] = calibration_json(r.calibration);
  j["timing"] = timing_json(r);
  return j;
}

}  // namespace arena
