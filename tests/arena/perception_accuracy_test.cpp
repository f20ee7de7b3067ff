// Perception accuracy at default noise: the shipped scenario
// perception_moving (both teams idle, four robots of each colour driving curves, a spin, crossing
// paths and a square, a rolling ball that passes a robot and is caught on a dribbler) is run once
// in full pixel mode, and each team's perception report must show: calibration under a pixel,
// ball RMS error under 10 mm while visible, own robots under 5 mm and 2 degrees, own ids right
// in at least 99.5 % of frames. The log and summary must carry the beliefs and the report.
#include <gtest/gtest.h>

#include <memory>
#include <numbers>

#include "arena/io/number_format.h"
#include "perception_fixture.h"

namespace arena {
namespace {

using arena::testing::PerceptionRun;
using sim::wire::TeamColour;

constexpr double kDeg = std::numbers::pi / 180;

class PerceptionAccuracyTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scenario_ = std::make_unique<Scenario>(arena::testing::shipped_scenario("perception_moving"));
    run_ = std::make_unique<PerceptionRun>(
        arena::testing::run_perceiving(*scenario_, scenario_->seed));
  }
  static void TearDownTestSuite() {
    run_.reset();
    scenario_.reset();
  }
  static const PerceptionReport& report(TeamColour team) { return *run_->report(team); }

  static std::unique_ptr<Scenario> scenario_;
  static std::unique_ptr<PerceptionRun> run_;
};

std::unique_ptr<Scenario> PerceptionAccuracyTest::scenario_;
std::unique_ptr<PerceptionRun> PerceptionAccuracyTest::run_;

TEST_F(PerceptionAccuracyTest, BothTeamsPerceiveThroughPixels) {
  ASSERT_EQ(run_->summary.perception.size(), 2u);
  for (TeamColour team : sim::wire::kBothTeams) {
    EXPECT_EQ(report(team).mode, PerceptionMode::kPixels);
    EXPECT_EQ(report(team).warmup_lines, 3) << "frames at 0 and 1/30 s reach the team by 0.1 s";
    EXPECT_EQ(report(team).frame_lines + report(team).warmup_lines, run_->summary.frames);
    EXPECT_GT(report(team).timing.processed, 110);
  }
}

TEST_F(PerceptionAccuracyTest, CalibrationRecoversTheCameraWithinAPixel) {
  for (TeamColour team : sim::wire::kBothTeams) {
    const CalibrationCheck& c = report(team).calibration;
    EXPECT_TRUE(c.ran);
    EXPECT_EQ(c.status, "ok") << sim::wire::to_string(team);
    EXPECT_LT(c.rms_px, 1.0);
    EXPECT_LT(c.position_error_m, 0.010);
    EXPECT_LT(c.field_error_max_m, 0.001) << "what perception inherits at robot-top height";
  }
}

TEST_F(PerceptionAccuracyTest, BallUnder10MillimetresWhileVisible) {
  for (TeamColour team : sim::wire::kBothTeams) {
    const PerceptionReport& r = report(team);
    EXPECT_GE(r.ball_seen_m.count, 40) << "the ball rolls in view for 1.7 s";
    EXPECT_LT(r.ball_seen_m.rms(), 0.010) << sim::wire::to_string(team);
    EXPECT_EQ(r.ball_missing_lines, 0);
    // Held on a dribbler from about 1.8 s on: not seen, but still believed where it is.
    EXPECT_GE(r.ball_unseen_m.count, 40);
    EXPECT_LT(r.ball_unseen_m.rms(), 0.030);
  }
}

TEST_F(PerceptionAccuracyTest, OwnRobotsUnder5MillimetresAnd2Degrees) {
  for (TeamColour team : sim::wire::kBothTeams) {
    const PerceptionReport& r = report(team);
    EXPECT_EQ(r.own_position_m.count, 4 * r.frame_lines);
    EXPECT_LT(r.own_position_m.rms(), 0.005) << sim::wire::to_string(team);
    EXPECT_LT(r.own_theta_rad.rms(), 2 * kDeg) << sim::wire::to_string(team);
    EXPECT_EQ(r.own_missing, 0);
  }
}

TEST_F(PerceptionAccuracyTest, OwnIdsRightInAtLeast99_5PercentOfFrames) {
  for (TeamColour team : sim::wire::kBothTeams) {
    const PerceptionReport& r = report(team);
    EXPECT_GE(r.own_ids_correct_fraction(), 0.995) << sim::wire::to_string(team);
    EXPECT_GT(r.own_detections, 400);
    EXPECT_GE(r.own_detection_id_fraction(), 0.995);
  }
}

// Opponents come without ids or headings and their commands are unknown, so their prediction
// through the latency is constant-velocity: a few millimetres off while they accelerate.
TEST_F(PerceptionAccuracyTest, OpponentsTrackedWithinMillimetres) {
  for (TeamColour team : sim::wire::kBothTeams) {
    const PerceptionReport& r = report(team);
    EXPECT_LE(r.opponents_missing, r.opponents_expected / 100);
    EXPECT_LT(r.opponent_position_m.rms(), 0.008) << sim::wire::to_string(team);
    EXPECT_LT(r.opponent_detection_m.rms(), 0.003) << "vision's opponent centres";
  }
}

TEST_F(PerceptionAccuracyTest, FrameLinesCarryEachTeamsBeliefAndVisionCounts) {
  const Json& first = run_->frames.front();
  ASSERT_TRUE(first.contains("teams"));
  EXPECT_TRUE(first.at("teams").at("yellow").at("belief").at("ball").is_null())
      << "nothing has reached the team at t = 0";
  EXPECT_TRUE(first.at("teams").at("yellow").at("belief").at("own").empty());
  const Json& line = run_->frames.at(30);  // t = 1 s: the ball rolls in view
  for (const char* team : {"yellow", "blue"}) {
    const Json& t = line.at("teams").at(team);
    const Json& ball = t.at("belief").at("ball");
    EXPECT_TRUE(ball.at("seen").get<bool>());
    EXPECT_LT(arena::testing::distance(ball, line.at("ball").at("x").get<double>(),
                                       line.at("ball").at("y").get<double>()),
              0.01);
    ASSERT_EQ(t.at("belief").at("own").size(), 4u);
    for (const char* key : {"id", "x", "y", "theta", "vx", "vy"})
      EXPECT_TRUE(t.at("belief").at("own")[0].contains(key)) << key;
    ASSERT_EQ(t.at("belief").at("opponents").size(), 4u);
    for (const char* key : {"track", "x", "y", "vx", "vy"})
      EXPECT_TRUE(t.at("belief").at("opponents")[0].contains(key)) << key;
    EXPECT_GT(t.at("vision").at("regions").get<int>(), 8);
    EXPECT_EQ(t.at("vision").at("balls"), 1);
    EXPECT_EQ(t.at("vision").at("own"), 4);
    EXPECT_EQ(t.at("vision").at("opponents"), 4);
  }
}

TEST_F(PerceptionAccuracyTest, SummaryCarriesTheReportAndProfile) {
  const Json j = to_json(run_->summary);
  EXPECT_EQ(j.at("version"), kSummaryVersion);
  EXPECT_EQ(j.at("teams"), Json({{"yellow", "idle"}, {"blue", "idle"}}));
  const Json& yellow = j.at("perception").at("yellow");
  EXPECT_EQ(yellow.at("mode"), "pixels");
  EXPECT_EQ(yellow.at("ball").at("seen").at("rms_m"),
            round_for_log(report(TeamColour::kYellow).ball_seen_m.rms()));
  EXPECT_EQ(yellow.at("calibration").at("status"), "ok");
  EXPECT_GT(yellow.at("timing").at("per_frame_s").get<double>(), 0.0);
  for (const char* part : {"setup_s", "physics_s", "render_s", "vision_s", "tracking_s", "log_s"})
    EXPECT_GE(j.at("profile").at(part).get<double>(), 0.0) << part;
  EXPECT_GT(j.at("profile").at("render_s").get<double>(), 0.0);
  EXPECT_GT(j.at("speed_factor").get<double>(), 0.0);
}

}  // namespace
}  // namespace arena
