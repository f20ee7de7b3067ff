// The plain reference CMVision chain (tests/stp/vision/reference_cmvision.h), which the
// side-by-side benchmark times against the project's low level, finds the same blobs as the
// project's Segmenter on frames rendered by the simulator's camera: the same regions in the same
// order, with equal areas, bounding boxes, run counts and first pixels, and centroids within
// 1e-9 px (both are exact sums divided once, so in practice equal). Without that the ratio would
// compare two different jobs.
#include "tests/stp/vision/reference_cmvision.h"

#include <gtest/gtest.h>

#include "sim/camera.h"
#include "sim/world.h"
#include "stp/vision/colour_thresholds.h"

namespace stp::vision {
namespace {

using sim::wire::TeamColour;

sim::WorldTruth scene(double phase) {
  sim::WorldTruth t;
  for (TeamColour c : sim::wire::kBothTeams) {
    const double side = c == TeamColour::kYellow ? -1.0 : 1.0;
    for (int id = 0; id < 5; ++id) {
      t.robots.push_back(
          {c, id, {side * (0.3 + 0.25 * id), -0.8 + 0.4 * id + phase}, 0.3 * id + phase, {}, 0});
    }
  }
  t.ball = {{0.5 - phase, 0.3}, {2.0, 1.0}};
  return t;
}

TEST(ReferenceCmvisionTest, FindsTheSameBlobsAsTheProjectsLowLevel) {
  const sim::WorldConfig config;
  const ColourTable table(default_colour_thresholds());
  Segmenter project;
  testing::ReferenceCmvision reference;
  for (const TeamColour team : sim::wire::kBothTeams) {
    sim::Camera camera(config.camera, config.field, config.robot, config.ball, team,
                       sim::wire::RandomStream(7, "camera"));
    for (const double phase : {0.0, 0.137, 0.41}) {
      sim::wire::CameraFrame frame;
      camera.render(scene(phase), frame);
      ASSERT_EQ(project.segment(table, frame), SegmentStatus::kOk);
      const std::span<const Region> mine = project.regions().all();
      const std::vector<Region>& theirs = reference.segment(table, frame);
      ASSERT_EQ(mine.size(), theirs.size()) << "phase " << phase;
      EXPECT_GT(mine.size(), 40u) << "markers of ten robots and the ball";
      for (std::size_t i = 0; i < mine.size(); ++i) {
        const Region& a = mine[i];
        const Region& b = theirs[i];
        EXPECT_EQ(a.paint, b.paint) << i;
        EXPECT_EQ(a.area_px, b.area_px) << i;
        EXPECT_NEAR(a.centroid_x_px, b.centroid_x_px, 1e-9) << i;
        EXPECT_NEAR(a.centroid_y_px, b.centroid_y_px, 1e-9) << i;
        EXPECT_EQ(a.x_min_px, b.x_min_px) << i;
        EXPECT_EQ(a.x_max_px, b.x_max_px) << i;
        EXPECT_EQ(a.y_min_px, b.y_min_px) << i;
        EXPECT_EQ(a.y_max_px, b.y_max_px) << i;
        EXPECT_EQ(a.first_x_px, b.first_x_px) << i;
        EXPECT_EQ(a.run_count, b.run_count) << i;
      }
    }
  }
}

}  // namespace
}  // namespace stp::vision
