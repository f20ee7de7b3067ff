// RefBox characters to Referee messages (arena/ssl/ssl_referee.h, docs/ssl-export.md): each
// character maps to its command with the next counter and its time; the stage follows the
// halves; the score, cards, timeouts and goalkeepers are the team info.
#include "arena/ssl/ssl_referee.h"

#include <gtest/gtest.h>

namespace arena::ssl {
namespace {

TEST(SslRefereeTest, EveryCommandCharacterHasItsCommand) {
  EXPECT_EQ(command_of('H'), Referee::HALT);
  EXPECT_EQ(command_of('S'), Referee::STOP);
  EXPECT_EQ(command_of('s'), Referee::FORCE_START);
  EXPECT_EQ(command_of(' '), Referee::NORMAL_START);
  EXPECT_EQ(command_of('k'), Referee::PREPARE_KICKOFF_YELLOW);
  EXPECT_EQ(command_of('K'), Referee::PREPARE_KICKOFF_BLUE);
  EXPECT_EQ(command_of('p'), Referee::PREPARE_PENALTY_YELLOW);
  EXPECT_EQ(command_of('P'), Referee::PREPARE_PENALTY_BLUE);
  EXPECT_EQ(command_of('f'), Referee::DIRECT_FREE_YELLOW);
  EXPECT_EQ(command_of('F'), Referee::DIRECT_FREE_BLUE);
  EXPECT_EQ(command_of('i'), Referee::INDIRECT_FREE_YELLOW);
  EXPECT_EQ(command_of('I'), Referee::INDIRECT_FREE_BLUE);
  EXPECT_EQ(command_of('t'), Referee::TIMEOUT_YELLOW);
  EXPECT_EQ(command_of('T'), Referee::TIMEOUT_BLUE);
  EXPECT_EQ(command_of('g'), Referee::GOAL_YELLOW);
  EXPECT_EQ(command_of('G'), Referee::GOAL_BLUE);
  EXPECT_EQ(command_of('z'), Referee::STOP);
  EXPECT_EQ(command_of('h'), Referee::HALT);
  for (char none : {'1', '2', 'c', 'y', 'Y', 'r', 'R', 'x'}) EXPECT_FALSE(command_of(none));
}

LogFrameLine line_at(double t_s, const char* phase, int yellow = 0, int blue = 0) {
  LogFrameLine line;
  line.t_s = t_s;
  line.phase = phase;
  line.score = {yellow, blue};
  return line;
}

TEST(SslRefereeTest, StagesFollowTheHalvesAndTheClock) {
  LogStreamHeader header;
  header.teams = {"cmdragons", "wall"};
  header.config.referee.half_duration_s = 60.0;
  header.config.referee.goalie_id_blue = 3;
  RefereeTranslator referee(header);
  EXPECT_EQ(referee.message(0).stage(), Referee::NORMAL_FIRST_HALF_PRE);
  EXPECT_EQ(referee.message(0).blue().goalkeeper(), 3u);
  EXPECT_EQ(referee.message(0).yellow().name(), "cmdragons");

  referee.advance(line_at(0.0, "pre_match"));
  EXPECT_TRUE(referee.deliver('1', 0));
  EXPECT_TRUE(referee.deliver('S', 0));
  EXPECT_TRUE(referee.deliver('k', 1'000'000));
  referee.advance(line_at(2.0, "kickoff"));
  EXPECT_TRUE(referee.deliver(' ', 2'000'000));
  const Referee& started = referee.message(2'000'000);
  EXPECT_EQ(started.stage(), Referee::NORMAL_FIRST_HALF);
  EXPECT_EQ(started.command(), Referee::NORMAL_START);
  EXPECT_EQ(started.command_counter(), 3u);  // S, k, ' ' ('1' is no command)
  EXPECT_EQ(started.command_timestamp(), 2'000'000u);
  EXPECT_TRUE(started.blue_team_on_positive_half());

  referee.advance(line_at(12.0, "running", 1, 0));
  const Referee& later = referee.message(12'000'000);
  EXPECT_EQ(later.yellow().score(), 1u);
  // The clock ran from 2 s to 12 s (the line at 0 s was before the match: no clock).
  EXPECT_EQ(later.stage_time_left(), 50'000'000);

  EXPECT_TRUE(referee.deliver('h', 12'000'000));
  EXPECT_EQ(referee.message(12'000'000).stage(), Referee::NORMAL_HALF_TIME);
  EXPECT_EQ(referee.message(12'000'000).command(), Referee::HALT);
  EXPECT_TRUE(referee.deliver('2', 22'000'000));
  EXPECT_EQ(referee.message(22'000'000).stage(), Referee::NORMAL_SECOND_HALF_PRE);
  EXPECT_FALSE(referee.message(22'000'000).blue_team_on_positive_half());
  referee.advance(line_at(130.0, "ended", 1, 2));
  EXPECT_EQ(referee.message(130'000'000).stage(), Referee::POST_GAME);
}

TEST(SslRefereeTest, CardsAndTimeoutsCountPerTeam) {
  LogStreamHeader header;
  RefereeTranslator referee(header);
  referee.advance(line_at(0.0, "stopped"));
  EXPECT_TRUE(referee.deliver('Y', 0));
  EXPECT_TRUE(referee.deliver('r', 0));
  EXPECT_TRUE(referee.deliver('t', 0));
  referee.advance(line_at(30.0, "timeout"));
  referee.advance(line_at(40.0, "stopped"));  // the phase of the line before counts
  const Referee& m = referee.message(40'000'000);
  EXPECT_EQ(m.blue().yellow_cards(), 1u);
  EXPECT_EQ(m.yellow().red_cards(), 1u);
  EXPECT_EQ(m.command(), Referee::TIMEOUT_YELLOW);
  EXPECT_EQ(m.yellow().timeouts(), 3u);
  EXPECT_EQ(m.yellow().timeout_time(), 290'000'000u);  // 10 s of the timeout used
  EXPECT_EQ(m.blue().timeouts(), 4u);
  EXPECT_EQ(m.command_counter(), 1u);  // cards change no command
}

}  // namespace
}  // namespace arena::ssl
