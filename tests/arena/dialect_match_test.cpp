// A short match (detections, 2 x 45 s) of the team whose playbook is written in the CMDragons'02
// dialect (playbooks/cmdragons02/cmdragons02.plb, docs/play-language.md) against the wall: the
// plays load through the team config, the team selects offensive, defensive and restart plays
// from that playbook, and it scores. Seeds 1-3 each scored twice when this was written; seed 1 is
// asserted.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "arena/run/match.h"
#include "arena/run/scenario_run.h"

namespace arena {
namespace {

TEST(DialectMatchTest, TheDialectPlaybookSelectsEveryKindOfPlayAndScores) {
  const std::filesystem::path teams =
      std::filesystem::path(STP_ARENA_SOURCE_DIR) / "playbooks/teams";
  MatchConfig config;
  config.world.referee.half_duration_s = 45.0;
  config.world.referee.half_time_break_s = 1.0;
  config.perception.mode = PerceptionMode::kDetections;
  MatchSetup s;
  s.config = config;
  s.yellow =
      load_match_team(teams / "cmdragons02_dialect.json", config, sim::wire::TeamColour::kYellow)
          .value();
  s.blue = load_match_team(teams / "wall.json", config, sim::wire::TeamColour::kBlue).value();
  NullLogSink sink;
  const MatchSummary m = run_scenario(match_scenario(s, 1), 1, sink);

  ASSERT_FALSE(m.plays.empty());
  const TeamPlaySummary& yellow = m.plays[0];
  ASSERT_EQ(yellow.team, sim::wire::TeamColour::kYellow);
  std::set<std::string> offense, defense, restarts;
  for (const stp::plays::PlayRecord& r : yellow.history) {
    if (r.name.starts_with("o2_")) offense.insert(r.name);
    if (r.name.starts_with("d_")) defense.insert(r.name);
    if (r.name.starts_with("k_") || r.name.starts_with("f_") || r.name.starts_with("p_"))
      restarts.insert(r.name);
  }
  EXPECT_GE(offense.size(), 2u);
  EXPECT_GE(defense.size(), 1u);
  EXPECT_GE(restarts.size(), 2u);  // at least the two kickoffs
  EXPECT_GE(m.score.yellow, 1);
}

}  // namespace
}  // namespace arena
