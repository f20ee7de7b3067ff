// From image regions to the field (paper, section 2.2.1: "the world position of each object is
// then determined via a parametric camera model"): a region's centroid is turned into a field
// point at the height the object has, and an object's expected size in pixels is known there.
// Heights matter: a robot top is 150 mm above the carpet, so off the camera axis it appears
// several pixels away from where its footprint would.
#pragma once

#include <cmath>
#include <optional>

#include "sim/wire/camera_model.h"
#include "sim/wire/vec2.h"
#include "stp/vision/regions.h"

namespace stp::vision {

// The camera model with its rotation computed once for a frame's many back-projections.
class ImageGeometry {
 public:
  explicit ImageGeometry(const sim::wire::CameraModel& model)
      : model_(model), to_world_(model.rotation().transposed()), to_camera_(model.rotation()) {}

  const sim::wire::CameraModel& model() const { return model_; }

  std::optional<sim::wire::Vec2> to_field(const Region& r, double height_m) const {
    return model_.unproject({r.centroid_x_px, r.centroid_y_px}, height_m, to_world_);
  }
  std::optional<sim::wire::PixelPoint> to_image(sim::wire::Vec2 p, double height_m) const {
    return model_.project({p.x, p.y, height_m}, to_camera_);
  }
  // Metres per pixel on the plane at `height_m` around field point p (mean of both axes).
  double metres_per_px(sim::wire::Vec2 p, double height_m) const {
    constexpr double h = 0.01;
    const auto a = to_image(p, height_m), b = to_image({p.x + h, p.y}, height_m),
               c = to_image({p.x, p.y + h}, height_m);
    if (!a || !b || !c) return 0.006;
    const double du_dx = std::hypot(b->u - a->u, b->v - a->v) / h;
    const double dv_dy = std::hypot(c->u - a->u, c->v - a->v) / h;
    return 2.0 / (du_dx + dv_dy);
  }
  // The area in pixels of a disc of radius `r_m` lying on the plane at `height_m` around p.
  double disc_area_px(sim::wire::Vec2 p, double height_m, double r_m) const {
    const double r_px = r_m / metres_per_px(p, height_m);
    return 3.14159265358979 * r_px * r_px;
  }

 private:
  sim::wire::CameraModel model_;
  sim::wire::Mat3 to_world_;
  sim::wire::Mat3 to_camera_;
};

}  // namespace stp::vision
