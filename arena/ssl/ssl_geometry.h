// The geometry packet of SSL vision for a 2004 match: the field's size and markings in
// millimetres (the 2004 field of the paper, section 2.1: walls on the field lines, so no
// boundary; the defense areas as the league's penalty areas), the ball's two-phase model, and
// one calibration per camera in ssl-vision's camera model.
//
// ssl-vision's model (its camera_calibration.cpp) maps a field point p (mm) into the camera as
// R(q) p + t, with q = (q0, q1, q2, q3) = (x, y, z, w), a unit quaternion, and distorts
// normalised image points the other way round from ours: undistorted = distorted (1 + d r_d^2)
// with r_d the distorted radius, where our sim::wire::CameraModel distorts forwards,
// distorted = undistorted (1 + k1 r_u^2). The two agree to first order with d = -k1; the
// exported d is the least-squares fit over the image's radii, which puts the two models within
// 0.11 pixel of each other anywhere on a 640 x 480 image with k1 = -0.06 (the default lens; the
// one-coefficient models differ in their higher terms, so no d matches exactly).
#pragma once

#include "sim/wire/camera_model.h"
#include "sim/world.h"
#include "ssl_vision_geometry.pb.h"

namespace arena::ssl {

// ssl-vision's rotation of a camera model: world to camera, (x, y, z, w).
struct Quaternion {
  double x = 0.0, y = 0.0, z = 0.0, w = 1.0;
};
Quaternion quaternion_of(const sim::wire::Mat3& rotation);
// ssl-vision's distortion coefficient that best matches a model's k1 over its image.
double ssl_distortion(const sim::wire::CameraModel& model);

// The calibration message of a camera model.
SSL_GeometryCameraCalibration to_ssl(const sim::wire::CameraModel& model, unsigned camera_id);

// The field (from the config's field, ball and robot sizes) and the ball model.
void fill_field(const sim::WorldConfig& config, SSL_GeometryData& geometry);

}  // namespace arena::ssl
