// Camera calibration (stp/vision/calibration.cpp) against the overhead camera renderer
// (sim/camera.cpp): from a rendered empty field at default noise the true parameters come back
// (position within 10 mm, angles within 0.2 degrees), the
// reprojection error is under 1 pixel RMS, and what perception needs, positions on the
// carpet and at robot-top height, is off by well under 2 mm anywhere on the field. Frames that
// are not an empty field fail with a status, and the same frame gives the same result.
#include "stp/vision/calibration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "sim/camera.h"
#include "sim/wire/random_stream.h"
#include "sim/world.h"

namespace stp::vision {
namespace {

using sim::wire::CameraFrame;
using sim::wire::CameraModel;
using sim::wire::TeamColour;

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kRobotTopM = 0.15;

// The empty field: the ball tucked into the +x goal, where no calibration feature is.
sim::WorldTruth empty_field() {
  sim::WorldTruth t;
  t.ball.pos_m = {1.52, 0.28};
  return t;
}

struct Rendered {
  CameraModel truth;
  CameraFrame frame;       // with sensor noise, illumination and jitter
  CameraFrame background;  // the noise-free static scene
};

Rendered render(const sim::WorldConfig& config, TeamColour team, const sim::WorldTruth& scene,
                std::uint64_t seed = 1) {
  sim::Camera cam(config.camera, config.field, config.robot, config.ball, team,
                  sim::wire::RandomStream(seed, "yellow/camera"));
  Rendered r;
  r.truth = cam.model();
  cam.render(scene, r.frame);
  r.background = r.frame;
  r.background.uyvy = cam.background();
  return r;
}

struct Tolerance {
  double position_m = 0.010;
  double angle_rad = 0.2 * kDeg;
  double focal_px = 2.5;  // 10 mm of height is 1.7 px of focal length at 3.5 m
  double k1 = 0.005;
  double rms_px = 1.0;
  double plane_m = 0.002;  // on the carpet and at robot-top height
};

std::string describe(const CalibrationResult& r, const CameraModel& t) {
  const CameraModel& m = r.model;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "%s: %s\n  position error %.2f %.2f %.2f mm, tilt error %.4f %.4f %.4f deg, "
                "focal error %.3f px, k1 error %.5f\n  rms %.4f px, %d of %d samples, %d rounds, "
                "%d iterations",
                calibration_status_name(r.status), r.message.c_str(),
                (m.position_m.x - t.position_m.x) * 1e3, (m.position_m.y - t.position_m.y) * 1e3,
                (m.position_m.z - t.position_m.z) * 1e3, (m.rx_rad - t.rx_rad) / kDeg,
                (m.ry_rad - t.ry_rad) / kDeg, (m.rz_rad - t.rz_rad) / kDeg, m.focal_px - t.focal_px,
                m.k1 - t.k1, r.rms_px, r.inliers, r.samples, r.rounds, r.iterations);
  return buf;
}

void expect_recovered(const CalibrationResult& r, const CameraModel& truth,
                      const sim::wire::FieldGeometry& field, const Tolerance& tol = {}) {
  SCOPED_TRACE(describe(r, truth));
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r.converged);
  const CameraModel& m = r.model;
  EXPECT_NEAR(m.position_m.x, truth.position_m.x, tol.position_m);
  EXPECT_NEAR(m.position_m.y, truth.position_m.y, tol.position_m);
  EXPECT_NEAR(m.position_m.z, truth.position_m.z, tol.position_m);
  EXPECT_NEAR(m.rx_rad, truth.rx_rad, tol.angle_rad);
  EXPECT_NEAR(m.ry_rad, truth.ry_rad, tol.angle_rad);
  EXPECT_NEAR(m.rz_rad, truth.rz_rad, tol.angle_rad);
  EXPECT_NEAR(m.focal_px, truth.focal_px, tol.focal_px);
  EXPECT_NEAR(m.k1, truth.k1, tol.k1);
  EXPECT_LT(r.rms_px, tol.rms_px);
  EXPECT_GT(r.inliers, 0.9 * r.samples);
  for (double z : {0.0, kRobotTopM}) {
    const PlaneDisagreement d = plane_disagreement(truth, m, field, z);
    std::printf("  plane z = %.2f m: max %.3f mm, rms %.3f mm over %d points\n", z, d.max_m * 1e3,
                d.rms_m * 1e3, d.points);
    EXPECT_LT(d.max_m, tol.plane_m) << "at z = " << z;
  }
}

class CalibrationTest : public ::testing::Test {
 protected:
  sim::WorldConfig config;
  CameraModel guess = initial_guess(3.5, 570.0);
};

TEST_F(CalibrationTest, RecoversBothDefaultCamerasFromNoisyFrames) {
  for (TeamColour team : sim::wire::kBothTeams) {
    SCOPED_TRACE(std::string(sim::wire::to_string(team)));
    const Rendered r = render(config, team, empty_field());
    const CalibrationResult result = calibrate_camera(r.frame, config.field, guess);
    std::printf("%s camera: %s\n", std::string(sim::wire::to_string(team)).c_str(),
                describe(result, r.truth).c_str());
    expect_recovered(result, r.truth, config.field);
    EXPECT_LT(result.rms_px, 0.2);
  }
}

TEST_F(CalibrationTest, RecoversTheCameraFromTheNoiseFreeBackground) {
  const Rendered r = render(config, TeamColour::kYellow, empty_field());
  expect_recovered(calibrate_camera(r.background, config.field, guess), r.truth, config.field);
}

TEST_F(CalibrationTest, RecoversPerturbedCamerasFromRoughGuesses) {
  struct Case {
    sim::wire::Vec3 position_m;
    double rx, ry, rz, focal_px, k1;
    CameraModel guess;
  };
  CameraModel low = initial_guess(3.3, 600.0), high = initial_guess(3.7, 560.0);
  high.position_m.x = 0.1;
  const Case cases[] = {
      {{0.10, -0.08, 3.60}, 0.015, -0.012, 0.02, 595.0, -0.07, high},
      {{-0.12, 0.09, 3.40}, -0.02, 0.018, -0.03, 570.0, -0.04, low},
      {{0.15, -0.10, 3.50}, -0.03, -0.02, 0.05, 580.0, -0.06, guess},
  };
  for (const Case& c : cases) {
    sim::WorldConfig perturbed = config;
    CameraModel& m = perturbed.camera.models[sim::wire::index(TeamColour::kBlue)];
    m.position_m = c.position_m;
    m.rx_rad = c.rx, m.ry_rad = c.ry, m.rz_rad = c.rz;
    m.focal_px = c.focal_px, m.k1 = c.k1;
    const Rendered r = render(perturbed, TeamColour::kBlue, empty_field(), 5);
    const CalibrationResult result = calibrate_camera(r.frame, config.field, c.guess);
    std::printf("perturbed camera: %s\n", describe(result, r.truth).c_str());
    expect_recovered(result, r.truth, config.field);
  }
}

TEST_F(CalibrationTest, ReportsEveryFeatureKindAndSmallUncertainties) {
  const Rendered r = render(config, TeamColour::kYellow, empty_field());
  const CalibrationResult result = calibrate_camera(r.frame, config.field, guess);
  ASSERT_TRUE(result.ok()) << result.message;
  for (int k = 0; k < kEdgeKindCount; ++k) {
    const EdgeKindStats& s = result.per_kind[k];
    std::printf("  %-17s %5d samples, rms %.4f px, mean %+.4f px\n",
                edge_kind_name(static_cast<EdgeKind>(k)), s.samples, s.rms_px, s.mean_px);
    EXPECT_GT(s.samples, 500) << edge_kind_name(static_cast<EdgeKind>(k));
    EXPECT_LT(s.rms_px, 0.3);
    EXPECT_LT(std::abs(s.mean_px), 0.05);
  }
  // The covariance says the 10 mm target is met with room to spare; it ignores biases, which
  // the tests above bound.
  EXPECT_LT(result.sigma.z_m, 0.003);
  EXPECT_LT(result.sigma.x_m, 0.001);
  EXPECT_LT(result.sigma.rx_rad, 0.02 * kDeg);
  EXPECT_GT(result.sigma.focal_px, 0.0);
}

TEST_F(CalibrationTest, KeepsTheGuessedDistortionWhenAsked) {
  const Rendered r = render(config, TeamColour::kYellow, empty_field());
  CalibrationConfig fixed_k1;
  fixed_k1.fit_distortion = false;
  CameraModel with_k1 = guess;
  with_k1.k1 = r.truth.k1;  // e.g. from the lens's data sheet
  const CalibrationResult result = calibrate_camera(r.frame, config.field, with_k1, fixed_k1);
  EXPECT_EQ(result.model.k1, r.truth.k1);
  EXPECT_EQ(result.sigma.k1, 0.0);
  expect_recovered(result, r.truth, config.field);
}

TEST_F(CalibrationTest, ToleratesRobotsOnTheField) {
  sim::WorldTruth scene = empty_field();
  scene.ball.pos_m = {0.3, -0.2};
  for (int i = 0; i < 10; ++i) {
    sim::RobotTruth robot;
    robot.team = i < 5 ? TeamColour::kYellow : TeamColour::kBlue;
    robot.id = i % 5;
    robot.pos_m = {-1.2 + 0.27 * i, (i % 2 == 0 ? 0.6 : -0.5) + 0.05 * i};
    robot.theta_rad = 0.6 * i;
    scene.robots.push_back(robot);
  }
  const Rendered r = render(config, TeamColour::kYellow, scene);
  expect_recovered(calibrate_camera(r.frame, config.field, guess), r.truth, config.field);
}

TEST_F(CalibrationTest, SameFrameGivesTheSameResult) {
  const Rendered r = render(config, TeamColour::kBlue, empty_field(), 3);
  const CalibrationResult a = calibrate_camera(r.frame, config.field, guess);
  const CalibrationResult b = calibrate_camera(r.frame, config.field, guess);
  ASSERT_TRUE(a.ok()) << a.message;
  EXPECT_EQ(a.model, b.model);
  EXPECT_EQ(a.rms_px, b.rms_px);
  EXPECT_EQ(a.samples, b.samples);
  EXPECT_EQ(a.inliers, b.inliers);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.message, b.message);
}

CameraFrame filled(std::uint8_t y) {
  CameraFrame f;
  f.uyvy.assign(static_cast<size_t>(f.width_px) * f.height_px * 2, 128);
  for (size_t i = 1; i < f.uyvy.size(); i += 2) f.uyvy[i] = y;
  return f;
}

TEST_F(CalibrationTest, FramesThatAreNotAnEmptyFieldFailWithAStatus) {
  CameraFrame noise = filled(0);
  sim::wire::RandomStream stream(11, "calibration_test/noise");
  for (auto& byte : noise.uyvy) byte = static_cast<std::uint8_t>(stream.below(256));
  const struct {
    const char* name;
    CameraFrame frame;
  } frames[] = {{"black", filled(0)}, {"white", filled(255)}, {"noise", noise}};
  for (const auto& f : frames) {
    const CalibrationResult r = calibrate_camera(f.frame, config.field, guess);
    EXPECT_FALSE(r.ok()) << f.name;
    EXPECT_EQ(r.status, CalibrationStatus::kTooFewFeatures) << f.name << ": " << r.message;
    EXPECT_FALSE(r.message.empty());
    EXPECT_EQ(r.model, guess) << f.name;
  }
}

TEST_F(CalibrationTest, AFrameOfTheWrongSizeIsABadFrame) {
  CameraFrame f = filled(90);
  f.uyvy.resize(100);
  EXPECT_EQ(calibrate_camera(f, config.field, guess).status, CalibrationStatus::kBadFrame);
  CameraFrame small = filled(90);
  small.width_px = 320;
  EXPECT_EQ(calibrate_camera(small, config.field, guess).status, CalibrationStatus::kBadFrame);
}

TEST_F(CalibrationTest, AGuessFarFromTheCameraFailsWithAStatus) {
  const Rendered r = render(config, TeamColour::kYellow, empty_field());
  CameraModel turned = guess;
  turned.rz_rad = std::numbers::pi / 2;  // the image taken a quarter turn off
  const CalibrationResult result = calibrate_camera(r.frame, config.field, turned);
  EXPECT_FALSE(result.ok());
  EXPECT_FALSE(result.message.empty());
}

TEST(PlaneDisagreementTest, IsZeroForTheSameModelAndGrowsWithAShift) {
  const sim::wire::FieldGeometry field;
  const CameraModel m = sim::default_camera(TeamColour::kYellow);
  EXPECT_LT(plane_disagreement(m, m, field, 0.0).max_m, 1e-9);
  CameraModel shifted = m;
  shifted.position_m.x += 0.004;
  const PlaneDisagreement d = plane_disagreement(m, shifted, field, 0.0);
  EXPECT_NEAR(d.max_m, 0.004, 1e-6);  // a pure shift moves every ground point by as much
  EXPECT_GT(d.points, 1000);
}

TEST(FieldFeaturesTest, WallsComeFirstAndEdgesRunOutwards) {
  const sim::wire::FieldGeometry field;
  const std::vector<FieldFeature> features = field_features(field);
  ASSERT_EQ(features.size(),
            4u + 10u);  // 4 walls; centre line, circle, 2 x (front, 2 sides, goal line)
  for (size_t i = 0; i < features.size(); ++i) {
    const FieldFeature& f = features[i];
    SCOPED_TRACE(f.name);
    EXPECT_EQ(f.is_wall, i < 4);
    ASSERT_EQ(f.tones.size(), f.edges.size() + 1);
    EXPECT_FALSE(f.spans.empty());
    for (size_t e = 1; e < f.edges.size(); ++e) {
      // Going outwards the coordinate grows in the outward direction (or stays, going up).
      const double a = f.edges[e - 1].value_m * f.edges[e - 1].side;
      const double b = f.edges[e].value_m * f.edges[e].side;
      EXPECT_GE(b, a);
      EXPECT_GE(f.edges[e].z_m, f.edges[e - 1].z_m);
    }
    for (const ParameterSpan& s : f.spans) EXPECT_LT(s.from, s.to);
  }
  // The wall tops are at the wall height: the features that make the height observable.
  EXPECT_EQ(features[0].edges[2].z_m, field.wall_height_m);
  EXPECT_EQ(features[0].edges[3].value_m, field.half_length() + field.wall_thickness_m);
}

}  // namespace
}  // namespace stp::vision
