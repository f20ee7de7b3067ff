// The geometry packet (arena/ssl/ssl_geometry.h): ssl-vision's camera model, rebuilt here from
// its published equations (field to camera by R(q) p + t, distortion solved from
// r_u = r_d (1 + d r_d^2)), puts every field point within 0.15 pixel of where our camera model
// puts it (the two one-coefficient distortions differ in their higher terms); the field has the
// 2004 sizes and the league's line names.
#include "arena/ssl/ssl_geometry.h"

#include <gtest/gtest.h>

#include <cmath>

namespace arena::ssl {
namespace {

struct V3 {
  double x, y, z;
};

// ssl-vision's rotation of a vector by q = (x, y, z, w).
V3 rotate(const SSL_GeometryCameraCalibration& c, V3 v) {
  const double x = c.q0(), y = c.q1(), z = c.q2(), w = c.q3();
  return {(1 - 2 * (y * y + z * z)) * v.x + 2 * (x * y - w * z) * v.y + 2 * (x * z + w * y) * v.z,
          2 * (x * y + w * z) * v.x + (1 - 2 * (x * x + z * z)) * v.y + 2 * (y * z - w * x) * v.z,
          2 * (x * z - w * y) * v.x + 2 * (y * z + w * x) * v.y + (1 - 2 * (x * x + y * y)) * v.z};
}

// A field point (mm) to a pixel the way ssl-vision does: the distorted radius solves
// r_u = r_d (1 + d r_d^2), here by bisection.
std::pair<double, double> ssl_vision_pixel(const SSL_GeometryCameraCalibration& c, V3 p_mm) {
  const V3 r = rotate(c, p_mm);
  const V3 cam{r.x + c.tx(), r.y + c.ty(), r.z + c.tz()};
  const double ux = cam.x / cam.z, uy = cam.y / cam.z, ru = std::hypot(ux, uy);
  double lo = 0, hi = ru;
  for (int i = 0; i < 100; ++i) {
    const double mid = (lo + hi) / 2;
    (mid * (1 + c.distortion() * mid * mid) < ru ? lo : hi) = mid;
  }
  const double scale = ru > 0 ? lo / ru : 1.0;
  return {c.focal_length() * ux * scale + c.principal_point_x(),
          c.focal_length() * uy * scale + c.principal_point_y()};
}

TEST(SslGeometryTest, CalibrationProjectsLikeOurCameraModel) {
  sim::wire::CameraModel model;
  model.position_m = {0.04, -0.03, 3.5};
  model.rx_rad = 0.012;
  model.ry_rad = -0.008;
  model.rz_rad = 0.006;
  model.focal_px = 580.5;
  model.k1 = -0.06;
  const SSL_GeometryCameraCalibration c = to_ssl(model, 1);
  EXPECT_EQ(c.camera_id(), 1u);
  EXPECT_NEAR(c.distortion(), 0.06, 0.01);  // d is about -k1
  EXPECT_NEAR(c.derived_camera_world_tz(), 3500.0, 1e-3);
  double worst_px = 0.0;
  for (double x = -1.4; x <= 1.4; x += 0.2) {
    for (double y = -1.15; y <= 1.15; y += 0.23) {
      for (double z : {0.0, 0.15}) {
        const auto ours = model.project({x, y, z});
        ASSERT_TRUE(ours);
        const auto theirs = ssl_vision_pixel(c, {x * 1000, y * 1000, z * 1000});
        worst_px = std::max(worst_px, std::hypot(ours->u - theirs.first, ours->v - theirs.second));
      }
    }
  }
  EXPECT_LT(worst_px, 0.15);
}

TEST(SslGeometryTest, QuaternionOfAHalfTurnAboutX) {
  sim::wire::Mat3 r;  // the straight-down camera: x kept, y and z reversed
  r.m[1][1] = -1;
  r.m[2][2] = -1;
  const Quaternion q = quaternion_of(r);
  EXPECT_NEAR(std::abs(q.x), 1.0, 1e-12);
  EXPECT_NEAR(q.y, 0.0, 1e-12);
  EXPECT_NEAR(q.z, 0.0, 1e-12);
  EXPECT_NEAR(q.w, 0.0, 1e-12);
}

TEST(SslGeometryTest, FieldHasThe2004SizesAndTheLeaguesLineNames) {
  sim::WorldConfig config;
  SSL_GeometryData geometry;
  fill_field(config, geometry);
  const SSL_GeometryFieldSize& f = geometry.field();
  EXPECT_EQ(f.field_length(), 2800);
  EXPECT_EQ(f.field_width(), 2300);
  EXPECT_EQ(f.goal_width(), 700);
  EXPECT_EQ(f.goal_depth(), 180);
  EXPECT_EQ(f.boundary_width(), 0);
  EXPECT_EQ(f.penalty_area_depth(), 250);
  EXPECT_EQ(f.penalty_area_width(), 1000);
  EXPECT_EQ(f.center_circle_radius(), 250);
  EXPECT_FLOAT_EQ(f.ball_radius(), 21.5f);
  EXPECT_FLOAT_EQ(f.max_robot_radius(), 90.0f);
  ASSERT_EQ(f.field_lines_size(), 12);
  EXPECT_EQ(f.field_lines(0).name(), "TopTouchLine");
  EXPECT_FLOAT_EQ(f.field_lines(0).p1().y(), 1150.0f);
  EXPECT_EQ(f.field_lines(8).name(), "LeftFieldLeftPenaltyStretch");
  EXPECT_FLOAT_EQ(f.field_lines(8).p2().x(), -1150.0f);
  ASSERT_EQ(f.field_arcs_size(), 1);
  EXPECT_EQ(f.field_arcs(0).name(), "CenterCircle");
  EXPECT_DOUBLE_EQ(geometry.models().straight_two_phase().acc_roll(), -0.35);
}

}  // namespace
}  // namespace arena::ssl
