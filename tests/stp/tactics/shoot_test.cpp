// The shoot tactic (stp/tactics/shoot.cpp; paper Table 3) on hand-drawn beliefs: the open goal's
// centre, the open half beside an obstacle (its angles from atan2 and asin), the dribble target
// when the goal is shut, the hysteresis that keeps a side, a one-shot pass to a teammate who can
// deflect, the modes Noaim and Deflect, success after the kick, the stoppage rules, estimates.
#include "stp/tactics/shoot.h"

#include <gtest/gtest.h>

#include <cmath>

#include "active_scene.h"
#include "stp/eval/aim.h"
#include "stp/tactics/tactic_geometry.h"

namespace stp::tactics {
namespace {

using active_test::kOnFront;
using active_test::kShotRadius;
using active_test::Scene;
using skills::KickMode;
using skills::Machine;
using skills::TacticKind;

constexpr double kTol = 1e-9;
// From the ball at (0.4, 0) the goal mouth (x = 1.4, |y| <= 0.35) spans +-atan(0.35 / 1.0).
const double kHalfSpan = std::atan(0.35);

Scene shooter_scene() {
  Scene s({0.4, 0.0});
  s.own(1, {0.25, 0.0});
  return s;
}

TEST(ShootTacticTest, EmptyGoalAimsAtItsCentreAndKicksIfItCan) {
  Scene s = shooter_scene();
  Shoot t(ShootMode::kAim, std::nullopt);
  EXPECT_EQ(t.name(), "shoot");
  EXPECT_TRUE(t.active());
  const TacticOutput out = s.run(t, 1);
  EXPECT_EQ(out.request.machine, Machine::kMoveBall);
  EXPECT_EQ(out.request.params.tactic, TacticKind::kShoot);
  EXPECT_EQ(out.request.params.kick, KickMode::kKickIfWeCan);
  EXPECT_NEAR(out.request.params.target_m.x, 1.4, kTol);
  EXPECT_NEAR(out.request.params.target_m.y, 0.0, kTol);
  // Half the interval (the whole mouth) less the 0.02 rad margin.
  EXPECT_NEAR(out.request.params.aim_tolerance_rad, kHalfSpan - 0.02, kTol);
  EXPECT_DOUBLE_EQ(out.request.params.kick_speed_mps, 4.0);
  EXPECT_TRUE(out.request.params.avoid_their_defense_area);
  EXPECT_TRUE(out.request.params.avoid_our_defense_area);
  EXPECT_EQ(out.status, TacticStatus::kInProgress);
  ASSERT_TRUE(out.debug.aim_m);
  EXPECT_EQ(*out.debug.aim_m, out.request.params.target_m);
}

TEST(ShootTacticTest, ObstacleInFrontOfOneHalfAimsIntoTheOpenHalf) {
  Scene s = shooter_scene();
  s.opponent(5, {0.9, 0.12});
  Shoot t(ShootMode::kAim, std::nullopt);
  const TacticOutput out = s.run(t, 1);
  // The opponent's shadow from the ball: its angle -+ asin(r / d); the open interval runs from
  // the -y post up to the shadow's lower edge, and the aim is its centre.
  const Vec2 rel{0.5, 0.12};
  const double shadow_lo = std::atan2(rel.y, rel.x) - std::asin(kShotRadius / rel.norm());
  const double centre = 0.5 * (-kHalfSpan + shadow_lo);
  const Vec2 target = out.request.params.target_m;
  EXPECT_EQ(out.request.params.kick, KickMode::kKickIfWeCan);
  EXPECT_NEAR(target.x, 1.4, kTol);
  EXPECT_NEAR(target.y, std::tan(centre), 1e-9);
  const double dir = active_test::heading({0.4, 0.0}, target);
  EXPECT_GT(dir, -kHalfSpan);
  EXPECT_LT(dir, shadow_lo);
  EXPECT_NEAR(out.request.params.aim_tolerance_rad, (shadow_lo + kHalfSpan) / 2 - 0.02, 1e-9);
}

TEST(ShootTacticTest, BlockedGoalDribblesToAPointWithAShotWithoutKicking) {
  Scene s = shooter_scene();
  s.opponent(5, {0.6, 0.0});  // 0.2 m in front of the ball: its shadow covers the mouth
  const eval::Segment goal = their_goal_mouth(s.belief);
  const std::vector<eval::Circle> blocker{{{0.6, 0.0}, kShotRadius}};
  ASSERT_FALSE(eval::aim({0.4, 0.0}, goal, blocker));
  Shoot t(ShootMode::kAim, std::nullopt);
  const TacticOutput out = s.run(t, 1);
  EXPECT_EQ(out.request.machine, Machine::kMoveBall);
  EXPECT_EQ(out.request.params.kick, KickMode::kNoKick);
  EXPECT_EQ(out.debug.note, "dribble target");
  const Vec2 target = out.request.params.target_m;
  EXPECT_LE((target - Vec2{0.4, 0.0}).norm(), 0.5 + kTol);  // the search disc
  const auto shot = eval::aim(target, goal, blocker);
  ASSERT_TRUE(shot);
  EXPECT_GT(shot->width_rad, 0.2);
  ASSERT_TRUE(t.last_choice());
  EXPECT_EQ(t.last_choice()->kind, Shoot::Choice::Kind::kDribble);
}

TEST(ShootTacticTest, HysteresisKeepsThePreviousSideWhileItIsStillOpen) {
  // An opponent just above the centre line leaves the -y side wider; moved just below it, the +y
  // side is wider by about 0.04 rad, less than the aim's 0.05 rad hysteresis.
  Scene s = shooter_scene();
  s.opponent(5, {0.9, 0.01});
  Shoot t(ShootMode::kAim, std::nullopt);
  const TacticOutput first = s.run(t, 1);
  EXPECT_LT(first.request.params.target_m.y, 0.0);

  s.move_opponent(5, {0.9, -0.01});
  const TacticOutput kept = s.run(t, 1);
  EXPECT_LT(kept.request.params.target_m.y, 0.0);
  EXPECT_EQ(kept.request.params.kick, KickMode::kKickIfWeCan);

  Shoot fresh(ShootMode::kAim, std::nullopt);
  EXPECT_GT(s.run(fresh, 1).request.params.target_m.y, 0.0);

  // Once the kept side closes, the other one wins.
  s.move_opponent(5, {0.9, -0.12});
  EXPECT_GT(s.run(t, 1).request.params.target_m.y, 0.0);
}

TEST(ShootTacticTest, BlockedGoalKicksToATeammateWhoCanDeflect) {
  // The blocker shuts the goal from the ball but not the lane to (0.8, 0.5), nor the goal from
  // there; the turn is 0.896 + 0.600 rad < pi/2, so the deflection scores cos(0.748) ~ 0.73.
  Scene s = shooter_scene();
  s.opponent(5, {0.6, 0.0});
  s.own(2, {0.8, 0.5});
  Shoot t(ShootMode::kAim, std::nullopt);
  const TacticOutput out = s.run(t, 1);
  EXPECT_EQ(out.request.machine, Machine::kMoveBall);
  EXPECT_EQ(out.request.params.kick, KickMode::kKickIfWeCan);
  EXPECT_EQ(out.debug.note, "aim teammate 2");
  const Vec2 target = out.request.params.target_m;
  EXPECT_NEAR(target.x, 0.8, 1e-9);  // the open lane's centre: the teammate itself
  EXPECT_NEAR(target.y, 0.5, 1e-9);
  // A fast pass for the one-touch: 2.5 m/s at the teammate's front, 0.64 m away less the
  // 0.0965 m of front and ball: still sliding there, so v0^2 = 2.5^2 + 2 * 3.6 * d.
  const double travel = Vec2{0.4, 0.5}.norm() - kOnFront;
  EXPECT_NEAR(out.request.params.kick_speed_mps, std::sqrt(2.5 * 2.5 + 2 * 3.6 * travel), 1e-9);
  ASSERT_TRUE(t.last_choice());
  EXPECT_EQ(t.last_choice()->teammate_id, 2);
}

TEST(ShootTacticTest, DeflectModeConsidersOnlyTheNamedRoleAndAimSkipsTheGoalie) {
  Scene s = shooter_scene();
  s.opponent(5, {0.6, 0.0});
  s.own(2, {0.8, -0.5});  // as good as robot 3, mirrored
  s.own(3, {0.8, 0.5});
  Shoot aim_all(ShootMode::kAim, std::nullopt);
  EXPECT_EQ(s.run(aim_all, 1).debug.note, "aim teammate 2");  // the first of equals
  s.belief.goalie_id = 2;
  Shoot skip_goalie(ShootMode::kAim, std::nullopt);
  EXPECT_EQ(s.run(skip_goalie, 1).debug.note, "aim teammate 3");
  s.belief.goalie_id.reset();
  s.bind(1, 3);
  Shoot deflect(ShootMode::kDeflect, RoleRef{1});
  EXPECT_EQ(s.run(deflect, 1).debug.note, "aim teammate 3");
}

TEST(ShootTacticTest, NoAimKicksAtTheGoalCentreWhateverIsInTheWay) {
  Scene s = shooter_scene();
  s.opponent(5, {0.6, 0.0});
  s.own(2, {0.8, 0.5});
  Shoot t(ShootMode::kNoAim, std::nullopt);
  const TacticOutput out = s.run(t, 1);
  EXPECT_EQ(out.request.params.kick, KickMode::kKickIfWeCan);
  EXPECT_NEAR(out.request.params.target_m.x, 1.4, kTol);
  EXPECT_NEAR(out.request.params.target_m.y, 0.0, kTol);
  EXPECT_NEAR(out.request.params.aim_tolerance_rad, kHalfSpan - 0.02, 1e-9);
}

TEST(ShootTacticTest, SucceedsOnceTheBallLeavesTheRobotTowardTheTarget) {
  Scene s = shooter_scene();
  s.ball_at({0.25 + kOnFront, 0.0});
  Shoot t(ShootMode::kAim, std::nullopt);
  EXPECT_EQ(s.run(t, 1).status, TacticStatus::kInProgress);  // on the plate, not yet kicked
  s.ball_at({0.6, 0.0}, {3.5, 0.0});
  const TacticOutput kicked = s.run(t, 1);
  EXPECT_EQ(kicked.status, TacticStatus::kSucceeded);
  EXPECT_EQ(kicked.debug.note, "kicked");
  s.ball_at({0.9, 0.0}, {3.3, 0.0});
  EXPECT_EQ(s.run(t, 1).status, TacticStatus::kSucceeded);  // and it stays so

  // Fast but off toward the wall (0.95 rad off the aim, beyond the tolerance and the slack).
  Scene w = shooter_scene();
  w.ball_at({0.25 + kOnFront, 0.0});
  Shoot wide(ShootMode::kAim, std::nullopt);
  w.run(wide, 1);
  w.ball_at({0.45, 0.15}, {2.0, 2.8});
  EXPECT_EQ(w.run(wide, 1).status, TacticStatus::kInProgress);

  // Fast toward the goal, but the robot was never at the ball: someone else kicked it.
  Scene f = shooter_scene();
  f.ball_at({0.6, 0.0}, {3.5, 0.0});
  Shoot never(ShootMode::kAim, std::nullopt);
  EXPECT_EQ(f.run(never, 1).status, TacticStatus::kInProgress);
}

TEST(ShootTacticTest, WaitsOutsideTheCircleWhileTheLawsKeepItOffTheBall) {
  Scene s = shooter_scene();
  Shoot t(ShootMode::kAim, std::nullopt);
  s.game(world::RunState::kStopped);
  TacticOutput out = s.run(t, 1);
  EXPECT_EQ(out.request.machine, Machine::kPosition);
  // Behind the ball on the line from the goal's centre, 0.5 + 0.09 + 0.02 m from it.
  EXPECT_NEAR(out.request.params.target_m.x, 0.4 - 0.61, 1e-9);
  EXPECT_NEAR(out.request.params.target_m.y, 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(out.request.params.ball_keep_out_m, 0.5);
  EXPECT_TRUE(out.request.params.avoid_ball);

  s.game(world::RunState::kRestartSetup, world::Restart::kKickoff, true);
  EXPECT_EQ(s.run(t, 1).request.machine, Machine::kPosition);  // our kickoff: wait for ' '
  s.game(world::RunState::kRestartReady, world::Restart::kKickoff, true);
  EXPECT_EQ(s.run(t, 1).request.machine, Machine::kMoveBall);
  s.game(world::RunState::kRestartSetup, world::Restart::kDirectFreeKick, true);
  EXPECT_EQ(s.run(t, 1).request.machine, Machine::kMoveBall);  // no ' ' comes for free kicks
  s.game(world::RunState::kRestartReady, world::Restart::kIndirectFreeKick, false);
  EXPECT_EQ(s.run(t, 1).request.machine, Machine::kPosition);  // theirs
}

TEST(ShootTacticTest, EstimatePrefersTheNearerRobotAndChangesNothing) {
  Scene s = shooter_scene();
  s.own(2, {-1.0, 0.6});
  Shoot t(ShootMode::kAim, std::nullopt);
  const double near = s.estimate(t, 1), far = s.estimate(t, 2);
  EXPECT_LT(near, far);
  EXPECT_GT(far, 0.5);
  EXPECT_FALSE(t.last_choice());
  EXPECT_EQ(s.estimate(t, 9), kUnreachable_s);  // not in the belief
}

}  // namespace
}  // namespace stp::tactics
