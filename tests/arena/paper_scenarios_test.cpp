// The paper scenarios (scenarios/paper/, one per figure of the paper's section 6): each loads with
// playbook teams on both sides and its figure's criterion, and on seeds 1 and 2 sets up the
// situation the figure describes, checked by a criterion added here (the ball handler of the
// deflection play kicks; a gap opens on goal at the ball; the ball rolls to the second robot; the
// robot steals the ball). Each run judges and reports the figure's own criterion; whether it is
// met is what `arena reproduce` reports (README, "The paper's figures"), not asserted here, as
// the figures are not reproduced by the current skills.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "arena/log/log_sink.h"
#include "arena/run/perceiving_team.h"
#include "arena/run/scenario.h"

namespace arena {
namespace {

using sim::wire::TeamColour;

Scenario load(const std::string& name) {
  const auto path =
      std::filesystem::path(STP_ARENA_SOURCE_DIR) / "scenarios" / "paper" / (name + ".json");
  Result<Scenario> r = load_scenario(path);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().what());
  return r.ok() ? r.value() : Scenario{};
}

EventPredicate predicate(RunEventKind kind, TeamColour team = TeamColour::kYellow) {
  EventPredicate p;
  p.kind = kind;
  p.team = team;
  return p;
}

ExpectCriterion setup_check(EventPredicate p) {
  ExpectCriterion c;
  c.name = "setup";
  c.sequence = {{p, std::nullopt}};
  return c;
}

// Both teams act from a playbook (not scripted robots); the figure's criterion is there.
void expect_playbook_teams(const Scenario& s, const std::string& criterion) {
  for (TeamColour t : sim::wire::kBothTeams) {
    const stp::TeamConfig config = team_config_for(s.teams.of(t), s.config, t);
    EXPECT_TRUE(config.playbook.has_value()) << sim::wire::to_string(t);
  }
  ASSERT_EQ(s.expect.size(), 1u);
  EXPECT_EQ(s.expect[0].name, criterion);
}

// Runs seeds 1 and 2 with the setup check added: it holds on both, and the figure's criterion
// is judged and reported.
void expect_situation(Scenario s, const std::string& criterion, const EventPredicate& setup) {
  expect_playbook_teams(s, criterion);
  s.expect.push_back(setup_check(setup));
  for (std::uint64_t seed : {1, 2}) {
    StringLogSink sink;
    const MatchSummary summary = run_scenario(s, seed, sink);
    ASSERT_EQ(summary.expect.size(), 2u);
    EXPECT_EQ(summary.expect[0].name, criterion);
    EXPECT_TRUE(summary.expect[1].met) << s.name << " seed " << seed;
  }
}

TEST(PaperScenariosTest, Fig5TheDeflectionPlaysBallHandlerKicks) {
  EventPredicate kick = predicate(RunEventKind::kKick);
  kick.name = "shoot";
  expect_situation(load("fig5_deflection"), "deflection_goal", kick);
}

TEST(PaperScenariosTest, Fig6AGapOpensOnGoalAtTheBall) {
  EventPredicate gap = predicate(RunEventKind::kGapOpen);
  gap.min_width_m = 0.2;
  expect_situation(load("fig6_opportunism"), "shot_at_gap", gap);
}

TEST(PaperScenariosTest, Fig7TheBallRollsToTheSecondRobot) {
  EventPredicate touch = predicate(RunEventKind::kTouch);
  touch.robot = 3;
  expect_situation(load("fig7_role_switch"), "switch_then_play_goes_on", touch);
}

TEST(PaperScenariosTest, Fig8TheRobotStealsTheBall) {
  EventPredicate steal = predicate(RunEventKind::kSkill);
  steal.name = "StealBall";
  expect_situation(load("fig8_shoot_sequence"), "skill_order_then_goal", steal);
}

}  // namespace
}  // namespace arena
