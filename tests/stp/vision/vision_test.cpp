// The whole vision of a team (stp/vision/vision.cpp) on frames rendered by the simulator's
// camera: every visible object is found where it is, own robots with the right ids and
// headings, opponents without, a ball hidden on a dribbler is not reported, and one half
// hidden beside a robot is reported as a sliver.
#include "stp/vision/vision.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/camera.h"
#include "sim/wire/angle.h"
#include "sim/world.h"

namespace stp::vision {
namespace {

using sim::wire::TeamColour;
using sim::wire::Vec2;

class VisionTest : public ::testing::TestWithParam<TeamColour> {
 protected:
  TeamColour team() const { return GetParam(); }
  sim::Camera camera(std::uint64_t seed = 3) const {
    return sim::Camera(config.camera, config.field, config.robot, config.ball, team(),
                       sim::wire::RandomStream(seed, "camera"));
  }
  // Five robots a side spread over the field, headings all around the circle.
  sim::WorldTruth scene(Vec2 ball) const {
    sim::WorldTruth t;
    for (TeamColour c : sim::wire::kBothTeams) {
      const double side = c == TeamColour::kYellow ? -1.0 : 1.0;
      for (int id = 0; id < 5; ++id) {
        t.robots.push_back({c,
                            id,
                            {side * (0.25 + 0.27 * id), -0.95 + 0.45 * id},
                            -3.0 + 1.3 * id + (c == TeamColour::kBlue ? 0.4 : 0.0),
                            {},
                            0.0});
      }
    }
    t.ball.pos_m = ball;
    return t;
  }
  sim::WorldConfig config;
};

TEST_P(VisionTest, FindsEveryRobotAndTheBallWhereTheyAre) {
  sim::Camera cam = camera();
  Vision vision(VisionConfig{}, team(), cam.model());
  const sim::WorldTruth truth = scene({0.1, 0.35});
  sim::wire::CameraFrame frame;
  cam.render(truth, frame);
  const sim::wire::DetectionFrame d = vision.process(frame);

  ASSERT_EQ(d.balls.size(), 1u);
  EXPECT_LT((d.balls[0].pos_m - truth.ball.pos_m).norm(), 0.004);
  ASSERT_EQ(d.own.size(), 5u);
  ASSERT_EQ(d.opponents.size(), 5u);
  for (const sim::RobotTruth& r : truth.robots) {
    if (r.team == team()) {
      const auto& seen = d.own[r.id];
      ASSERT_EQ(seen.id, r.id);
      EXPECT_LT((seen.pos_m - r.pos_m).norm(), 0.004) << r.id;
      EXPECT_LT(std::abs(sim::wire::wrap_angle(*seen.theta_rad - r.theta_rad)),
                2.0 * std::numbers::pi / 180)
          << r.id;
    } else {
      const bool found = std::any_of(d.opponents.begin(), d.opponents.end(), [&](const auto& o) {
        return (o.pos_m - r.pos_m).norm() < 0.005 && !o.id && !o.theta_rad;
      });
      EXPECT_TRUE(found) << "opponent " << r.id;
    }
  }
}

TEST_P(VisionTest, OwnIdsAreRightInNoisyFramesAtManyHeadings) {
  sim::Camera cam = camera(11);
  Vision vision(VisionConfig{}, team(), cam.model());
  sim::wire::CameraFrame frame;
  int correct = 0, total = 0;
  for (int k = 0; k < 40; ++k) {
    sim::WorldTruth truth = scene({-1.0, 1.0});
    for (auto& r : truth.robots) r.theta_rad += 0.157 * k;
    cam.render(truth, frame);
    const auto d = vision.process(frame);
    for (const auto& seen : d.own) {
      ++total;
      for (const auto& r : truth.robots) {
        if (r.team == team() && (r.pos_m - seen.pos_m).norm() < 0.01 && r.id == seen.id) ++correct;
      }
    }
  }
  EXPECT_EQ(total, 200);
  EXPECT_EQ(correct, total);
}

TEST_P(VisionTest, BallOnADribblerIsNotReported) {
  sim::Camera cam = camera();
  Vision vision(VisionConfig{}, team(), cam.model());
  sim::WorldTruth truth = scene({0, 0});
  const sim::RobotTruth& holder = truth.robots[2];
  const double reach = config.robot.front_distance_m + config.ball.radius_m + 0.001;
  truth.ball.pos_m = holder.pos_m + Vec2{reach, 0.0}.rotated(holder.theta_rad);
  sim::wire::CameraFrame frame;
  cam.render(truth, frame);
  EXPECT_TRUE(vision.process(frame).balls.empty());
}

TEST_P(VisionTest, BallHalfHiddenBesideARobotIsReportedAsASliver) {
  // Off the camera's axis a robot's 150 mm top hides the carpet just beyond it: a ball pressed
  // against its far side shows only a sliver. Moving the ball outward from contact, every frame
  // with a tenth of the ball or more in orange reports it, within 25 mm (the sliver's centroid
  // is off centre), and some of those were slivers under the 30 % the finder once required.
  sim::Camera cam = camera();
  Vision vision(VisionConfig{}, team(), cam.model());
  const Vec2 robot{0.8, 0.5};
  const Vec2 outward = robot / robot.norm();  // away from the camera, which is near the centre
  sim::wire::CameraFrame frame;
  int reported = 0, slivers = 0;
  for (double d = 0.112; d <= 0.16; d += 0.002) {
    sim::WorldTruth truth;
    truth.robots.push_back({sim::wire::opponent(team()), 0, robot, 1.2, {}, 0.0});
    truth.ball.pos_m = robot + outward * d;
    cam.render(truth, frame);
    const auto detections = vision.process(frame);
    int orange = 0;
    for (const Region& r : vision.segmenter().regions(sim::wire::Paint::kOrange)) {
      orange += r.area_px;
    }
    const double full = vision.geometry().disc_area_px(truth.ball.pos_m, config.ball.radius_m,
                                                       config.ball.radius_m);
    if (orange < 0.1 * full) continue;
    ASSERT_FALSE(detections.balls.empty()) << d << ": " << orange << " px of orange";
    EXPECT_LT((detections.balls[0].pos_m - truth.ball.pos_m).norm(), 0.025) << d;
    ++reported;
    if (detections.balls[0].confidence < 0.3) ++slivers;
  }
  EXPECT_GT(reported, 10);
  EXPECT_GE(slivers, 1);
}

TEST_P(VisionTest, RobotsInContactKeepTheirIdsOffTheCameraAxis) {
  // Far from the camera axis a robot's side shows in the image toward the axis; a neighbour
  // pressed against it on that side must still show its whole top (tops are highest).
  sim::Camera cam = camera();
  Vision vision(VisionConfig{}, team(), cam.model());
  sim::WorldTruth truth;
  truth.ball.pos_m = {0.0, 0.0};
  for (double angle : {0.6, 2.4, -2.0, -0.9}) {
    const Vec2 outer = Vec2{1.2, 0.0}.rotated(angle), inward = Vec2{-0.182, 0.0}.rotated(angle);
    // The inner robot first: drawn in list order, the outer one's side would land on its top.
    truth.robots.push_back(
        {team(), static_cast<int>(truth.robots.size()), outer + inward, -angle, {}, 0.0});
    truth.robots.push_back({team(), static_cast<int>(truth.robots.size()), outer, angle, {}, 0.0});
    if (truth.robots.size() >= 8) break;
  }
  sim::wire::CameraFrame frame;
  cam.render(truth, frame);
  const auto d = vision.process(frame);
  ASSERT_EQ(d.own.size(), truth.robots.size());
  for (const auto& r : truth.robots) {
    EXPECT_EQ(d.own[r.id].id, r.id);
    EXPECT_LT((d.own[r.id].pos_m - r.pos_m).norm(), 0.004) << r.id;
  }
}

INSTANTIATE_TEST_SUITE_P(BothTeams, VisionTest,
                         ::testing::Values(TeamColour::kYellow, TeamColour::kBlue));

}  // namespace
}  // namespace stp::vision
