// The parametric overhead camera (paper, section 2.2.1: "a parametric camera model learned
// during game setup"): a pinhole with one radial distortion coefficient. The world renders
// with the true parameters (sim/camera.cpp); a team knows only this model's form and
// estimates the parameters from an image of the empty field (stp/vision/calibration.cpp).
//
// Frames: world x along the field, y to the left, z up, origin at the field centre on the
// carpet. The camera frame has x to the image right, y to the image bottom and z along the
// optical axis. With zero tilts the camera looks straight down with image right = world +x and
// image down = world -y; rx, ry, rz then turn it about its own x, y and z axes (in that order).
// Distortion acts on normalised image coordinates: x_d = x (1 + k1 r^2), r^2 = x^2 + y^2.
#pragma once

#include <cmath>
#include <optional>

#include "sim/wire/vec2.h"

namespace sim::wire {

struct Vec3 {
  double x = 0.0, y = 0.0, z = 0.0;
  bool operator==(const Vec3&) const = default;
  Vec3 operator+(Vec3 o) const { return {x + o.x, y + o.y, z + o.z}; }
  Vec3 operator-(Vec3 o) const { return {x - o.x, y - o.y, z - o.z}; }
  Vec3 operator*(double s) const { return {x * s, y * s, z * s}; }
};

// A row-major rotation matrix.
struct Mat3 {
  double m[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  Vec3 operator*(Vec3 v) const {
    return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z,
            m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
            m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
  }
  Mat3 operator*(const Mat3& o) const {
    Mat3 r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        r.m[i][j] = m[i][0] * o.m[0][j] + m[i][1] * o.m[1][j] + m[i][2] * o.m[2][j];
    return r;
  }
  Mat3 transposed() const {
    Mat3 r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r.m[i][j] = m[j][i];
    return r;
  }
};

struct PixelPoint {
  double u = 0.0;  // column, 0 at the left edge of the first pixel... centre of pixel i is i + 0.5
  double v = 0.0;  // row
  bool operator==(const PixelPoint&) const = default;
};

struct CameraModel {
  int width_px = 640;
  int height_px = 480;
  Vec3 position_m{0.0, 0.0, 3.5};  // optical centre, world frame
  double rx_rad = 0.0;             // tilt about the camera's x axis
  double ry_rad = 0.0;             // tilt about the camera's y axis
  double rz_rad = 0.0;             // turn about the optical axis
  double focal_px = 580.0;
  double cx_px = 320.0;  // principal point
  double cy_px = 240.0;
  double k1 = -0.06;  // barrel distortion of a wide lens

  bool operator==(const CameraModel&) const = default;

  // World-to-camera rotation.
  Mat3 rotation() const {
    Mat3 down;  // looking down: camera x = world x, camera y = -world y, camera z = -world z
    down.m[1][1] = -1;
    down.m[2][2] = -1;
    return rot_z(rz_rad) * rot_y(ry_rad) * rot_x(rx_rad) * down;
  }

  Vec3 to_camera(Vec3 world) const { return rotation() * (world - position_m); }

  // The pixel where a world point appears, or nothing when it is behind the camera.
  std::optional<PixelPoint> project(Vec3 world) const { return project(world, rotation()); }
  // The same with the rotation computed once by the caller (for per-pixel loops).
  std::optional<PixelPoint> project(Vec3 world, const Mat3& rot) const {
    const Vec3 c = rot * (world - position_m);
    if (c.z <= 1e-9) return std::nullopt;
    const double x = c.x / c.z, y = c.y / c.z;
    const double s = 1.0 + k1 * (x * x + y * y);
    return PixelPoint{focal_px * x * s + cx_px, focal_px * y * s + cy_px};
  }

  // The world point at height `z_m` seen at a pixel, or nothing when the ray misses that plane.
  std::optional<Vec2> unproject(PixelPoint p, double z_m) const {
    return unproject(p, z_m, rotation().transposed());
  }
  // The same with the camera-to-world rotation computed once by the caller.
  std::optional<Vec2> unproject(PixelPoint p, double z_m, const Mat3& rot_to_world) const {
    const auto n = undistort((p.u - cx_px) / focal_px, (p.v - cy_px) / focal_px);
    if (!n) return std::nullopt;
    const Vec3 ray = rot_to_world * Vec3{n->x, n->y, 1.0};
    if (std::abs(ray.z) < 1e-12) return std::nullopt;
    const double t = (z_m - position_m.z) / ray.z;
    if (t <= 0) return std::nullopt;
    return Vec2{position_m.x + t * ray.x, position_m.y + t * ray.y};
  }

  // Normalised undistorted coordinates for distorted ones (Newton's method on the radius).
  std::optional<Vec2> undistort(double xd, double yd) const {
    const double rd = std::hypot(xd, yd);
    if (rd < 1e-15) return Vec2{xd, yd};
    double r = rd;
    for (int i = 0; i < 20; ++i) {
      const double f = r * (1 + k1 * r * r) - rd;
      const double df = 1 + 3 * k1 * r * r;
      if (std::abs(df) < 1e-12) return std::nullopt;
      const double step = f / df;
      r -= step;
      if (std::abs(step) < 1e-14) break;
    }
    if (!(r > 0)) return std::nullopt;
    return Vec2{xd * r / rd, yd * r / rd};
  }

 private:
  static Mat3 rot_x(double a) {
    Mat3 r;
    r.m[1][1] = std::cos(a), r.m[1][2] = -std::sin(a);
    r.m[2][1] = std::sin(a), r.m[2][2] = std::cos(a);
    return r;
  }
  static Mat3 rot_y(double a) {
    Mat3 r;
    r.m[0][0] = std::cos(a), r.m[0][2] = std::sin(a);
    r.m[2][0] = -std::sin(a), r.m[2][2] = std::cos(a);
    return r;
  }
  static Mat3 rot_z(double a) {
    Mat3 r;
    r.m[0][0] = std::cos(a), r.m[0][1] = -std::sin(a);
    r.m[1][0] = std::sin(a), r.m[1][1] = std::cos(a);
    return r;
  }
};

}  // namespace sim::wire
