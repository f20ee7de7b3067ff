// The perception error report on hand-made truths and beliefs (arena/run/perception_report.h): what
// is scored and when (warm-up, seen and unseen ball, ids, wrapped headings, nearest opponents,
// detection ids), and the RMS arithmetic.
#include "arena/run/perception_report.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/camera_config.h"

namespace arena {
namespace {

using sim::wire::TeamColour;
using stp::tracking::TrackedWorld;

constexpr double kRadius = 0.09;

sim::RobotTruth robot(TeamColour team, int id, double x, double y, double theta = 0) {
  sim::RobotTruth r;
  r.team = team;
  r.id = id;
  r.pos_m = {x, y};
  r.theta_rad = theta;
  return r;
}

sim::WorldTruth truth_with_robots() {
  sim::WorldTruth t;
  t.ball.pos_m = {0.5, 0.5};
  t.robots = {robot(TeamColour::kYellow, 0, 0, 0, 3.1), robot(TeamColour::kYellow, 2, 1, 0),
              robot(TeamColour::kBlue, 0, -1, 0), robot(TeamColour::kBlue, 1, -1, 0.5)};
  return t;
}

TrackedWorld belief_of(const sim::WorldTruth& t) {
  TrackedWorld b;
  b.last_capture = t.now;
  b.ball.valid = true;
  b.ball.seen = true;
  b.ball.pos_m = t.ball.pos_m + sim::wire::Vec2{0.003, 0.004};  // 5 mm off
  for (const sim::RobotTruth& r : t.robots) {
    if (r.team == TeamColour::kYellow) {
      stp::tracking::OwnRobotBelief o;
      o.id = r.id;
      o.pos_m = r.pos_m;
      o.theta_rad = r.theta_rad;
      b.own.push_back(o);
    } else {
      stp::tracking::OpponentBelief o;
      o.track_id = r.id + 10;
      o.pos_m = r.pos_m + sim::wire::Vec2{0.002, 0};
      b.opponents.push_back(o);
    }
  }
  return b;
}

// A scorer that has had two frames delivered, so frame lines count.
PerceptionScorer warm_scorer() {
  PerceptionScorer s(TeamColour::kYellow, PerceptionMode::kPixels, kRadius);
  const sim::wire::DetectionFrame empty;
  s.add_detections(empty, {});
  s.add_detections(empty, {});
  return s;
}

TEST(ErrorStatsTest, RootMeanSquareAndMax) {
  ErrorStats e;
  EXPECT_EQ(e.rms(), 0.0);
  e.add(3);
  e.add(-4);
  EXPECT_EQ(e.count, 2);
  EXPECT_DOUBLE_EQ(e.rms(), std::sqrt(12.5));
  EXPECT_EQ(e.max, 4.0);
}

TEST(ErrorStatsTest, PercentilesSayWhatIsTypicalWhenAFewErrorsAreLarge) {
  // 95 errors of 2.2 mm and 5 of 1.5 m (a ball placed by the referee, seen late): the RMS is
  // ruled by the five, the median and the 95th percentile are not.
  ErrorStats e;
  EXPECT_EQ(e.percentile(0.5), 0.0);
  for (int i = 0; i < 95; ++i) e.add(0.0022);
  for (int i = 0; i < 5; ++i) e.add(-1.5);
  EXPECT_NEAR(e.rms(), std::sqrt((95 * 0.0022 * 0.0022 + 5 * 2.25) / 100), 1e-12);
  EXPECT_GT(e.rms(), 0.3);
  EXPECT_DOUBLE_EQ(e.percentile(0.5), 0.0025);  // the upper edge of 2.2 mm's 0.5 mm bin
  EXPECT_DOUBLE_EQ(e.percentile(0.95), 0.0025);
  EXPECT_DOUBLE_EQ(e.percentile(0.96), 1.5);  // past the last bin: the largest error
  EXPECT_DOUBLE_EQ(e.percentile(1.0), 1.5);
  ErrorStats one;
  one.add(0.0001);
  EXPECT_DOUBLE_EQ(one.percentile(0.5), 0.0001);  // never above the largest error
}

TEST(PerceptionScorerTest, LinesBeforeTheSecondFrameAreWarmUp) {
  PerceptionScorer s(TeamColour::kYellow, PerceptionMode::kPixels, kRadius);
  const sim::WorldTruth t = truth_with_robots();
  s.add_frame_line(t, {});
  s.add_detections({}, t);
  s.add_frame_line(t, belief_of(t));
  s.add_detections({}, t);
  s.add_frame_line(t, belief_of(t));
  EXPECT_EQ(s.report().warmup_lines, 2);
  EXPECT_EQ(s.report().frame_lines, 1);
}

TEST(PerceptionScorerTest, PerfectBeliefScoresZeroAndIdsRight) {
  PerceptionScorer s = warm_scorer();
  const sim::WorldTruth t = truth_with_robots();
  s.add_frame_line(t, belief_of(t));
  const PerceptionReport& r = s.report();
  EXPECT_NEAR(r.ball_seen_m.rms(), 0.005, 1e-12);
  EXPECT_EQ(r.ball_seen_fraction(), 1.0);
  EXPECT_EQ(r.own_position_m.count, 2);
  EXPECT_EQ(r.own_position_m.rms(), 0.0);
  EXPECT_EQ(r.own_ids_correct_fraction(), 1.0);
  EXPECT_NEAR(r.opponent_position_m.rms(), 0.002, 1e-12);
  EXPECT_EQ(r.opponents_missing, 0);
}

TEST(PerceptionScorerTest, OwnErrorsSplitIntoFreeAndInContact) {
  PerceptionScorer s = warm_scorer();
  // Yellow 0 at the centre is free; yellow 2 is 5 mm from touching blue 1 (centres 0.185 m
  // apart); yellow 3 is 5 mm from touching the side wall; yellow 4 is 2 cm clear of the end
  // wall, free.
  sim::WorldTruth t;
  t.robots = {robot(TeamColour::kYellow, 0, 0, 0), robot(TeamColour::kYellow, 2, 0.6, 0.5),
              robot(TeamColour::kBlue, 1, 0.785, 0.5), robot(TeamColour::kYellow, 3, 0, 1.055),
              robot(TeamColour::kYellow, 4, 1.29, -0.3)};
  TrackedWorld b = belief_of(t);
  for (auto& o : b.own) o.pos_m.x += o.id == 0 || o.id == 4 ? 0.001 : 0.004;
  s.add_frame_line(t, b);
  const PerceptionReport& r = s.report();
  EXPECT_EQ(r.own_free_m.count, 2);
  EXPECT_NEAR(r.own_free_m.rms(), 0.001, 1e-12);
  EXPECT_EQ(r.own_contact_m.count, 2);
  EXPECT_NEAR(r.own_contact_m.rms(), 0.004, 1e-12);
  EXPECT_EQ(r.own_position_m.count, 4);
}

TEST(PerceptionScorerTest, HeadingErrorsWrapAroundPi) {
  PerceptionScorer s = warm_scorer();
  const sim::WorldTruth t = truth_with_robots();  // yellow/0 heads 3.1 rad
  TrackedWorld b = belief_of(t);
  b.own[0].theta_rad = 3.1 - 2 * std::numbers::pi + 0.01;  // -3.17: 0.01 rad off
  s.add_frame_line(t, b);
  EXPECT_NEAR(s.report().own_theta_rad.max, 0.01, 1e-9);
}

TEST(PerceptionScorerTest, SwappedOrMissingIdsAreWrong) {
  PerceptionScorer s = warm_scorer();
  const sim::WorldTruth t = truth_with_robots();
  TrackedWorld swapped = belief_of(t);
  std::swap(swapped.own[0].id, swapped.own[1].id);
  s.add_frame_line(t, swapped);
  TrackedWorld missing = belief_of(t);
  missing.own.pop_back();
  s.add_frame_line(t, missing);
  TrackedWorld phantom = belief_of(t);
  phantom.own.push_back(phantom.own[0]);
  phantom.own.back().id = 4;
  s.add_frame_line(t, phantom);
  s.add_frame_line(t, belief_of(t));
  const PerceptionReport& r = s.report();
  EXPECT_EQ(r.own_ids_correct_lines, 1);
  EXPECT_EQ(r.own_missing, 1);
  EXPECT_EQ(r.own_expected, 8);
  EXPECT_NEAR(r.own_position_m.max, 1.0, 1e-12) << "a swap puts each id a metre off";
}

TEST(PerceptionScorerTest, UnseenAndMissingBallAreCountedApart) {
  PerceptionScorer s = warm_scorer();
  const sim::WorldTruth t = truth_with_robots();
  TrackedWorld unseen = belief_of(t);
  unseen.ball.seen = false;
  unseen.ball.pos_m = t.ball.pos_m + sim::wire::Vec2{0.02, 0};
  s.add_frame_line(t, unseen);
  TrackedWorld none = belief_of(t);
  none.ball.valid = false;
  s.add_frame_line(t, none);
  const PerceptionReport& r = s.report();
  EXPECT_EQ(r.ball_seen_m.count, 0);
  EXPECT_NEAR(r.ball_unseen_m.rms(), 0.02, 1e-12);
  EXPECT_EQ(r.ball_missing_lines, 1);
  EXPECT_EQ(r.ball_seen_fraction(), 0.0);
}

TEST(PerceptionScorerTest, OpponentsMatchTheNearestTrackOrAreMissing) {
  PerceptionScorer s = warm_scorer();
  const sim::WorldTruth t = truth_with_robots();
  TrackedWorld b = belief_of(t);
  b.opponents.resize(1);  // only the track of blue/0 at (-1, 0) is left
  s.add_frame_line(t, b);
  const PerceptionReport& r = s.report();
  EXPECT_EQ(r.opponents_expected, 2);
  EXPECT_EQ(r.opponents_missing, 1) << "blue/1 is 0.5 m from the only track";
  EXPECT_NEAR(r.opponent_position_m.rms(), 0.002, 1e-12);
}

TEST(PerceptionScorerTest, DetectionIdsAndErrorsAgainstTheCaptureTruth) {
  PerceptionScorer s(TeamColour::kYellow, PerceptionMode::kPixels, kRadius);
  const sim::WorldTruth t = truth_with_robots();
  sim::wire::DetectionFrame d;
  d.balls.push_back({t.ball.pos_m + sim::wire::Vec2{0, 0.001}, 1.0});
  d.own.push_back({0, {0.001, 0}, 3.1, 1.0, 0.0});                    // right
  d.own.push_back({0, {1.0, 0}, 0.0, 1.0, 0.0});                      // wrong: yellow/2 is there
  d.own.push_back({std::nullopt, {1.0, 0}, std::nullopt, 1.0, 0.0});  // no id
  d.opponents.push_back({std::nullopt, {-1, 0.003}, std::nullopt, 1.0, 0.0});
  s.add_detections(d, t);
  const PerceptionReport& r = s.report();
  EXPECT_EQ(r.own_detections, 3);
  EXPECT_EQ(r.own_detections_correct, 1);
  EXPECT_NEAR(r.own_detection_id_fraction(), 1.0 / 3, 1e-12);
  EXPECT_NEAR(r.own_detection_m.rms(), 0.001, 1e-12);
  EXPECT_NEAR(r.ball_detection_m.rms(), 0.001, 1e-12);
  EXPECT_NEAR(r.opponent_detection_m.rms(), 0.003, 1e-12);
}

TEST(PerceptionScorerTest, CalibrationCheckAgainstTheTrueCamera) {
  const sim::wire::CameraModel truth = sim::default_camera(TeamColour::kYellow);
  stp::CalibrationReport team;
  team.status = stp::vision::CalibrationStatus::kOk;
  team.model = truth;
  team.model.position_m.z += 0.004;
  team.rms_px = 0.1;
  const CalibrationCheck c = check_calibration(team, truth, sim::wire::FieldGeometry{}, 0.15);
  EXPECT_TRUE(c.ran);
  EXPECT_EQ(c.status, "ok");
  EXPECT_NEAR(c.position_error_m, 0.004, 1e-12);
  EXPECT_GT(c.field_error_max_m, 0.0);
  EXPECT_LT(c.field_error_max_m, 0.005)
      << "4 mm of height moves points at robot-top height by ~2 mm";
}

}  // namespace
}  // namespace arena
