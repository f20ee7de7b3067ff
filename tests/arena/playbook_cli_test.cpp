// `arena playbook check` and `arena playbook show` (arena/cli/playbook_cli.cpp): one line per valid
// play, errors with file, line and column and a failing result, canonical text that parses back.
#include "arena/cli/playbook_cli.h"

#include <gtest/gtest.h>

#include <fstream>

#include "run_arena.h"
#include "stp/plays/language/play_parser.h"
#include "temp_dir.h"

namespace arena {
namespace {

namespace fs = std::filesystem;

fs::path paper(const char* name) {
  return fs::path(STP_ARENA_SOURCE_DIR) / "playbooks" / "paper" / name;
}

TEST(PlaybookCliTest, CheckPrintsOneLinePerPlay) {
  const PlaybookCommandResult r =
      check_playbook_files({paper("paper.playbook"), paper("naive_offense.play")});
  EXPECT_TRUE(r.ok) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_NE(r.out.find("paper.playbook [1]: Two Attackers, Corner Dribble 1 (4 roles) applicable: "
                       "offense ball_in_their_corner\n"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("naive_offense.play: Naive Offense (4 roles) applicable: offense\n"),
            std::string::npos);
}

TEST(PlaybookCliTest, CheckFailsWithTheErrorsOfEveryBadFile) {
  const testing::TempDir dir;
  const fs::path bad = dir.path() / "bad.play";
  std::ofstream(bad) << "PLAY x\nAPPLICABLE offense\nROLE 1\n  shot A\n  none\n";
  const PlaybookCommandResult r = check_playbook_files({paper("naive_offense.play"), bad});
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.err, "arena: error: " + bad.string() +
                       ":4:3: unknown tactic 'shot' (did you mean 'shoot'?)\n");
  EXPECT_FALSE(check_playbook_files({dir.path() / "missing.play"}).ok);
}

TEST(PlaybookCliTest, CheckRejectsARoleNoRoleDefinesAtItsLineAndColumnWithExitTwo) {
  const testing::TempDir dir;
  const fs::path bad = dir.path() / "dangling.play";
  std::ofstream(bad) << "PLAY x\nAPPLICABLE offense\nROLE 1\n  pass 7\n  none\n";
  const std::string message = bad.string() + ":4:8: 'pass' names role 7, but no ROLE 7 defines it";
  const PlaybookCommandResult r = check_playbook_files({bad});
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.err, "arena: error: " + message + "\n");
  const testing::Outcome o = testing::run_arena("playbook check " + testing::quoted(bad));
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.output.find(message), std::string::npos) << o.output;
}

TEST(PlaybookCliTest, ShowPrintsCanonicalTextThatParsesBack) {
  const PlaybookCommandResult r = show_playbook_file(paper("two_attackers_pass.play"));
  ASSERT_TRUE(r.ok) << r.err;
  const stp::plays::PlayParse again = stp::plays::parse_play(r.out, "shown");
  ASSERT_TRUE(again.play.has_value());
  EXPECT_EQ(*again.play, *stp::plays::load_play(paper("two_attackers_pass.play")).play);
  EXPECT_NE(r.out.find("  mark 0 shot\n"), std::string::npos);
}

TEST(PlaybookCliTest, APlbLineNamingAMissingPlayExitsTwoAtThatLineAndChecksTheRest) {
  const testing::TempDir dir;
  std::ofstream(dir.path() / "ok.ply") << "PLAY ok\nAPPLICABLE offense\nROLE 1\n  shoot\n  none\n";
  std::ofstream(dir.path() / "bad.ply")
      << "PLAY bad\nAPPLICABLE offense\nROLE 1\n  mark 2\n  none\n";
  const fs::path book = dir.path() / "book.plb";
  std::ofstream(book) << "# Offense\n1\tok\n1\tmissing\n# 1\tmissing_too\n1\tbad\n";
  const testing::Outcome o = testing::run_arena("playbook check " + testing::quoted(book));
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.output.find(book.string() + ":3:3: no play named 'missing'"), std::string::npos)
      << o.output;
  EXPECT_EQ(o.output.find("missing_too"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find((dir.path() / "bad.ply").string() +
                          ":4:8: 'mark' names opponent role 2, but no OROLE 2 defines it"),
            std::string::npos)
      << o.output;
}

TEST(PlaybookCliTest, ShowPrintsADialectPlayInCanonicalTextThatParsesBack) {
  const fs::path ply = fs::path(STP_ARENA_SOURCE_DIR) / "playbooks" / "cmdragons02" / "k_ours.ply";
  const PlaybookCommandResult r = show_playbook_file(ply);
  ASSERT_TRUE(r.ok) << r.err;
  const stp::plays::PlayParse again = stp::plays::parse_play(r.out, "shown");
  ASSERT_TRUE(again.play.has_value()) << r.out;
  EXPECT_EQ(*again.play, *stp::plays::load_play(ply).play);
  // The release's defaults are written out: FIXEDROLES' numbers, TIMEOUT 0, the angle.
  EXPECT_NE(r.out.find("TIMEOUT 0\nFIXEDROLES 1 2 3 4\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  position_for_start {S -300 700} 0\n"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace arena
