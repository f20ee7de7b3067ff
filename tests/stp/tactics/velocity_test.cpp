// The velocity tactic (stp/tactics/velocity.cpp, paper Table 2): the velocity as given, robot
// frame, through the Velocity machine; any seen robot can start it at once.
#include "stp/tactics/velocity.h"

#include <gtest/gtest.h>

namespace stp::tactics {
namespace {

TEST(VelocityTacticTest, SendsTheGivenVelocity) {
  world::Belief b;
  world::OwnRobot r;
  r.id = 2;
  b.own.push_back(r);
  Velocity t(0.5, -0.2, 1.5);
  RoleBindings roles;
  sim::wire::RandomStream rng(1, "test");
  const TacticContext ctx{b, 2, roles, rng};
  const TacticOutput out = t.run(ctx);
  EXPECT_EQ(t.name(), "velocity");
  EXPECT_FALSE(t.active());
  EXPECT_EQ(out.request.machine, skills::Machine::kVelocity);
  EXPECT_EQ(out.request.params.vx_mps, 0.5);
  EXPECT_EQ(out.request.params.vy_mps, -0.2);
  EXPECT_EQ(out.request.params.omega_radps, 1.5);
  EXPECT_EQ(t.estimated_time_s(ctx), 0.0);
  const TacticContext missing{b, 4, roles, rng};
  EXPECT_EQ(t.estimated_time_s(missing), kUnreachable_s);
}

}  // namespace
}  // namespace stp::tactics
