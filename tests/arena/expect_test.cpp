// A scenario's "expect" section: the parser (its keys, and errors that name the file, the key and
// the allowed values), the judging of a sequence over a run's events (time windows, the earliest
// occurrence, "same" robot, forbidden events), and the open width of a goal mouth.
#include "arena/run/expect.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "arena/run/scenario.h"
#include "temp_dir.h"

namespace arena {
namespace {

using arena::testing::contains;
using sim::wire::TeamColour;

std::string scenario_with(std::string_view expect) {
  return std::string(R"({"name": "x", "duration_s": 4, "expect": )") + std::string(expect) + "}";
}

Scenario parse_ok(std::string_view expect) {
  Result<Scenario> r = parse_scenario(scenario_with(expect), "test.json");
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().what());
  return r.ok() ? r.value() : Scenario{};
}

std::string error_of(std::string_view expect) {
  Result<Scenario> r = parse_scenario(scenario_with(expect), "test.json");
  return r.ok() ? "" : r.error().what();
}

RunEvent event(RunEventKind kind, std::int64_t tick, std::optional<int> robot = std::nullopt,
               std::string name = "", TeamColour team = TeamColour::kYellow) {
  RunEvent e;
  e.kind = kind;
  e.tick = tick;
  e.team = team;
  e.robot = robot;
  e.name = std::move(name);
  return e;
}

EventPredicate predicate(RunEventKind kind, TeamColour team = TeamColour::kYellow) {
  EventPredicate p;
  p.kind = kind;
  p.team = team;
  return p;
}

constexpr sim::wire::TickRate kRate{240};

TEST(ExpectTest, ReadsSequenceWindowsAndForbid) {
  const Scenario s = parse_ok(R"([{"name": "deflection", "description": "d",
      "sequence": [{"event": "kick", "team": "yellow", "tactic": "shoot"},
                   {"event": "goal", "team": "yellow", "kind": "deflection", "within_s": 1.0}],
      "forbid": [{"event": "touch", "team": "blue", "robot": 2}]}])");
  ASSERT_EQ(s.expect.size(), 1u);
  const ExpectCriterion& c = s.expect[0];
  EXPECT_EQ(c.name, "deflection");
  ASSERT_EQ(c.sequence.size(), 2u);
  EXPECT_EQ(c.sequence[0].event.kind, RunEventKind::kKick);
  EXPECT_EQ(c.sequence[0].event.name, "shoot");
  EXPECT_FALSE(c.sequence[0].within_s);
  EXPECT_EQ(c.sequence[1].event.name, "deflection");
  EXPECT_EQ(c.sequence[1].within_s, 1.0);
  ASSERT_EQ(c.forbid.size(), 1u);
  EXPECT_EQ(c.forbid[0].team, TeamColour::kBlue);
  EXPECT_EQ(c.forbid[0].robot, 2);
}

TEST(ExpectTest, NoExpectMeansNoCriteria) {
  Result<Scenario> r = parse_scenario(R"({"name": "x", "duration_s": 1})", "test.json");
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r.value().expect.empty());
}

TEST(ExpectTest, ErrorsNameTheKeyAndWhatIsAllowed) {
  EXPECT_TRUE(
      contains(error_of(R"([{"name": "a", "sequence": [{"event": "dance", "team": "yellow"}]}])"),
               "test.json: key 'expect[0].sequence[0].event': expected one of touch, kick"));
  EXPECT_TRUE(
      contains(error_of(R"([{"name": "a", "sequence": [{"event": "kick", "team": "red"}]}])"),
               "key 'expect[0].sequence[0].team': expected \"yellow\" or \"blue\""));
  EXPECT_TRUE(contains(
      error_of(
          R"([{"name": "a", "sequence": [{"event": "kick", "team": "blue", "within_s": 1}]}])"),
      "key 'expect[0].sequence[0].within_s': is not allowed in the first step"));
  EXPECT_TRUE(contains(error_of(R"([{"name": "a", "sequence": [{"event": "kick", "team": "blue"},
                                              {"event": "goal", "team": "blue", "within_s": 9}]}])"),
                       "key 'expect[0].sequence[1].within_s': must be in [0, 4], got 9"));
  EXPECT_TRUE(contains(
      error_of(
          R"([{"name": "a", "sequence": [{"event": "skill", "team": "blue", "skill": "Dance"}]}])"),
      "key 'expect[0].sequence[0].skill': expected one of GotoBall, StealBall"));
  EXPECT_TRUE(contains(
      error_of(R"([{"name": "a", "sequence": [{"event": "touch", "team": "blue", "robot": 7}]}])"),
      "key 'expect[0].sequence[0].robot': expected an id in [0, 5), got 7"));
  EXPECT_TRUE(contains(
      error_of(
          R"([{"name": "a", "sequence": [{"event": "touch", "team": "blue", "robot": "same"}]}])"),
      "key 'expect[0].sequence[0].robot': expected an id in [0, 5), got string"));
  EXPECT_TRUE(contains(
      error_of(
          R"([{"name": "a", "sequence": [{"event": "goal", "team": "blue", "kind": "header"}]}])"),
      "key 'expect[0].sequence[0].kind': expected one of open_play, restart"));
  EXPECT_TRUE(contains(
      error_of(
          R"([{"name": "a", "sequence": [{"event": "play_end", "team": "blue", "result": "won"}]}])"),
      "key 'expect[0].sequence[0].result': expected one of succeeded, completed"));
  EXPECT_TRUE(contains(
      error_of(
          R"([{"name": "a", "sequence": [{"event": "gap_open", "team": "blue", "min_width_m": 2}]}])"),
      "key 'expect[0].sequence[0].min_width_m': must be in [0.01, 0.7], got 2"));
  EXPECT_TRUE(contains(
      error_of(
          R"([{"name": "a", "sequence": [{"event": "goal", "team": "blue", "skill": "Kick"}]}])"),
      "key 'expect[0].sequence[0].skill': unknown key"));
  EXPECT_TRUE(contains(error_of(R"([{"name": "a", "sequence": []}])"),
                       "key 'expect[0].sequence': must hold at least one step"));
  EXPECT_TRUE(contains(error_of(R"([{"name": "a"}])"), "key 'expect[0].sequence'"));
  EXPECT_TRUE(contains(error_of(R"([{"name": "a", "sequence": [{"event": "kick", "team": "blue"}]},
                                    {"name": "a", "sequence": [{"event": "kick", "team": "blue"}]}])"),
                       "key 'expect[1].name': \"a\" is used by an earlier criterion"));
}

ExpectCriterion kick_then_goal(double within_s) {
  ExpectCriterion c;
  c.name = "c";
  EventPredicate kick = predicate(RunEventKind::kKick);
  EventPredicate goal = predicate(RunEventKind::kGoal);
  c.sequence = {{kick, std::nullopt}, {goal, within_s}};
  return c;
}

TEST(ExpectTest, MetWithinTheWindowOnly) {
  const std::vector<RunEvent> events = {event(RunEventKind::kKick, 240, 1),
                                        event(RunEventKind::kGoal, 600, 1, "open_play")};
  EXPECT_FALSE(evaluate(kick_then_goal(1.0), events, kRate).met);
  const ExpectResult r = evaluate(kick_then_goal(2.0), events, kRate);
  ASSERT_TRUE(r.met);
  EXPECT_DOUBLE_EQ(r.start_s, 1.0);
  EXPECT_DOUBLE_EQ(r.end_s, 2.5);
  EXPECT_DOUBLE_EQ(r.duration_s(), 1.5);
  ASSERT_EQ(r.step_s.size(), 2u);
}

// The earliest match of a middle step is not always the one that lets the last step follow: the
// search tries the later one too.
TEST(ExpectTest, BacktracksOverAMiddleStep) {
  ExpectCriterion c;
  c.name = "c";
  c.sequence = {{predicate(RunEventKind::kSkill), std::nullopt},
                {predicate(RunEventKind::kKick), std::nullopt},
                {predicate(RunEventKind::kGoal), 1.0}};
  const std::vector<RunEvent> events = {
      event(RunEventKind::kSkill, 0, 1), event(RunEventKind::kKick, 24, 1),
      event(RunEventKind::kKick, 480, 1), event(RunEventKind::kGoal, 600, 1)};
  const ExpectResult r = evaluate(c, events, kRate);
  ASSERT_TRUE(r.met);
  EXPECT_EQ(r.steps[1].tick, 480);
}

TEST(ExpectTest, SameRobotAndNamesMustMatch) {
  ExpectCriterion c;
  c.name = "c";
  EventPredicate steal = predicate(RunEventKind::kSkill);
  steal.name = "StealBall";
  EventPredicate kick = predicate(RunEventKind::kSkill);
  kick.name = "Kick";
  kick.same_robot = true;
  c.sequence = {{steal, std::nullopt}, {kick, 3.0}};
  std::vector<RunEvent> events = {event(RunEventKind::kSkill, 0, 1, "StealBall"),
                                  event(RunEventKind::kSkill, 100, 2, "Kick")};
  EXPECT_FALSE(evaluate(c, events, kRate).met);
  events.push_back(event(RunEventKind::kSkill, 200, 1, "Kick"));
  EXPECT_TRUE(evaluate(c, events, kRate).met);
}

TEST(ExpectTest, KickMatchesTheFirstWordOfItsTactic) {
  EventPredicate p = predicate(RunEventKind::kKick);
  p.name = "shoot";
  EXPECT_TRUE(matches(p, event(RunEventKind::kKick, 0, 1, "shoot D 2"), std::nullopt));
  EXPECT_FALSE(matches(p, event(RunEventKind::kKick, 0, 1, "pass 2"), std::nullopt));
  EXPECT_FALSE(
      matches(p, event(RunEventKind::kKick, 0, 1, "shoot A", TeamColour::kBlue), std::nullopt));
}

TEST(ExpectTest, AForbiddenEventBetweenStepsBreaksTheSequence) {
  ExpectCriterion c = kick_then_goal(2.0);
  c.forbid = {predicate(RunEventKind::kTouch, TeamColour::kBlue)};
  const std::vector<RunEvent> events = {
      event(RunEventKind::kKick, 0, 1), event(RunEventKind::kTouch, 100, 3, "", TeamColour::kBlue),
      event(RunEventKind::kGoal, 200, 1), event(RunEventKind::kKick, 300, 1),
      event(RunEventKind::kGoal, 400, 1)};
  const ExpectResult r = evaluate(c, events, kRate);
  ASSERT_TRUE(r.met);
  EXPECT_EQ(r.steps[0].tick, 300);  // the first kick was spoiled by the blue touch
}

TEST(ExpectTest, ResultJsonCarriesTheStepTimes) {
  const std::vector<RunEvent> events = {event(RunEventKind::kKick, 240, 1, "shoot A"),
                                        event(RunEventKind::kGoal, 360, 1, "deflection")};
  const Json j = to_json(evaluate(kick_then_goal(1.0), events, kRate));
  EXPECT_EQ(j.at("met"), true);
  EXPECT_EQ(j.at("duration_s"), 0.5);
  EXPECT_EQ(j.at("steps").at(1).at("event"), "goal");
  EXPECT_EQ(j.at("steps").at(1).at("name"), "deflection");
  EXPECT_EQ(j.at("steps").at(1).at("t_s"), 1.5);
  EXPECT_FALSE(to_json(evaluate(kick_then_goal(1.0), {}, kRate)).contains("steps"));
}

TEST(RunEventsTest, OpenGoalWidthIsWhatNoBlockerShadows) {
  const sim::WorldConfig world;
  sim::WorldTruth truth;
  truth.ball.pos_m = {0.4, 0.0};
  EXPECT_NEAR(open_goal_width_m(truth, world, 1, TeamColour::kBlue), world.field.goal_width_m,
              0.011);
  // A blue robot in the middle of the mouth's line: two gaps are left, each under half the mouth.
  sim::RobotTruth blocker;
  blocker.team = TeamColour::kBlue;
  blocker.pos_m = {1.0, 0.0};
  truth.robots.push_back(blocker);
  const double width = open_goal_width_m(truth, world, 1, TeamColour::kBlue);
  EXPECT_LT(width, world.field.goal_width_m / 2);
  EXPECT_GT(width, 0.0);
  // A yellow robot there blocks nothing for yellow's shot (own robots are not counted).
  EXPECT_NEAR(open_goal_width_m(truth, world, 1, TeamColour::kYellow), world.field.goal_width_m,
              0.011);
}

}  // namespace
}  // namespace arena
