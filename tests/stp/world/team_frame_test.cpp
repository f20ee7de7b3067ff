// The team frame (stp/team_frame.cpp): each team attacks +x in its own frame, and the frame
// flips when the second half starts.
#include "stp/world/team_frame.h"

#include <gtest/gtest.h>

#include <numbers>

namespace stp::world {
namespace {

using sim::wire::TeamColour;
using sim::wire::Vec2;

TEST(TeamFrameTest, YellowKeepsTheWorldFrameAndBlueIsTurnedInTheFirstHalf) {
  const TeamFrame yellow = TeamFrame::first_half(TeamColour::kYellow);
  const TeamFrame blue = TeamFrame::first_half(TeamColour::kBlue);
  EXPECT_EQ(yellow.to_team({1.0, 0.5}), (Vec2{1.0, 0.5}));
  // Blue's own goal is at world +x, so in blue's frame it is at -x.
  EXPECT_EQ(blue.to_team({1.4, 0.0}), (Vec2{-1.4, -0.0}));
  EXPECT_NEAR(blue.angle_to_team(0.0), std::numbers::pi, 1e-12);
  EXPECT_EQ(blue.to_world(blue.to_team({0.3, -0.2})), (Vec2{0.3, -0.2}));
}

TEST(TeamFrameTest, SecondHalfSwitchesEnds) {
  TeamFrame yellow = TeamFrame::first_half(TeamColour::kYellow);
  yellow.on_referee(sim::wire::RefereeCommand::kHalfTime);
  EXPECT_TRUE(yellow.defends_negative_x());
  yellow.on_referee(sim::wire::RefereeCommand::kSecondHalf);
  EXPECT_FALSE(yellow.defends_negative_x());
  EXPECT_EQ(yellow.to_team({1.4, 0.0}), (Vec2{-1.4, -0.0}));
}

TEST(TeamFrameTest, WrapAngleStaysInHalfOpenRange) {
  EXPECT_NEAR(wrap_angle(3 * std::numbers::pi), std::numbers::pi, 1e-12);
  EXPECT_NEAR(wrap_angle(-std::numbers::pi), std::numbers::pi, 1e-12);
  EXPECT_NEAR(wrap_angle(0.5), 0.5, 1e-12);
}

}  // namespace
}  // namespace stp::world
