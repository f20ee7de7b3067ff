// The dribble target evaluation (stp/eval/dribble_target.cpp; paper section 4.3 and Table 3
// line 16): legal points, the objective computed by hand (open angle less distance and
// crowding), a target that opens the shot a blocked ball does not have, reproducible from the
// seed, and the previous target kept while alpha-near-optimal.
#include "stp/eval/dribble_target.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace stp::eval {
namespace {

using sim::wire::RandomStream;

const Segment kGoal{{1.4, -0.35}, {1.4, 0.35}};
constexpr double kRadius = 0.09 + 0.0215;
constexpr double kTol = 1e-9;

TEST(DribbleTargetTest, LegalPointsStayOffTheWallsAndOutOfTheDefenseAreas) {
  const sim::wire::FieldGeometry field;
  const DribbleTargetConfig c;
  // Their area: the wall clamp (x <= 1.4 - 0.15), then out to the grown front edge at
  // 1.4 - 0.25 - 0.12 = 1.03.
  Vec2 p = legal_dribble_point({1.3, 0.1}, field, c);
  EXPECT_NEAR(p.x, 1.03, kTol);
  EXPECT_NEAR(p.y, 0.1, kTol);
  // Ours, near its side: the grown side edge at y = -(0.5 + 0.12) is nearer than the front.
  p = legal_dribble_point({-1.3, -0.55}, field, c);
  EXPECT_NEAR(p.x, -1.25, kTol);
  EXPECT_NEAR(p.y, -0.62, kTol);
  p = legal_dribble_point({2.0, 1.5}, field, c);  // beyond the corner
  EXPECT_NEAR(p.x, 1.25, kTol);
  EXPECT_NEAR(p.y, 1.0, kTol);
  EXPECT_EQ(legal_dribble_point({0.3, -0.2}, field, c), (Vec2{0.3, -0.2}));
}

TEST(DribbleTargetTest, ValueIsTheOpenAngleLessDistanceAndCrowding) {
  const std::vector<Vec2> opponents{{1.2, 0.0}};
  const DribbleScene scene{{0.4, 0.0}, kGoal, {}, opponents, {}};
  // From (1, 0): the whole mouth, 2 atan(0.35 / 0.4); 0.6 m of dribble at 0.1 rad/m; the
  // opponent 0.2 m away, half of the 0.4 m radius: 0.5 * 0.2 rad.
  const double expected = 2 * std::atan(0.35 / 0.4) - 0.1 * 0.6 - 0.2 * 0.5;
  EXPECT_NEAR(dribble_value({1.0, 0.0}, scene, DribbleTargetConfig{}), expected, kTol);
}

TEST(DribbleTargetTest, FindsAPointWithAShotWhenTheBallHasNone) {
  const Vec2 ball{0.8, 0.0};
  const std::vector<Circle> obstacles{{{1.0, 0.0}, kRadius}};
  const std::vector<Vec2> opponents{{1.0, 0.0}};
  const DribbleScene scene{ball, kGoal, obstacles, opponents, {}};
  ASSERT_FALSE(aim(ball, kGoal, obstacles));  // shut from the ball
  const DribbleTargetConfig config;
  const Region disc = CircleRegion{{ball, 0.5}};
  RandomStream rng(3, "decisions"), same(3, "decisions");
  const auto t = dribble_target(scene, disc, config, rng);
  ASSERT_TRUE(t);
  EXPECT_LE((t->target_m - ball).norm(), 0.5 + kTol);
  const auto shot = aim(t->target_m, kGoal, obstacles);
  ASSERT_TRUE(shot);
  EXPECT_GT(shot->width_rad, 0.3);
  EXPECT_GT(t->value, dribble_value(ball, scene, config) + 0.3);
  EXPECT_NEAR(t->value, dribble_value(t->target_m, scene, config), kTol);
  const auto again = dribble_target(scene, disc, config, same);
  ASSERT_TRUE(again);
  EXPECT_EQ(again->target_m, t->target_m);  // the same stream draws the same samples
}

TEST(DribbleTargetTest, KeepsThePreviousTargetWhileItIsNearOptimal) {
  const Vec2 ball{0.8, 0.0};
  const std::vector<Circle> obstacles{{{1.0, 0.0}, kRadius}};
  const std::vector<Vec2> opponents{{1.0, 0.0}};
  const DribbleScene scene{ball, kGoal, obstacles, opponents, {}};
  const Region disc = CircleRegion{{ball, 0.5}};
  RandomStream rng(5, "decisions");
  const auto first = dribble_target(scene, disc, DribbleTargetConfig{}, rng);
  ASSERT_TRUE(first);
  const auto kept = dribble_target(scene, disc, DribbleTargetConfig{}, rng, first->target_m);
  ASSERT_TRUE(kept);
  EXPECT_TRUE(kept->kept_previous);
  EXPECT_EQ(kept->target_m, first->target_m);
  // A previous point right behind the opponent (no shot, crowded) is dropped.
  const auto dropped = dribble_target(scene, disc, DribbleTargetConfig{}, rng, Vec2{0.85, 0.0});
  ASSERT_TRUE(dropped);
  EXPECT_FALSE(dropped->kept_previous);
}

}  // namespace
}  // namespace stp::eval
