// Tests for playbook files (stp/plays/playbook.cpp): plays by file and by name, weights, and
// errors that name the playbook's line and column.
#include "stp/plays/playbook.h"

#include <gtest/gtest.h>

#include <fstream>

namespace stp::plays {
namespace {

namespace fs = std::filesystem;

class PlaybookTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() /
        ("stp-playbook-test-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    write("a.play", "PLAY Alpha\nAPPLICABLE offense\nROLE 1\n shoot A\n none\n");
    write("b.play", "PLAY Beta Two\nAPPLICABLE defense\nROLE 1\n goalie\n none\n");
  }
  void TearDown() override { fs::remove_all(dir_); }
  void write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
  }
  std::string first_error(const std::string& text) {
    write("t.playbook", text);
    const PlaybookParse p = load_playbook(dir_ / "t.playbook");
    EXPECT_FALSE(p.playbook.has_value());
    if (p.errors.empty()) return "no error";
    std::string what = p.errors.front().what();
    return what.substr(what.find("t.playbook") == std::string::npos ? 0 : what.find("t.playbook"));
  }
  fs::path dir_;
};

TEST_F(PlaybookTest, ThePapersPlaybookHasItsThreePlays) {
  const PlaybookParse p =
      load_playbook(fs::path(STP_ARENA_SOURCE_DIR) / "playbooks" / "paper" / "paper.playbook");
  for (const ParseError& e : p.errors) ADD_FAILURE() << e.what();
  ASSERT_TRUE(p.playbook.has_value());
  ASSERT_EQ(p.playbook->entries.size(), 3u);
  EXPECT_EQ(p.playbook->name, "paper");
  EXPECT_EQ(p.playbook->entries[0].play.name, "Naive Offense");
  EXPECT_EQ(p.playbook->entries[1].play.name, "Two Attackers, Corner Dribble 1");
  EXPECT_EQ(p.playbook->entries[2].play.name, "Two Attackers, Pass");
}

TEST_F(PlaybookTest, PlaysByFileAndByNameWithTheirWeights) {
  write("t.playbook", "# mine\n2.5 a.play  # by file\n\n0.5   Beta Two\n");
  const PlaybookParse p = load_playbook(dir_ / "t.playbook");
  ASSERT_TRUE(p.playbook.has_value()) << p.errors.at(0).what();
  ASSERT_EQ(p.playbook->entries.size(), 2u);
  EXPECT_EQ(p.playbook->entries[0].weight, 2.5);
  EXPECT_EQ(p.playbook->entries[0].play.name, "Alpha");
  EXPECT_EQ(p.playbook->entries[1].weight, 0.5);
  EXPECT_EQ(p.playbook->entries[1].play.name, "Beta Two");
}

TEST_F(PlaybookTest, APlayByNameIsFoundWhenThePlaybookIsNamedWithoutAFolder) {
  write("byname.playbook", "1 Beta Two\n");
  const fs::path before = fs::current_path();
  fs::current_path(dir_);
  const PlaybookParse p = load_playbook("byname.playbook");
  fs::current_path(before);
  ASSERT_TRUE(p.playbook.has_value()) << p.errors.at(0).what();
  EXPECT_EQ(p.playbook->entries.at(0).play.name, "Beta Two");
}

TEST_F(PlaybookTest, AFolderOrADeviceIsNotReadAsAPlaybookOrAPlay) {
  fs::create_directories(dir_ / "sub.playbook");
  const PlaybookParse folder = load_playbook(dir_ / "sub.playbook");
  ASSERT_FALSE(folder.errors.empty());
  EXPECT_EQ(folder.errors[0].message, "cannot read the file: is a directory");
  fs::create_symlink("/dev/zero", dir_ / "zero.play");
  const PlayParse zero = load_play(dir_ / "zero.play");
  ASSERT_FALSE(zero.errors.empty());
  EXPECT_EQ(zero.errors[0].message,
            "cannot read the file: is not a regular file (a device, a pipe or a socket)");
  EXPECT_EQ(first_error("1 zero.play\n"), "t.playbook:1:3: cannot read play file 'zero.play'");
}

TEST_F(PlaybookTest, ErrorsNameLineAndColumn) {
  EXPECT_EQ(first_error("1 a.play\n  0 b.play\n"),
            "t.playbook:2:3: expected a positive weight, found '0'");
  EXPECT_EQ(first_error("x a.play\n"), "t.playbook:1:1: expected a positive weight, found 'x'");
  EXPECT_EQ(first_error("1\n"),
            "t.playbook:1:2: expected a play file or play name after the weight");
  EXPECT_EQ(first_error("1 missing.play\n"),
            "t.playbook:1:3: cannot read play file 'missing.play'");
  EXPECT_EQ(first_error("1 a.play\n1 Alpha\n"), "t.playbook:2:3: play 'Alpha' listed twice");
  EXPECT_EQ(first_error("# nothing\n"), "t.playbook:1:1: the playbook lists no play");
  const std::string unknown = first_error("1 Gamma\n");
  EXPECT_EQ(unknown.substr(0, 40), "t.playbook:1:3: no play named 'Gamma' in");
}

// Found by scripts/fuzz (playbook target): a name longer than the file system allows made the
// look-up for a CMDragons'02 play file throw std::filesystem_error out of the loader.
TEST_F(PlaybookTest, ANameTheFileSystemRefusesIsAnErrorNotAThrow) {
  const std::string name(5000, 'a');
  const std::string error = first_error("1 " + name + "\n");
  EXPECT_EQ(error.substr(0, 30), "t.playbook:1:3: no play named ") << error.substr(0, 80);
}

TEST_F(PlaybookTest, AnErrorInAPlayFileNamesThatFile) {
  write("bad.play", "PLAY Bad\nAPPLICABLE offens\nROLE 1\n shoot A\n none\n");
  write("t.playbook", "1 bad.play\n");
  const PlaybookParse p = load_playbook(dir_ / "t.playbook");
  ASSERT_FALSE(p.errors.empty());
  const std::string what = p.errors[0].what();
  EXPECT_NE(what.find("bad.play:2:12: unknown predicate 'offens'"), std::string::npos) << what;
}

TEST(PlaybookWatchTest, EveryPredicateCallOfThePlaysIsRegisteredWhenThePlaybookLoads) {
  const PlayParse a = parse_play(
      "PLAY A\nAPPLICABLE offense ball_x_gt 500\nDONE aborted ball_x_lt -200\nROLE 1\n shoot A\n"
      " none\n",
      "a.play");
  const PlayParse b =
      parse_play("PLAY B\nAPPLICABLE !{nopponents_our_side 2}\nROLE 1\n stop\n none\n", "b.play");
  ASSERT_TRUE(a.play && b.play);
  const Playbook book{"book", {{1.0, *a.play, "a.play"}, {1.0, *b.play, "b.play"}}};
  world::Predicates predicates;
  watch_predicates(book, predicates);
  std::vector<std::string> names;
  for (const world::PredicateValue& v : predicates.values()) names.push_back(v.name);
  ASSERT_EQ(names.size(), 16u + 3u);
  EXPECT_EQ(names[16], "nopponents_our_side 2");
  EXPECT_EQ(names[17], "ball_x_gt 0.5");
  EXPECT_EQ(names[18], "ball_x_lt -0.2");
}

}  // namespace
}  // namespace stp::plays
