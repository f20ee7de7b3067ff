// Playbook coverage (arena/batch/playbook_coverage.h, `arena coverage`, `arena playbook check
// --coverage`): a playbook with a deliberate hole has exactly that hole found, a play that can
// never apply is named, position and possession predicates cover the cells and owners they
// should, impossible combinations are not states, and the commands write their files and gate
// with the right exit codes.
#include "arena/batch/playbook_coverage.h"

#include <algorithm>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "arena/batch/log_coverage.h"
#include "arena/io/json_reader.h"
#include "run_arena.h"
#include "stp/plays/playbook.h"

namespace arena {
namespace {

namespace fs = std::filesystem;
using arena::testing::Outcome;
using arena::testing::quoted;
using arena::testing::run_arena;

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

std::string play(const std::string& name, const std::string& applicable) {
  return "PLAY " + name + "\nAPPLICABLE " + applicable +
         "\nDONE aborted !offense\nROLE 1\n  position_for_start { 0 600 } 180\n  none\n";
}

// Open play by offense/defense, and a play for each restart but their penalty: the only hole.
fs::path holed_playbook(const fs::path& dir) {
  fs::create_directories(dir);
  std::string book;
  auto add = [&](const std::string& name, const std::string& applicable) {
    write(dir / (name + ".play"), play(name, applicable));
    book += "1 " + name + ".play\n";
  };
  add("attack", "offense");
  add("defend", "defense");
  for (const char* r :
       {"our_kickoff", "their_kickoff", "our_freekick", "their_freekick", "our_penalty"})
    add(std::string("r_") + r, r);
  add("impossible", "offense ball_x_gt 5000");
  add("their_side_ours", "offense our_ball ball_their_side");
  write(dir / "holed.playbook", book);
  return dir / "holed.playbook";
}

class PlaybookCoverageTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("coverage_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    path_ = holed_playbook(dir_);
    stp::plays::PlaybookParse p = stp::plays::load_playbook(path_);
    ASSERT_TRUE(p.playbook) << p.errors.front().what();
    result_ = playbook_coverage(*p.playbook);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::size_t play_index(const std::string& name) const {
    for (std::size_t j = 0; j < result_.plays.size(); ++j)
      if (result_.plays[j] == name) return j;
    ADD_FAILURE() << name;
    return 0;
  }

  fs::path dir_, path_;
  CoverageResult result_;
};

TEST_F(PlaybookCoverageTest, FindsExactlyTheDeliberateHole) {
  ASSERT_GT(result_.holes(), 0);
  std::int64_t their_penalty_states = 0;
  for (const CoverageSituation& s : result_.situations) {
    const auto holes = std::count(s.count.begin(), s.count.end(), 0);
    const auto possible =
        std::count_if(s.count.begin(), s.count.end(), [](int c) { return c >= 0; });
    if (s.referee == RefereeSituation::kTheirPenalty) {
      EXPECT_EQ(holes, possible) << "every state of their penalty is a hole";
      their_penalty_states += possible;
    } else {
      EXPECT_EQ(holes, 0) << to_string(s.referee) << " " << to_string(s.owner);
    }
  }
  EXPECT_EQ(result_.holes(), their_penalty_states);
}

TEST_F(PlaybookCoverageTest, NamesThePlayThatNeverApplies) {
  const std::vector<std::int64_t> per_play = result_.states_per_play();
  EXPECT_EQ(per_play[play_index("impossible")], 0);
  EXPECT_GT(per_play[play_index("attack")], 0);
  const Json j = to_json(result_);
  EXPECT_EQ(j["never_applicable"], Json::array({"impossible"}));
  EXPECT_EQ(j["holes"], result_.holes());
}

TEST_F(PlaybookCoverageTest, PositionAndPossessionCoverTheirCellsAndOwners) {
  const std::size_t j = play_index("their_side_ours");
  const std::size_t nx = result_.xs_m.size();
  for (const CoverageSituation& s : result_.situations) {
    if (s.referee != RefereeSituation::kRunning) continue;
    for (std::size_t cell = 0; cell < s.count.size(); ++cell) {
      if (s.count[cell] < 0) continue;
      const bool expected = s.owner == BallOwner::kOurs && result_.xs_m[cell % nx] > 0;
      EXPECT_EQ(s.applies[j][cell], expected)
          << to_string(s.owner) << " x=" << result_.xs_m[cell % nx];
    }
  }
}

TEST_F(PlaybookCoverageTest, TheGridIsAtMostATenthOfAMetreAndImpossibleStatesAreLeftOut) {
  ASSERT_GE(result_.xs_m.size(), 28u);  // 2.8 m at 0.1 m
  EXPECT_LE(result_.xs_m[1] - result_.xs_m[0], 0.1 + 1e-12);
  EXPECT_LE(result_.ys_m[1] - result_.ys_m[0], 0.1 + 1e-12);
  // Their robot holds a ball deep in our half while none of theirs is in our half: impossible.
  for (const CoverageSituation& s : result_.situations) {
    if (s.owner != BallOwner::kTheirs || s.opponents_our_half != 0) continue;
    EXPECT_EQ(s.count[0], -1) << to_string(s.referee);                       // x = -1.35
    EXPECT_GE(s.count[result_.xs_m.size() - 1], 0) << to_string(s.referee);  // x = +1.35
  }
}

TEST_F(PlaybookCoverageTest, CheckGatesOnTheHoleAndCoverageWritesItsFiles) {
  const Outcome check = run_arena("playbook check --coverage " + quoted(path_));
  EXPECT_EQ(check.exit_code, 1) << check.output;
  EXPECT_NE(check.output.find("their_penalty, ball loose"), std::string::npos) << check.output;
  const Outcome plain = run_arena("playbook check " + quoted(path_));
  EXPECT_EQ(plain.exit_code, 0) << plain.output;
  const Outcome shipped =
      run_arena("playbook check --coverage " +
                quoted(fs::path(STP_ARENA_SOURCE_DIR) / "playbooks/cmdragons/cmdragons.playbook"));
  EXPECT_EQ(shipped.exit_code, 0) << shipped.output;
  const Outcome cov = run_arena("coverage " + quoted(path_) + " --out " + quoted(dir_ / "out"));
  EXPECT_EQ(cov.exit_code, 0) << cov.output;
  EXPECT_NE(cov.output.find("plays that never apply: impossible"), std::string::npos);
  const Json j = Json::parse(std::ifstream(dir_ / "out" / "coverage.json"));
  EXPECT_EQ(j["format"], "stp-arena-coverage");
  EXPECT_EQ(j["holes"], result_.holes());
  EXPECT_TRUE(fs::file_size(dir_ / "out" / "coverage.html") > 1000);
  const Outcome bad = run_arena("coverage " + quoted(path_) + " --cell-m 0.2");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("--cell-m: must be in (0, 0.1]"), std::string::npos) << bad.output;
}

TEST_F(PlaybookCoverageTest, TheLogsGameStatesAreCountedPerSideAndABrokenLogIsNamed) {
  const fs::path match = dir_ / "match";
  const fs::path config = dir_ / "detections.json";
  write(config, "{\"perception\":\"detections\"}");
  const fs::path source(STP_ARENA_SOURCE_DIR);
  const Outcome played =
      run_arena("match --yellow " + quoted(source / "playbooks/teams/cmdragons.json") + " --blue " +
                quoted(source / "playbooks/teams/wall.json") + " --seed 2 --half-s 4 --config " +
                quoted(config) + " --out " + quoted(match));
  ASSERT_EQ(played.exit_code, 0) << played.output;
  stp::plays::PlaybookParse p =
      stp::plays::load_playbook(source / "playbooks/cmdragons/cmdragons.playbook");
  ASSERT_TRUE(p.playbook);
  const Result<LogCoverage> seen = log_coverage(*p.playbook, {match});
  ASSERT_TRUE(seen.ok()) << seen.error().what();
  const LogCoverage& c = seen.value();
  EXPECT_EQ(c.logs, 1);
  // Two sides per frame line, at most: frames in a break are left out.
  std::int64_t lines = -1;  // the header
  std::string text;
  for (std::ifstream in(match / "log.jsonl"); std::getline(in, text);) ++lines;
  // Two sides, two halves of 4 s at 30 frames a second: the breaks (before the match, at half
  // time, after it) are left out.
  EXPECT_LT(c.frames, 2 * lines);
  EXPECT_NEAR(static_cast<double>(c.frames), 2 * 2 * 4 * 30, 2 * 30);
  EXPECT_NEAR(c.seconds, 2 * 2 * 4.0, 2.0);
  EXPECT_EQ(c.holes, 0);  // the shipped playbook has a play for every state
  // The kickoffs of both halves: each side's kickoff play applied for part of the time.
  auto frames_of = [&](const std::string& play) {
    const auto at = std::find(c.plays.begin(), c.plays.end(), play);
    EXPECT_NE(at, c.plays.end()) << play;
    return c.frames_per_play[static_cast<std::size_t>(at - c.plays.begin())];
  };
  EXPECT_GT(frames_of("r_our_kickoff"), 0);
  EXPECT_GT(frames_of("r_their_kickoff"), 0);
  EXPECT_EQ(frames_of("r_our_penalty"), 0);
  std::ofstream(match / "log.jsonl", std::ios::app) << "{\"type\":\"frame\",\"tick\":\n";
  const Outcome broken =
      run_arena("coverage " + quoted(source / "playbooks/cmdragons/cmdragons.playbook") +
                " --logs " + quoted(match) + " --out " + quoted(dir_ / "o"));
  EXPECT_EQ(broken.exit_code, 2);
  EXPECT_NE(broken.output.find("log.jsonl:" + std::to_string(lines + 2)), std::string::npos)
      << broken.output;
}

}  // namespace
}  // namespace arena
