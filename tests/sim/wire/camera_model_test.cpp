// The parametric camera (sim/wire/camera_model.h): projection and back-projection invert each
// other to well under a millimetre over the whole field, at every height objects have.
#include "sim/wire/camera_model.h"

#include <gtest/gtest.h>

namespace sim::wire {
namespace {

CameraModel tilted_camera() {
  CameraModel m;
  m.position_m = {0.04, -0.03, 3.5};
  m.rx_rad = 0.012;
  m.ry_rad = -0.008;
  m.rz_rad = 0.006;
  m.k1 = -0.06;
  return m;
}

TEST(CameraModelTest, FieldPointToPixelAndBackWithinATenthOfAMillimetre) {
  const CameraModel m = tilted_camera();
  for (double z : {0.0, 0.0215, 0.15}) {
    for (double x = -1.6; x <= 1.6; x += 0.2) {
      for (double y = -1.2; y <= 1.2; y += 0.2) {
        const auto px = m.project({x, y, z});
        ASSERT_TRUE(px);
        const auto back = m.unproject(*px, z);
        ASSERT_TRUE(back);
        EXPECT_NEAR(back->x, x, 1e-4);
        EXPECT_NEAR(back->y, y, 1e-4);
      }
    }
  }
}

TEST(CameraModelTest, WholeFieldAndWallsAreInTheImage) {
  const CameraModel m = tilted_camera();
  for (double x : {-1.65, 1.65}) {
    for (double y : {-1.2, 1.2}) {
      const auto px = m.project({x, y, 0.0});
      ASSERT_TRUE(px);
      EXPECT_GT(px->u, 0);
      EXPECT_LT(px->u, m.width_px);
      EXPECT_GT(px->v, 0);
      EXPECT_LT(px->v, m.height_px);
    }
  }
}

TEST(CameraModelTest, StraightDownCameraMapsWorldAxesToImageAxes) {
  CameraModel m;
  m.k1 = 0.0;
  const auto centre = m.project({0, 0, 0});
  const auto plus_x = m.project({1, 0, 0});
  const auto plus_y = m.project({0, 1, 0});
  EXPECT_NEAR(centre->u, m.cx_px, 1e-9);
  EXPECT_NEAR(centre->v, m.cy_px, 1e-9);
  EXPECT_NEAR(plus_x->u - centre->u, m.focal_px / 3.5, 1e-9);   // image right = world +x
  EXPECT_NEAR(plus_y->v - centre->v, -m.focal_px / 3.5, 1e-9);  // image down = world -y
}

TEST(CameraModelTest, BarrelDistortionPullsCornersInward) {
  CameraModel straight;
  straight.k1 = 0.0;
  CameraModel barrel = straight;
  barrel.k1 = -0.06;
  const auto a = straight.project({1.4, 1.1, 0});
  const auto b = barrel.project({1.4, 1.1, 0});
  EXPECT_LT(b->u, a->u);
  EXPECT_LT(a->v, straight.cy_px);
  EXPECT_GT(b->v, a->v);
}

}  // namespace
}  // namespace sim::wire
