// Tests for tournaments (arena/batch/tournament_spec.cpp, tournament.cpp, tournament_cli.cpp; issue
// 6 sections 1 and 2): the spec is read strictly, the match list and its shards are fixed by the
// spec alone, and the determinism contract: the same spec gives byte-identical journals (but for
// the "wall" key) with one worker or two, sharded in three and merged, and after a SIGKILL and
// --resume; `arena verify` re-plays lines and catches a wrong digest.
#include "arena/batch/tournament.h"

#include <gtest/gtest.h>

#include <cctype>
#include <fstream>
#include <set>
#include <sstream>

#include "arena/batch/journal.h"
#include "arena/cli/tournament_cli.h"
#include "run_arena.h"
#include "temp_dir.h"

namespace arena {
namespace {

const std::string kTeams = std::string(STP_ARENA_SOURCE_DIR) + "/playbooks/teams/";

// Two teams, two seeds: four matches of two 2-second halves with full pixel perception.
std::string small_spec(const std::string& seeds = "[3, 4]") {
  return R"({"name": "small", "teams": [")" + kTeams + R"(paper.json", ")" + kTeams +
         R"(wall.json"], "pairings": "round_robin", "seeds": )" + seeds +
         R"(, "match": {"half_s": 2, "referee": {"half_time_break_s": 0.5}}})";
}

std::string error_of(const std::string& text) {
  const Result<TournamentSpec> s = parse_tournament_spec(text, "t.json", ".");
  return s.ok() ? "" : s.error().what();
}

// The journal's lines without their wall-clock figures.
std::vector<std::string> journal_lines(const std::filesystem::path& dir) {
  std::ifstream in(journal_path(dir));
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) {
    Json j = Json::parse(line);
    j.erase("wall");
    lines.push_back(j.dump());
  }
  return lines;
}

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int count_of(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(TournamentSpecTest, ListsEveryPairingSeedAndColourInAFixedOrder) {
  const Result<TournamentSpec> s =
      parse_tournament_spec(small_spec("{\"from\": 5, \"to\": 7}"), "t.json", ".");
  ASSERT_TRUE(s.ok()) << s.error().what();
  const std::vector<MatchJob> jobs = match_jobs(s.value());
  ASSERT_EQ(jobs.size(), 6u);  // one pairing x 3 seeds x 2 colour assignments
  EXPECT_EQ(jobs[0].key, "paper|wall|seed=5");
  EXPECT_EQ(jobs[1].key, "wall|paper|seed=5");
  EXPECT_EQ(jobs[5].key, "wall|paper|seed=7");
  for (std::size_t i = 0; i < jobs.size(); ++i)
    EXPECT_EQ(jobs[i].index, static_cast<std::int64_t>(i));
  EXPECT_DOUBLE_EQ(s.value().match.world.referee.half_duration_s, 2.0);
  // Shards partition the list.
  std::set<std::int64_t> seen;
  for (int k = 1; k <= 4; ++k)
    for (const MatchJob& j : shard_jobs(jobs, {k, 4})) EXPECT_TRUE(seen.insert(j.index).second);
  EXPECT_EQ(seen.size(), jobs.size());
}

TEST(TournamentSpecTest, TheDigestFollowsWhatIsPlayedNotHowItIsWritten) {
  const auto a = parse_tournament_spec(small_spec(), "t.json", ".");
  const auto b = parse_tournament_spec(small_spec("[3,4]"), "other.json", ".");
  const auto c = parse_tournament_spec(small_spec("[3, 5]"), "t.json", ".");
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  EXPECT_EQ(a.value().digest, b.value().digest);
  EXPECT_NE(a.value().digest, c.value().digest);
}

TEST(TournamentSpecTest, BadSpecsNameTheKey) {
  EXPECT_EQ(error_of(R"({"teams": []})"),
            "t.json: key 'teams': expected a list of at least two team config paths, got array");
  const std::string two =
      R"("teams": [")" + kTeams + R"(paper.json", ")" + kTeams + R"(wall.json"])";
  EXPECT_NE(error_of("{" + two + R"(, "pairings": [["paper", "wal"]], "seeds": [1]})")
                .find("t.json: key 'pairings[0][1]': expected the name of a team (paper, wall), "
                      "got string"),
            std::string::npos);
  EXPECT_EQ(error_of("{" + two + R"(, "pairings": "round_robin", "seeds": [1, 1]})"),
            "t.json: key 'seeds[1]': seed 1 is listed twice (also seeds[0])");
  EXPECT_EQ(
      error_of("{" + two + R"(, "pairings": "round_robin", "seeds": [1], "match": {"half_s": 0}})"),
      "t.json: key 'match.half_s': must be in [1/240 s (one tick), 86400], got 0");
  EXPECT_NE(error_of("{" + two + R"(, "pairings": "round_robin", "seeds": [1], "mach": {}})")
                .find("t.json: key 'mach': unknown key"),
            std::string::npos);
  EXPECT_NE(
      error_of(R"({"teams": ["nope.json", "wall.json"], "pairings": "round_robin", "seeds": [1]})")
          .find("t.json: key 'teams[0]': "),
      std::string::npos);
  EXPECT_FALSE(parse_shard("0/3").ok());
  EXPECT_FALSE(parse_shard("4/3").ok());
  EXPECT_FALSE(parse_shard("1-3").ok());
  EXPECT_EQ(parse_shard("2/3").value(), (Shard{2, 3}));
}

TEST(TournamentSpecTest, ADuplicateAmongManySeedsIsFoundInNLogNAndNamesBothPlaces) {
  const std::string two =
      R"("teams": [")" + kTeams + R"(paper.json", ")" + kTeams + R"(wall.json"])";
  std::string seeds = "[";
  for (int i = 0; i < 200'000; ++i) seeds += std::to_string(i) + ",";
  seeds += "17]";
  // Quadratic, this took 5.9 s; the test's time says if it comes back.
  EXPECT_EQ(error_of("{" + two + R"(, "pairings": "round_robin", "seeds": )" + seeds + "}"),
            "t.json: key 'seeds[200000]': seed 17 is listed twice (also seeds[17])");
}

TEST(TournamentSpecTest, TheBuiltInDefaultIsTheShippedTeamAgainstTheThreeOpponentStyles) {
  const Result<TournamentSpec> s = default_tournament(STP_ARENA_SOURCE_DIR);
  ASSERT_TRUE(s.ok()) << s.error().what();
  ASSERT_EQ(s.value().teams.size(), 4u);
  EXPECT_EQ(s.value().teams[0].name, "cmdragons");
  EXPECT_EQ(match_jobs(s.value()).size(), 24u);  // 3 pairings x 4 seeds x 2 colours
}

class TournamentRunTest : public ::testing::Test {
 protected:
  static TournamentSpec spec() {
    return parse_tournament_spec(small_spec(), "small.json", ".").value();
  }
  static std::filesystem::path run(const testing::TempDir& dir, const std::string& name, int jobs,
                                   std::optional<Shard> shard = std::nullopt) {
    TournamentOptions o;
    o.out_dir = dir.path() / name;
    o.jobs = jobs;
    o.shard = shard;
    const Result<TournamentResult> r = run_tournament(spec(), o);
    EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().what());
    return o.out_dir;
  }
};

TEST_F(TournamentRunTest, JournalsAreTheSameWithOneOrTwoWorkersAndShardedThenMerged) {
  testing::TempDir dir;
  const auto one = journal_lines(run(dir, "one", 1));
  ASSERT_EQ(one.size(), 5u);  // header and four matches
  EXPECT_EQ(journal_lines(run(dir, "two", 2)), one);

  std::vector<std::filesystem::path> shards;
  for (int k = 1; k <= 3; ++k) {
    std::string name = "s";
    name += std::to_string(k);
    shards.push_back(journal_path(run(dir, name, 1, Shard{k, 3})));
  }
  const Result<Journal> merged = merge_journals(shards, dir.path() / "merged.jsonl");
  ASSERT_TRUE(merged.ok()) << merged.error().what();
  std::vector<std::string> merged_lines;
  {
    std::ifstream in(dir.path() / "merged.jsonl");
    std::string line;
    while (std::getline(in, line)) {
      Json j = Json::parse(line);
      j.erase("wall");
      merged_lines.push_back(j.dump());
    }
  }
  EXPECT_EQ(merged_lines, one);

  // Every line is a finished match with its score, and the standings count them.
  const Standings st = journal_standings({}, "x");
  EXPECT_TRUE(st.teams.empty());
  const Json standings = parse_json_file(dir.path() / "one" / "standings.json");
  int played = 0;
  for (const Json& t : standings.at("teams")) played += t.at("played").get<int>();
  EXPECT_EQ(played, 8);  // four matches, two teams each
}

TEST_F(TournamentRunTest, AnExistingJournalNeedsResumeAndResumeSkipsWhatIsDone) {
  testing::TempDir dir;
  const std::filesystem::path out = run(dir, "t", 2);
  TournamentOptions again;
  again.out_dir = out;
  const Result<TournamentResult> refused = run_tournament(spec(), again);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(std::string(refused.error().what()).find("already exists: pass --resume"),
            std::string::npos);
  again.resume = true;
  const Result<TournamentResult> resumed = run_tournament(spec(), again);
  ASSERT_TRUE(resumed.ok()) << resumed.error().what();
  EXPECT_EQ(resumed.value().played, 0);
  EXPECT_EQ(resumed.value().skipped, 4);
}

TEST(TournamentResumeTest, AnEditedSeedInTheJournalIsRefusedOnResume) {
  testing::TempDir dir;
  const std::filesystem::path spec =
      dir.write("s.json", R"({"name": "s", "teams": [")" + kTeams + R"(paper.json", ")" + kTeams +
                              R"(wall.json"], "pairings": "round_robin", "seeds": [3],
                    "match": {"half_s": 1, "perception": "detections"}})");
  const std::filesystem::path out = dir.path() / "t";
  const std::string run =
      "tournament " + testing::quoted(spec) + " --jobs 1 --out " + testing::quoted(out);
  ASSERT_EQ(testing::run_arena(run).exit_code, 0);
  std::string text = read_text(journal_path(out));
  const std::size_t at = text.find("\"seed\":3");
  ASSERT_NE(at, std::string::npos) << text;
  text[at + 7] = '7';
  std::ofstream(journal_path(out), std::ios::binary | std::ios::trunc) << text;
  const auto resumed = testing::run_arena(run + " --resume");
  EXPECT_EQ(resumed.exit_code, 2) << resumed.output;
  EXPECT_NE(resumed.output.find(":2: key 'seed' is not that of match 0 of the spec"),
            std::string::npos)
      << resumed.output;
}

// The contract under a real kill: the CLI is killed with SIGKILL mid-tournament, resumed, and its
// journal equals that of an uninterrupted run.
TEST(TournamentKillTest, KilledAtAnyMomentAndResumedGivesTheUninterruptedJournal) {
  testing::TempDir dir;
  const std::filesystem::path spec = dir.write("small.json", small_spec());
  const std::string base = "tournament " + testing::quoted(spec) + " --jobs 2 --out ";
  const auto whole = testing::run_arena(base + testing::quoted(dir.path() / "whole"));
  ASSERT_EQ(whole.exit_code, 0) << whole.output;
  const auto reference = journal_lines(dir.path() / "whole");
  for (const char* delay : {"0.3", "1.2", "2.5"}) {
    const std::filesystem::path out = dir.path() / (std::string("killed") + delay);
    const std::string killed = "timeout -s KILL " + std::string(delay) + " '" + STP_ARENA_BINARY +
                               "' " + base + testing::quoted(out) + " >/dev/null 2>&1";
    EXPECT_NE(std::system(killed.c_str()), -1);
    const auto resumed = testing::run_arena(base + testing::quoted(out) + " --resume");
    ASSERT_EQ(resumed.exit_code, 0) << delay << ": " << resumed.output;
    EXPECT_EQ(journal_lines(out), reference) << "killed after " << delay << " s";
  }
}

TEST(TournamentVerifyTest, VerifyReplaysLinesAndCatchesAWrongDigest) {
  testing::TempDir dir;
  const std::filesystem::path spec = dir.write("small.json", small_spec("[3]"));
  const std::filesystem::path out = dir.path() / "t";
  const std::filesystem::path junit = dir.path() / "t.xml";
  const auto played =
      testing::run_arena("tournament " + testing::quoted(spec) + " --jobs 1 --out " +
                         testing::quoted(out) + " --junit " + testing::quoted(junit));
  ASSERT_EQ(played.exit_code, 0) << played.output;
  // The JUnit summary has a passed case per match, named by its key, with its score.
  const std::string xml = read_text(junit);
  EXPECT_EQ(count_of(xml, "<testcase "), 2) << xml;
  EXPECT_EQ(count_of(xml, "<failure"), 0) << xml;
  for (const std::string& line : journal_lines(out)) {
    const Json e = Json::parse(line);
    if (e.contains("key")) {
      EXPECT_NE(xml.find("name=\"" + e.at("key").get<std::string>() + "\""), std::string::npos)
          << xml;
    }
  }

  // The printed replay command plays the journal's first match again, with the same log.
  const std::size_t at_replay = played.output.find("replay    arena match ");
  ASSERT_NE(at_replay, std::string::npos) << played.output;
  const std::size_t args = at_replay + std::string("replay    arena ").size();
  const std::string replay = played.output.substr(args, played.output.find('\n', args) - args);
  ASSERT_EQ(
      testing::run_arena(replay + " --out " + testing::quoted(dir.path() / "replay")).exit_code, 0);
  const Json first = Json::parse(journal_lines(out).at(1));
  EXPECT_EQ(parse_json_file(dir.path() / "replay" / "summary.json").at("log_digest"),
            first.at("log_digest"));
  const auto ok = testing::run_arena("verify " + testing::quoted(out) + " --sample 2");
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  EXPECT_NE(ok.output.find("verified  2 of 2 matches, 0 mismatches"), std::string::npos)
      << ok.output;

  // Change one digest in the journal: verify must notice.
  std::string text = read_text(journal_path(out));
  const std::size_t at = text.find("\"log_digest\":\"") + 14;
  text[at] = text[at] == '0' ? '1' : '0';
  // And the score of the last line, whose digest stays right: the whole line is checked.
  const std::size_t score = text.rfind("\"score\":{\"blue\":") + 16;
  ASSERT_TRUE(std::isdigit(static_cast<unsigned char>(text[score]))) << text.substr(score - 16, 40);
  text[score] = text[score] == '7' ? '8' : '7';
  std::ofstream(journal_path(out), std::ios::binary | std::ios::trunc) << text;
  const std::filesystem::path verify_junit = dir.path() / "v.xml";
  const auto bad = testing::run_arena("verify " + testing::quoted(out) + " --sample 2 --junit " +
                                      testing::quoted(verify_junit));
  EXPECT_EQ(bad.exit_code, 1) << bad.output;
  EXPECT_NE(bad.output.find("MISMATCH"), std::string::npos) << bad.output;
  // One case per re-played match; each tampered one fails and names the key that differs.
  const std::string verified = read_text(verify_junit);
  EXPECT_EQ(count_of(verified, "<testcase "), 2) << verified;
  EXPECT_EQ(count_of(verified, "<failure message=\"key &apos;log_digest&apos; differs"), 1)
      << verified;
  EXPECT_EQ(count_of(verified, "<failure message=\"key &apos;score&apos; differs"), 1) << verified;
  EXPECT_EQ(count_of(bad.output, "MISMATCH"), 2) << bad.output;
}

// With --logs all every kept log gets its replay page beside it, and the report's matches table
// links each page; without kept logs the table has no "watch" column.
TEST(TournamentViewTest, KeptLogsGetReplayPagesThatTheReportLinks) {
  testing::TempDir dir;
  const std::filesystem::path spec = dir.write("small.json", small_spec("[3]"));
  const auto out = dir.path() / "t";
  const auto run = testing::run_arena("tournament " + testing::quoted(spec) +
                                      " --jobs 2 --logs all --out " + testing::quoted(out));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::string report = read_text(out / "report.html");
  int pages = 0;
  for (const auto& entry : std::filesystem::directory_iterator(out / "logs")) {
    // --logs all compresses by default: 3-a-vs-b-seed3.jsonl.zst, its page 3-a-vs-b-seed3.html.
    if (entry.path().extension() != ".zst") continue;
    const std::filesystem::path page =
        std::filesystem::path(entry.path()).replace_extension().replace_extension(".html");
    EXPECT_TRUE(std::filesystem::exists(page)) << page;
    EXPECT_NE(report.find("<a href=\"logs/" + page.filename().string() + "\">view</a>"),
              std::string::npos)
        << page.filename();
    ++pages;
  }
  EXPECT_EQ(pages, 2);
  EXPECT_EQ(count_of(report, ">watch</th>"), 1);
  const auto bare = dir.path() / "bare";
  ASSERT_EQ(testing::run_arena("tournament " + testing::quoted(spec) + " --jobs 2 --out " +
                               testing::quoted(bare))
                .exit_code,
            0);
  EXPECT_EQ(count_of(read_text(bare / "report.html"), ">watch</th>"), 0);
}

TEST(TournamentMergeTest, MergeRefusesShardsOfDifferentSpecs) {
  testing::TempDir dir;
  const std::filesystem::path a = dir.write("a.json", small_spec("[3]"));
  const std::filesystem::path b = dir.write("b.json", small_spec("[4]"));
  for (const auto& [spec, name] : {std::pair{a, "a"}, std::pair{b, "b"}}) {
    ASSERT_EQ(testing::run_arena("tournament " + testing::quoted(spec) + " --shard 1/2 --out " +
                                 testing::quoted(dir.path() / name))
                  .exit_code,
              0);
  }
  const auto merged = testing::run_arena("merge " + testing::quoted(dir.path() / "a") + " " +
                                         testing::quoted(dir.path() / "b") + " --out " +
                                         testing::quoted(dir.path() / "m"));
  EXPECT_EQ(merged.exit_code, 2) << merged.output;
  EXPECT_FALSE(std::filesystem::exists(journal_path(dir.path() / "m")));
}

}  // namespace
}  // namespace arena
