// Names of skills, causes and machines (stp/skills/skill.cpp, cause.cpp, skill_request.cpp,
// robot_command.cpp): the paper's CamelCase, as printed in Table 11.
#include <gtest/gtest.h>

#include <string>

#include "stp/nav/robot_command.h"
#include "stp/skills/cause.h"
#include "stp/skills/skill.h"
#include "stp/skills/skill_request.h"

namespace stp::skills {
namespace {

TEST(SkillNamesTest, SkillsAreTable11CamelCase) {
  EXPECT_EQ(std::string(to_string(Skill::kGotoBall)), "GotoBall");
  EXPECT_EQ(std::string(to_string(Skill::kStealBall)), "StealBall");
  EXPECT_EQ(std::string(to_string(Skill::kDriveToGoal)), "DriveToGoal");
  EXPECT_EQ(std::string(to_string(Skill::kBumpToGoal)), "BumpToGoal");
  EXPECT_EQ(std::string(to_string(Skill::kKick)), "Kick");
  EXPECT_EQ(std::string(to_string(Skill::kSpinAtBall)), "SpinAtBall");
  EXPECT_EQ(std::string(to_string(Skill::kPosition)), "Position");
  EXPECT_EQ(std::string(to_string(Skill::kPullOffWall)), "PullOffWall");
  EXPECT_EQ(std::string(to_string(Skill::kDribbleToPosition)), "DribbleToPosition");
  EXPECT_EQ(std::string(to_string(Skill::kReceiveBall)), "ReceiveBall");
  EXPECT_EQ(std::string(to_string(Skill::kBlock)), "Block");
  EXPECT_EQ(std::string(to_string(Skill::kStop)), "Stop");
  EXPECT_EQ(std::string(to_string(Skill::kVelocity)), "Velocity");
}

TEST(SkillNamesTest, CausesAreTable11CamelCase) {
  EXPECT_EQ(std::string(to_string(Cause::kCommand)), "Command");
  EXPECT_EQ(std::string(to_string(Cause::kGotAShot)), "GotAShot");
  EXPECT_EQ(std::string(to_string(Cause::kWithinDriveRange)), "WithinDriveRange");
  EXPECT_EQ(std::string(to_string(Cause::kCanSteal)), "CanSteal");
  EXPECT_EQ(std::string(to_string(Cause::kSpinOffWall)), "SpinOffWall");
  EXPECT_EQ(std::string(to_string(Cause::kCanBump)), "CanBump");
  EXPECT_EQ(std::string(to_string(Cause::kBallAwayFromMe)), "BallAwayFromMe");
  EXPECT_EQ(std::string(to_string(Cause::kBallAwayFromOpp)), "BallAwayFromOpp");
  EXPECT_EQ(std::string(to_string(Cause::kCanKick)), "CanKick");
  EXPECT_EQ(std::string(to_string(Cause::kBallTooFarToSide)), "BallTooFarToSide");
  EXPECT_EQ(std::string(to_string(Cause::kTargetTooFar)), "TargetTooFar");
  EXPECT_EQ(std::string(to_string(Cause::kBallNotOnFront)), "BallNotOnFront");
  EXPECT_EQ(std::string(to_string(Cause::kBallMoved)), "BallMoved");
  EXPECT_EQ(std::string(to_string(Cause::kBallInDefenseArea)), "BallInDefenseArea");
}

TEST(SkillNamesTest, MachinesAndModesHaveNames) {
  EXPECT_EQ(std::string(to_string(Machine::kMoveBall)), "MoveBall");
  EXPECT_EQ(std::string(to_string(Machine::kDribbleToPoint)), "DribbleToPoint");
  EXPECT_EQ(std::string(to_string(Machine::kGoalie)), "Goalie");
  EXPECT_EQ(std::string(to_string(nav::CommandMode::kNavigate)), "navigate");
  EXPECT_EQ(std::string(to_string(nav::CommandMode::kMove)), "move");
  EXPECT_EQ(std::string(to_string(KickMode::kKickIfWeCan)), "KickIfWeCan");
  EXPECT_EQ(std::string(to_string(TacticKind::kCharge)), "charge");
}

}  // namespace
}  // namespace stp::skills
