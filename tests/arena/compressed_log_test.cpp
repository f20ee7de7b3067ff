// `--log-compress zstd` end to end (arena/log/log_compression.h): a match written with its log
// compressed has the log digest of the plain one, the SHA-256 of the plain bytes that its
// compressed file holds; every reader of logs (`render`, `view`, `export-ssl`, `coverage
// --logs`) gives from the compressed log what it gives from the plain one; a corrupt or
// truncated compressed log makes each of them exit 2 naming the file (a truncated one says so);
// a tournament with
// `--logs all` keeps compressed logs, links their replay pages and verifies.
#include <gtest/gtest.h>

#include <string>

#include "arena/io/json_reader.h"
#include "arena/io/sha256.h"
#include "arena/log/log_input.h"
#include "run_arena.h"
#include "temp_dir.h"

namespace arena {
namespace {

using testing::contains;
using testing::Outcome;
using testing::quoted;
using testing::run_arena;
using testing::TempDir;

std::string plain_bytes(const std::filesystem::path& log) {
  LogInput in(log);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class CompressedLogTest : public ::testing::Test {
 protected:
  // The same short detections match (both halves, the break, two kickoffs), played twice.
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    dir_->write("m.json", R"({"perception": "detections", "referee": {"half_time_break_s": 0.5}})");
    const std::string match = std::string("match --yellow ") + STP_ARENA_SOURCE_DIR +
                              "/playbooks/teams/cmdragons.json --blue " + STP_ARENA_SOURCE_DIR +
                              "/playbooks/teams/wall.json --config " +
                              quoted(dir_->path() / "m.json") + " --half-s 2 --out ";
    const Outcome plain = run_arena(match + quoted(dir_->path() / "plain"));
    ASSERT_EQ(plain.exit_code, 0) << plain.output;
    const Outcome zst = run_arena(match + quoted(dir_->path() / "zst") + " --log-compress zstd");
    ASSERT_EQ(zst.exit_code, 0) << zst.output;
    EXPECT_PRED2(contains, zst.output, "(log.jsonl.zst; summary.json");
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static std::filesystem::path plain() { return dir_->path() / "plain" / "log.jsonl"; }
  static std::filesystem::path zst() { return dir_->path() / "zst" / "log.jsonl.zst"; }
  // A copy of the compressed log, cut short or with a byte changed.
  static std::filesystem::path damaged(const TempDir& dir, bool truncate) {
    std::string bytes = testing::read_file(zst());
    if (truncate) {
      bytes.resize(bytes.size() * 2 / 3);
    } else {
      bytes[bytes.size() * 2 / 3] = static_cast<char>(bytes[bytes.size() * 2 / 3] ^ 0x21);
    }
    return dir.write(truncate ? "cut.jsonl.zst" : "bad.jsonl.zst", bytes);
  }

  static TempDir* dir_;
};

TempDir* CompressedLogTest::dir_ = nullptr;

TEST_F(CompressedLogTest, TheDigestIsThatOfThePlainBytes) {
  const Json a = parse_json_file(dir_->path() / "plain" / "summary.json");
  const Json b = parse_json_file(dir_->path() / "zst" / "summary.json");
  EXPECT_EQ(a.at("log"), "log.jsonl");
  EXPECT_EQ(b.at("log"), "log.jsonl.zst");
  EXPECT_EQ(a.at("log_digest"), b.at("log_digest"));
  EXPECT_FALSE(std::filesystem::exists(dir_->path() / "zst" / "log.jsonl"));
  const std::string bytes = testing::read_file(plain());
  EXPECT_EQ(plain_bytes(zst()), bytes);
  EXPECT_EQ(sha256_hex(bytes), b.at("log_digest"));
  EXPECT_LT(std::filesystem::file_size(zst()) * 4, bytes.size());
  EXPECT_TRUE(std::filesystem::exists(dir_->path() / "zst" / "view.html"));
}

TEST_F(CompressedLogTest, EveryReaderGivesTheSameFromBothForms) {
  const TempDir out;
  const Outcome render_plain = run_arena("render " + quoted(plain()) + " --frame 40");
  const Outcome render_zst = run_arena("render " + quoted(zst()) + " --frame 40");
  ASSERT_EQ(render_zst.exit_code, 0) << render_zst.output;
  EXPECT_EQ(render_zst.output, render_plain.output);

  ASSERT_EQ(
      run_arena("view " + quoted(plain()) + " --out " + quoted(out.path() / "a.html")).exit_code,
      0);
  const Outcome view =
      run_arena("view " + quoted(zst()) + " --out " + quoted(out.path() / "b.html"));
  ASSERT_EQ(view.exit_code, 0) << view.output;
  EXPECT_EQ(testing::read_file(out.path() / "b.html"), testing::read_file(out.path() / "a.html"));

  ASSERT_EQ(run_arena("export-ssl " + quoted(plain()) + " --out " + quoted(out.path() / "a.log"))
                .exit_code,
            0);
  const Outcome ssl =
      run_arena("export-ssl " + quoted(zst()) + " --out " + quoted(out.path() / "b.log"));
  ASSERT_EQ(ssl.exit_code, 0) << ssl.output;
  EXPECT_EQ(testing::read_file(out.path() / "b.log"), testing::read_file(out.path() / "a.log"));

  const std::filesystem::path playbook =
      std::string(STP_ARENA_SOURCE_DIR) + "/playbooks/cmdragons/cmdragons.playbook";
  for (const char* form : {"plain", "zst"}) {
    const Outcome coverage =
        run_arena("coverage " + quoted(playbook) + " --logs " + quoted(dir_->path() / form) +
                  " --out " + quoted(out.path() / form));
    ASSERT_EQ(coverage.exit_code, 0) << coverage.output;
  }
  Json a = parse_json_file(out.path() / "plain" / "coverage.json").at("logs");
  Json b = parse_json_file(out.path() / "zst" / "coverage.json").at("logs");
  EXPECT_EQ(a, b);
}

TEST_F(CompressedLogTest, ADamagedCompressedLogIsAnErrorNamingTheFileForEveryReader) {
  const TempDir dir;
  const std::filesystem::path playbook =
      std::string(STP_ARENA_SOURCE_DIR) + "/playbooks/cmdragons/cmdragons.playbook";
  for (const bool truncate : {true, false}) {
    const std::filesystem::path log = damaged(dir, truncate);
    // A changed byte may first make a line unreadable ("LOG:330: ..."), before the frame's
    // checksum, at its end, says the log is corrupt: either way the error names the file.
    const std::string why =
        log.string() + (truncate ? ": the compressed log is truncated (its zstd frame" : ":");
    for (const std::string& command :
         {"render " + quoted(log) + " --frame 1000000",
          "view " + quoted(log) + " --out " + quoted(dir.path() / "v.html"),
          "export-ssl " + quoted(log) + " --out " + quoted(dir.path() / "x.log"),
          "coverage " + quoted(playbook) + " --logs " + quoted(log) + " --out " +
              quoted(dir.path() / "c")}) {
      const Outcome o = run_arena(command);
      EXPECT_EQ(o.exit_code, 2) << command << "\n" << o.output;
      EXPECT_PRED2(contains, o.output, "arena: error: " + why) << command;
    }
  }
}

TEST(CompressedLogTournamentTest, LogsAllKeepsCompressedLogsWithPagesAndVerifies) {
  const TempDir dir;
  const std::string teams = std::string(STP_ARENA_SOURCE_DIR) + "/playbooks/teams/";
  const auto spec =
      dir.write("s.json", R"({"name": "s", "teams": [")" + teams + R"(paper.json", ")" + teams +
                              R"(wall.json"], "pairings": "round_robin",
      "seeds": [3], "match": {"half_s": 1, "perception": "detections"}})");
  const auto out = dir.path() / "t";
  const Outcome run =
      run_arena("tournament " + quoted(spec) + " --jobs 1 --logs all --out " + quoted(out));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto log = out / "logs" / "0-paper-vs-wall-seed3.jsonl.zst";
  ASSERT_TRUE(std::filesystem::exists(log));
  EXPECT_TRUE(is_zstd_file(log));
  EXPECT_FALSE(std::filesystem::exists(out / "logs" / "0-paper-vs-wall-seed3.jsonl"));
  EXPECT_TRUE(std::filesystem::exists(out / "logs" / "0-paper-vs-wall-seed3.html"));
  EXPECT_PRED2(contains, testing::read_file(out / "report.html"),
               "<a href=\"logs/0-paper-vs-wall-seed3.html\">view</a>");
  const Outcome verify = run_arena("verify " + quoted(out) + " --sample 2");
  EXPECT_EQ(verify.exit_code, 0) << verify.output;
  const Outcome plain =
      run_arena("tournament " + quoted(spec) + " --jobs 1 --logs all --log-compress none --out " +
                quoted(dir.path() / "p"));
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  EXPECT_EQ(plain_bytes(log),
            testing::read_file(dir.path() / "p" / "logs" / "0-paper-vs-wall-seed3.jsonl"));
  const Outcome bad = run_arena("tournament " + quoted(spec) + " --logs all --log-compress lz4 " +
                                "--out " + quoted(dir.path() / "b"));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_PRED2(contains, bad.output, "--log-compress: expected none or zstd, got 'lz4'");
}

}  // namespace
}  // namespace arena
