// The ball finder (stp/vision/ball_finder.cpp) on regions laid out by hand through the default
// camera model: a whole ball, a smeared one, a sliver of a ball hidden under a robot's edge
// (reported with its visible fraction), pieces of one ball cut by a dribbler housing (merged),
// and what is too small or too long to be a ball.
#include "stp/vision/ball_finder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/camera_config.h"

namespace stp::vision {
namespace {

using sim::wire::Vec2;

class BallFinderTest : public ::testing::Test {
 protected:
  // A region of `area` pixels centred where the ball at p appears, `w` x `h` pixels.
  Region region_at(Vec2 p, int area, int w, int h, Vec2 offset_px = {}) const {
    const auto px = geometry.to_image(p, config.radius_m);
    Region r;
    r.area_px = area;
    r.centroid_x_px = px->u + offset_px.x;
    r.centroid_y_px = px->v + offset_px.y;
    r.x_min_px = static_cast<int>(r.centroid_x_px) - w / 2;
    r.x_max_px = r.x_min_px + w - 1;
    r.y_min_px = static_cast<int>(r.centroid_y_px) - h / 2;
    r.y_max_px = r.y_min_px + h - 1;
    return r;
  }
  // The disc's area, and a whole ball's region: its anti-aliased edge is not orange.
  double disc_area(Vec2 p) const {
    return geometry.disc_area_px(p, config.radius_m, config.radius_m);
  }
  double full_area(Vec2 p) const { return config.whole_area_ratio * disc_area(p); }

  ImageGeometry geometry{sim::default_camera(sim::wire::TeamColour::kYellow)};
  BallFinderConfig config;
  const Vec2 ball{0.3, -0.2};
};

TEST_F(BallFinderTest, AWholeBallIsFoundWithFullConfidence) {
  const double area = full_area(ball);
  ASSERT_GT(area, 28.0);  // about 32 px near the field's centre
  ASSERT_LT(area, 36.0);
  const std::vector<Region> regions = {region_at(ball, static_cast<int>(std::lround(area)), 6, 6)};
  const auto found = find_balls(regions, geometry, config);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_LT((found[0].pos_m - ball).norm(), 0.001);
  EXPECT_NEAR(found[0].confidence, 1.0, 0.05);
}

TEST_F(BallFinderTest, ASmearedBallIsWhole) {
  // At 4 m/s the 10 ms exposure smears the ball over 40 mm: twice its area, 2:1 long. Its
  // centroid is its centre at the capture time, as good as a resting ball's.
  const std::vector<Region> regions = {
      region_at(ball, 2 * static_cast<int>(full_area(ball)), 12, 6)};
  const auto found = find_balls(regions, geometry, config);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].confidence, 1.0);
}

TEST_F(BallFinderTest, ASliverOfAHiddenBallIsReportedWithItsVisibleFraction) {
  // A fifth of the ball beside a robot (6 px of 32): the old finder dropped anything under 30 %
  // of the disc.
  const int area = static_cast<int>(std::lround(0.2 * full_area(ball)));
  const std::vector<Region> regions = {region_at(ball, area, 4, 2)};
  const auto found = find_balls(regions, geometry, config);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_NEAR(found[0].confidence, area / full_area(ball), 1e-9);
  EXPECT_LT(found[0].confidence, 0.25);
}

TEST_F(BallFinderTest, LessThanATenthOfABallIsNotReported) {
  const std::vector<Region> regions = {region_at(ball, 2, 2, 1)};  // 5 % of the disc
  EXPECT_TRUE(find_balls(regions, geometry, config).empty());
}

TEST_F(BallFinderTest, PiecesOfOneBallCutByAHousingAreOneDetection) {
  // 8 px above and 4 px below a dark bar across the ball, 3 px apart: one ball, at their
  // area-weighted centroid, with the visible fraction of both pieces together.
  const std::vector<Region> regions = {region_at(ball, 8, 4, 2, {1.0, -1.0}),
                                       region_at(ball, 4, 2, 2, {1.0, 2.0})};
  const auto found = find_balls(regions, geometry, config);
  ASSERT_EQ(found.size(), 1u);
  const auto px = geometry.to_image(found[0].pos_m, config.radius_m);
  const auto centre = geometry.to_image(ball, config.radius_m);
  EXPECT_NEAR(px->u - centre->u, 1.0, 1e-6);
  EXPECT_NEAR(px->v - centre->v, (8 * -1.0 + 4 * 2.0) / 12.0, 1e-6);
  EXPECT_NEAR(found[0].confidence, 12.0 / full_area(ball), 1e-3);  // at a point 1 px away
}

TEST_F(BallFinderTest, TwoBallsApartStayTwo) {
  // Farther apart than a diameter: not pieces of one ball.
  const Vec2 other = ball + Vec2{0.1, 0.0};
  const int area = static_cast<int>(full_area(ball));
  const std::vector<Region> regions = {region_at(ball, area, 6, 6), region_at(other, area, 6, 6)};
  EXPECT_EQ(find_balls(regions, geometry, config).size(), 2u);
}

TEST_F(BallFinderTest, ALongThinStreakIsNotABall) {
  const std::vector<Region> regions = {region_at(ball, 30, 30, 1)};
  EXPECT_TRUE(find_balls(regions, geometry, config).empty());
}

}  // namespace
}  // namespace stp::vision
