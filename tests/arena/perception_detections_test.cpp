// The reduced perception mode: "perception": "detections" skips rendering,
// vision and calibration; each team's tracking gets sim::DetectionCamera's noisy detections
// with the same latency and drops. The report's detection errors (before tracking) are the
// configured noise: an RMS distance of sqrt(2) sigma (sigma per axis) and an RMS heading error
// of sigma; the tracked errors grow with the noise.
#include <gtest/gtest.h>

#include <cmath>

#include "perception_fixture.h"

namespace arena {
namespace {

using arena::testing::PerceptionRun;
using sim::wire::TeamColour;

PerceptionRun run_with_noise(const sim::DetectionNoise& noise) {
  Scenario s = arena::testing::shipped_scenario("perception_moving");
  s.perception.mode = PerceptionMode::kDetections;
  s.perception.detection_noise = noise;
  return arena::testing::run_perceiving(s, s.seed);
}

void expect_near_relative(double value, double expected, double tolerance, const char* what) {
  EXPECT_NEAR(value, expected, tolerance * expected) << what;
}

TEST(PerceptionDetectionsTest, RunsWithoutRenderingOrCalibration) {
  const PerceptionRun run = run_with_noise({});
  for (TeamColour team : sim::wire::kBothTeams) {
    const PerceptionReport& r = *run.report(team);
    EXPECT_EQ(r.mode, PerceptionMode::kDetections);
    EXPECT_FALSE(r.calibration.ran);
    EXPECT_EQ(r.calibration.status, "not_run");
    EXPECT_EQ(r.timing.vision_s, 0.0);
    EXPECT_GT(r.timing.processed, 110);
    EXPECT_GE(r.own_ids_correct_fraction(), 0.995);
  }
  const Json& vision = run.frames.at(30).at("teams").at("yellow").at("vision");
  EXPECT_EQ(vision.at("regions"), 0) << "no image, no regions";
  EXPECT_EQ(vision.at("own"), 4);
  EXPECT_EQ(vision.at("opponents"), 4);
  EXPECT_EQ(to_json(run.summary).at("perception").at("blue").at("mode"), "detections");
}

TEST(PerceptionDetectionsTest, DetectionErrorsAreTheConfiguredNoise) {
  const sim::DetectionNoise noise{0.004, 0.005, 0.03};
  const PerceptionRun run = run_with_noise(noise);
  for (TeamColour team : sim::wire::kBothTeams) {
    const PerceptionReport& r = *run.report(team);
    ASSERT_GT(r.ball_detection_m.count, 40);
    ASSERT_GT(r.own_detection_m.count, 400);
    // 50 to 500 samples: the RMS is within about 10 % of its expectation.
    expect_near_relative(r.ball_detection_m.rms(), std::sqrt(2.0) * noise.ball_sigma_m, 0.25,
                         "ball");
    expect_near_relative(r.own_detection_m.rms(), std::sqrt(2.0) * noise.robot_sigma_m, 0.15,
                         "own robots");
    expect_near_relative(r.own_detection_theta_rad.rms(), noise.robot_theta_sigma_rad, 0.15,
                         "own headings");
    expect_near_relative(r.opponent_detection_m.rms(), std::sqrt(2.0) * noise.robot_sigma_m, 0.15,
                         "opponents");
  }
}

TEST(PerceptionDetectionsTest, TrackedErrorsGrowWithTheNoise) {
  const PerceptionRun quiet = run_with_noise({});
  const PerceptionRun noisy = run_with_noise({0.004, 0.005, 0.03});
  for (TeamColour team : sim::wire::kBothTeams) {
    const PerceptionReport& q = *quiet.report(team);
    const PerceptionReport& n = *noisy.report(team);
    EXPECT_LT(q.own_position_m.rms(), 0.005);
    EXPECT_LT(q.ball_seen_m.rms(), 0.010);
    EXPECT_GT(n.own_position_m.rms(), q.own_position_m.rms());
    EXPECT_GT(n.own_theta_rad.rms(), q.own_theta_rad.rms());
    EXPECT_GT(n.opponent_position_m.rms(), q.opponent_position_m.rms());
    // Of the size of the noise: tracking neither removes it nor blows it up.
    EXPECT_LT(n.own_position_m.rms(), 4 * 0.005);
    EXPECT_GT(n.own_position_m.rms(), 0.3 * 0.005);
  }
}

}  // namespace
}  // namespace arena
