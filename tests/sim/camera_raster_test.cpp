// Row spans of the camera's object passes (sim/camera_raster.h): each shape's cut by a row is
// the interval a hand computation gives, and pair_columns turns it into whole UYVY pairs that
// hold every pixel centre inside, clipped to the image.
#include "sim/camera_raster.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sim {
namespace {

using wire::Vec2;

TEST(CameraRasterTest, DiscSpanIsTheChordOfTheRow) {
  const RowSpan s = disc_span({10.0, 5.0}, 5.0, 8.0);  // 3 below the centre: half chord 4
  EXPECT_DOUBLE_EQ(s.lo, 6.0);
  EXPECT_DOUBLE_EQ(s.hi, 14.0);
  EXPECT_TRUE(disc_span({10.0, 5.0}, 5.0, 10.5).empty());
}

TEST(CameraRasterTest, EllipseSpanSolvesTheQuadraticOfTheRow) {
  // Semi-axes 2 (x) and 1 (y): at dv = 0.6, du^2 / 4 <= 1 - 0.36, du = +-1.6.
  const RowSpan axes = ellipse_span({3.0, 1.0}, 0.25, 0.0, 1.0, 1.6);
  EXPECT_NEAR(axes.lo, 3.0 - 1.6, 1e-12);
  EXPECT_NEAR(axes.hi, 3.0 + 1.6, 1e-12);
  // Sheared, Q = [[1, 0.5], [0.5, 1]]: at dv = 1, du^2 + du <= 0, du in [-1, 0].
  const RowSpan sheared = ellipse_span({0.0, 0.0}, 1.0, 0.5, 1.0, 1.0);
  EXPECT_NEAR(sheared.lo, -1.0, 1e-12);
  EXPECT_NEAR(sheared.hi, 0.0, 1e-12);
  EXPECT_TRUE(ellipse_span({0.0, 0.0}, 1.0, 0.5, 1.0, 1.2).empty());  // above its top
}

TEST(CameraRasterTest, CapsuleSpanJoinsTheEndDiscsAndTheBandBetween) {
  // Horizontal, radius 2, one below the axis: the end discs reach sqrt(3) past the ends.
  const RowSpan flat = capsule_span({0.0, 0.0}, {10.0, 0.0}, 2.0, 1.0);
  EXPECT_NEAR(flat.lo, -std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(flat.hi, 10.0 + std::sqrt(3.0), 1e-12);
  EXPECT_TRUE(capsule_span({0.0, 0.0}, {10.0, 0.0}, 2.0, 2.5).empty());
  // Diagonal y = x, radius 1, row 5 (mid-segment): |x - 5| / sqrt(2) <= 1.
  const RowSpan diagonal = capsule_span({0.0, 0.0}, {10.0, 10.0}, 1.0, 5.0);
  EXPECT_NEAR(diagonal.lo, 5.0 - std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(diagonal.hi, 5.0 + std::sqrt(2.0), 1e-12);
  // A zero-length segment is a disc.
  const RowSpan dot = capsule_span({4.0, 4.0}, {4.0, 4.0}, 5.0, 7.0);
  EXPECT_NEAR(dot.lo, 0.0, 1e-12);
  EXPECT_NEAR(dot.hi, 8.0, 1e-12);
}

TEST(CameraRasterTest, ConvexSpanCutsTheEdgesOfThePolygon) {
  const Vec2 diamond[4] = {{0.0, -1.0}, {1.0, 0.0}, {0.0, 1.0}, {-1.0, 0.0}};
  const RowSpan half = convex_span(diamond, 4, 0.5);
  EXPECT_DOUBLE_EQ(half.lo, -0.5);
  EXPECT_DOUBLE_EQ(half.hi, 0.5);
  const RowSpan middle = convex_span(diamond, 4, 0.0);
  EXPECT_DOUBLE_EQ(middle.lo, -1.0);
  EXPECT_DOUBLE_EQ(middle.hi, 1.0);
  EXPECT_TRUE(convex_span(diamond, 4, 2.0).empty());
}

TEST(CameraRasterTest, HalfPlaneSpanKeepsTheSideWhereTheLineIsNegative) {
  EXPECT_DOUBLE_EQ(half_plane_span(2.0, -4.0).hi, 2.0);  // 2x - 4 <= 0: x <= 2
  EXPECT_LT(half_plane_span(2.0, -4.0).lo, -1e100);
  EXPECT_DOUBLE_EQ(half_plane_span(-1.0, 3.0).lo, 3.0);  // -x + 3 <= 0: x >= 3
  EXPECT_FALSE(half_plane_span(0.0, -1.0).empty());
  EXPECT_TRUE(half_plane_span(0.0, 1.0).empty());
  const RowSpan both = RowSpan{0.0, 10.0}.meet(half_plane_span(1.0, -4.0));
  EXPECT_DOUBLE_EQ(both.lo, 0.0);
  EXPECT_DOUBLE_EQ(both.hi, 4.0);
}

TEST(CameraRasterTest, PairColumnsHoldEveryCentreInsideInWholePairs) {
  // Centres u + 0.5 in [3.2, 8.7]: pixels 3..8, widened to pairs 2..9.
  const PairColumns inside = pair_columns({3.2, 8.7}, 640);
  EXPECT_EQ(inside.lo, 2);
  EXPECT_EQ(inside.hi, 9);
  const PairColumns left = pair_columns({-5.0, 2.0}, 640);  // pixels 0 and 1
  EXPECT_EQ(left.lo, 0);
  EXPECT_EQ(left.hi, 1);
  const PairColumns right = pair_columns({637.2, 700.0}, 640);  // pixels 637..639
  EXPECT_EQ(right.lo, 636);
  EXPECT_EQ(right.hi, 639);
  const PairColumns between = pair_columns({3.6, 4.4}, 640);  // no centre inside
  EXPECT_GT(between.lo, between.hi);
  const PairColumns outside = pair_columns({-9.0, -1.0}, 640);
  EXPECT_GT(outside.lo, outside.hi);
}

}  // namespace
}  // namespace sim
