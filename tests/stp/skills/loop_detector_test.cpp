// On-line loop detection (stp/skills/loop_detector.cpp, paper section 6.2): one-node loops (a
// skill entered from itself or bounced straight back into, repeatedly) and two-node loops (A -> B
// -> A -> B within the window), reported with the skills and the time of first detection; a
// normal sequence of skills (a kick bounces GotoBall -> Kick -> GotoBall) raises nothing.
#include "stp/skills/loop_detector.h"

#include <gtest/gtest.h>

namespace stp::skills {
namespace {

using S = Skill;
using sim::wire::Time;

Time at_frame(std::int64_t f) {
  return Time{8 * f};
}

void feed(LoopDetector& d, S from, S to, std::int64_t frame) {
  d.on_transition(from, to, frame, at_frame(frame));
}

const LoopReport* find(const LoopDetector& d, LoopKind kind, S a, S b) {
  for (const LoopReport& r : d.reports())
    if (r.kind == kind && r.a == a && r.b == b) return &r;
  return nullptr;
}

TEST(LoopDetectorTest, DetectsATwoNodeOscillation) {
  LoopDetector d;
  feed(d, S::kDriveToGoal, S::kGotoBall, 10);
  feed(d, S::kGotoBall, S::kDriveToGoal, 11);
  EXPECT_EQ(find(d, LoopKind::kTwoNode, S::kGotoBall, S::kDriveToGoal), nullptr);
  feed(d, S::kDriveToGoal, S::kGotoBall, 12);
  const LoopReport* r = find(d, LoopKind::kTwoNode, S::kGotoBall, S::kDriveToGoal);
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->count, 1);
  EXPECT_EQ(r->first_detected, at_frame(12));
  feed(d, S::kGotoBall, S::kDriveToGoal, 13);  // it goes on: counted, first time kept
  r = find(d, LoopKind::kTwoNode, S::kGotoBall, S::kDriveToGoal);
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->count, 2);
  EXPECT_EQ(r->first_detected, at_frame(12));
  EXPECT_EQ(r->last_detected, at_frame(13));
}

TEST(LoopDetectorTest, ANormalSequenceIsNoLoop) {
  // Fig. 8: steal, go to the ball, drive, kick; then position and back, seconds apart.
  LoopDetector d;
  feed(d, S::kGotoBall, S::kStealBall, 5);
  feed(d, S::kStealBall, S::kGotoBall, 20);
  feed(d, S::kGotoBall, S::kDriveToGoal, 30);
  feed(d, S::kDriveToGoal, S::kKick, 60);
  feed(d, S::kKick, S::kGotoBall, 62);
  feed(d, S::kGotoBall, S::kKick, 120);  // a kick that fires: GotoBall again two frames on
  feed(d, S::kKick, S::kGotoBall, 122);
  feed(d, S::kGotoBall, S::kPosition, 150);
  feed(d, S::kPosition, S::kGotoBall, 300);
  feed(d, S::kGotoBall, S::kDriveToGoal, 320);
  EXPECT_TRUE(d.reports().empty());
  EXPECT_EQ(d.detections(), 0);
}

TEST(LoopDetectorTest, ASlowAlternationIsOutsideTheWindow) {
  LoopDetector d;
  feed(d, S::kGotoBall, S::kDriveToGoal, 0);
  feed(d, S::kDriveToGoal, S::kGotoBall, 6);
  feed(d, S::kGotoBall, S::kDriveToGoal, 12);  // spans 12 frames > 10
  EXPECT_TRUE(d.reports().empty());
  LoopDetector wide(LoopDetectorConfig{.two_node_window_frames = 20});
  feed(wide, S::kGotoBall, S::kDriveToGoal, 0);
  feed(wide, S::kDriveToGoal, S::kGotoBall, 6);
  feed(wide, S::kGotoBall, S::kDriveToGoal, 12);
  EXPECT_NE(find(wide, LoopKind::kTwoNode, S::kGotoBall, S::kDriveToGoal), nullptr);
}

TEST(LoopDetectorTest, ASkillEnteredFromItselfRepeatedlyIsAOneNodeLoop) {
  LoopDetector d;
  feed(d, S::kGotoBall, S::kGotoBall, 3);  // a machine restarted at the skill it was in
  EXPECT_TRUE(d.reports().empty());        // once is not a loop
  feed(d, S::kGotoBall, S::kGotoBall, 20);
  const LoopReport* r = find(d, LoopKind::kOneNode, S::kGotoBall, S::kGotoBall);
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->first_detected, at_frame(20));
  EXPECT_EQ(find(d, LoopKind::kTwoNode, S::kGotoBall, S::kGotoBall), nullptr);
}

TEST(LoopDetectorTest, ASkillBouncedBackIntoRepeatedlyIsAOneNodeLoop) {
  LoopDetector d;
  feed(d, S::kGotoBall, S::kKick, 40);
  feed(d, S::kKick, S::kGotoBall, 41);  // GotoBall left and entered again a frame later
  EXPECT_TRUE(d.reports().empty());
  // Again within 30 frames of the first bounce (but too slowly to be a two-node oscillation).
  feed(d, S::kGotoBall, S::kKick, 55);
  feed(d, S::kKick, S::kGotoBall, 57);
  const LoopReport* r = find(d, LoopKind::kOneNode, S::kGotoBall, S::kGotoBall);
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->first_detected, at_frame(57));
  EXPECT_EQ(r->count, 1);
  EXPECT_EQ(d.reports().size(), 1u);
  // Three frames away is not "straight back" (reenter_frames = 2).
  LoopDetector later;
  for (int f = 40; f < 130; f += 15) {
    feed(later, S::kGotoBall, S::kKick, f);
    feed(later, S::kKick, S::kGotoBall, f + 3);
  }
  EXPECT_TRUE(later.reports().empty());
}

}  // namespace
}  // namespace stp::skills
