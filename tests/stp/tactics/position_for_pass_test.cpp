// The position_for_pass tactic (stp/tactics/position_for_pass.cpp, paper Table 2 and section
// 4.3): the sample-based target in the region valued by eval::receive_pass_value, drawn from the
// stream passed in and nothing else (same seed, same target; exactly two draws per sample), the
// previous target kept while near-optimal and dropped when it is no longer, an open lane chosen
// over a blocked one, an estimate that draws nothing.
#include "stp/tactics/position_for_pass.h"

#include <gtest/gtest.h>

namespace stp::tactics {
namespace {

constexpr int kMe = 3;

world::Belief belief(Vec2 ball) {
  world::Belief b;
  b.game.run = world::RunState::kRunning;
  b.ball.valid = true;
  b.ball.pos_m = ball;
  world::OwnRobot me;
  me.id = kMe;
  me.pos_m = {0.5, -0.9};
  b.own.push_back(me);
  world::OwnRobot passer;  // on the ball: not an obstacle of its own pass
  passer.id = 1;
  passer.pos_m = ball + Vec2{-0.1, 0.0};
  b.own.push_back(passer);
  return b;
}

void add_opponent(world::Belief& b, int track, Vec2 p) {
  world::Opponent o;
  o.track_id = track;
  o.pos_m = p;
  b.opponents.push_back(o);
}

// Table 8's `position_for_pass { R { 1000 0 } { 700 0 } 500 }`.
Region table8_region() {
  return Region{RectArea{{Coordinate::Origin::kAbsolute, {1.0, 0.0}},
                         {Coordinate::Origin::kAbsolute, {0.7, 0.0}},
                         0.5}};
}

// A strip across the field in front of their goal, x = 0.8, y in [-0.6, 0.6].
Region strip_region() {
  return Region{RectArea{{Coordinate::Origin::kAbsolute, {0.8, -0.6}},
                         {Coordinate::Origin::kAbsolute, {0.8, 0.6}},
                         0.1}};
}

TacticOutput run(PositionForPass& t, const world::Belief& b, sim::wire::RandomStream& rng) {
  RoleBindings roles;
  return t.run(TacticContext{b, kMe, roles, rng});
}

TEST(PositionForPassTacticTest, SameSeedGivesTheSameTargetFromTheStreamAlone) {
  const world::Belief b = belief({0.0, 0.0});
  PositionForPass a(table8_region()), c(table8_region());
  sim::wire::RandomStream ra(42, "decisions"), rc(42, "decisions");
  const TacticOutput oa = run(a, b, ra), oc = run(c, b, rc);
  EXPECT_EQ(oa.request, oc.request);
  EXPECT_EQ(oa.request.machine, skills::Machine::kPosition);
  EXPECT_TRUE(oa.request.params.avoid_ball);
  EXPECT_TRUE(oa.request.params.face_ball);
  // 50 samples of two draws each, from this stream and no other.
  sim::wire::RandomStream expected(42, "decisions");
  for (int i = 0; i < 100; ++i) expected.uniform();
  EXPECT_EQ(ra.next_u64(), expected.next_u64());
  // The target is in the region: x in [0.7, 1.0], |y| <= 0.25.
  const Vec2 p = oa.request.params.target_m;
  EXPECT_GE(p.x, 0.7);
  EXPECT_LE(p.x, 1.0);
  EXPECT_LE(std::abs(p.y), 0.25);
  // Another seed samples other points.
  PositionForPass d(table8_region());
  sim::wire::RandomStream rd(43, "decisions");
  EXPECT_NE(run(d, b, rd).request.params.target_m, p);
}

TEST(PositionForPassTacticTest, KeepsItsTargetWhileNearOptimalAndDropsItWhenBlocked) {
  world::Belief b = belief({0.0, 0.0});
  PositionForPass t(strip_region());
  sim::wire::RandomStream rng(7, "decisions");
  const Vec2 first = run(t, b, rng).request.params.target_m;
  // Fresh samples next frame, the same world: the old target is still within alpha.
  for (int frame = 0; frame < 5; ++frame) {
    const TacticOutput out = run(t, b, rng);
    EXPECT_EQ(out.request.params.target_m, first) << frame;
    EXPECT_NE(out.debug.note.find("kept"), std::string::npos);
  }
  // An opponent steps onto the pass lane right in front of the target: it is no longer near
  // the best, and the tactic moves.
  add_opponent(b, 5, first * 0.85);
  const Vec2 moved = run(t, b, rng).request.params.target_m;
  EXPECT_NE(moved, first);
  EXPECT_GT((moved - first).norm(), 0.1);
}

TEST(PositionForPassTacticTest, PrefersTheOpenLaneToTheBlockedOne) {
  world::Belief b = belief({0.0, 0.0});
  // A wall of opponents halfway along the passes to the strip's upper half.
  for (int i = 0; i < 4; ++i) add_opponent(b, 10 + i, {0.4, 0.05 + 0.1 * i});
  for (std::uint64_t seed = 11; seed < 16; ++seed) {
    PositionForPass t(strip_region());
    sim::wire::RandomStream rng(seed, "decisions");
    EXPECT_LT(run(t, b, rng).request.params.target_m.y, -0.05) << seed;
  }
}

TEST(PositionForPassTacticTest, EstimateDrawsNothingAndPrefersTheNearerRobot) {
  world::Belief b = belief({0.0, 0.0});
  world::OwnRobot near;
  near.id = 4;
  near.pos_m = {0.8, 0.1};
  b.own.push_back(near);
  const PositionForPass t(table8_region());
  RoleBindings roles;
  sim::wire::RandomStream rng(5, "decisions");
  const double t_near = t.estimated_time_s(TacticContext{b, 4, roles, rng});
  const double t_far = t.estimated_time_s(TacticContext{b, kMe, roles, rng});
  EXPECT_LT(t_near, t_far);
  sim::wire::RandomStream untouched(5, "decisions");
  EXPECT_EQ(rng.next_u64(), untouched.next_u64());
}

}  // namespace
}  // namespace stp::tactics
