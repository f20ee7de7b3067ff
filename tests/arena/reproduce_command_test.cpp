// `arena reproduce` end to end on 2 seeds with short settings (the detections path, 5 s halves):
// every paper scenario is run and judged, Table 11 sits beside the paper's, the Tables 9/10
// experiment reports both opponents, the page is written; and bad flags exit with code 2.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "arena/io/json_reader.h"
#include "run_arena.h"
#include "temp_dir.h"

namespace arena {
namespace {

using arena::testing::contains;
using arena::testing::quoted;
using arena::testing::run_arena;

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ReproduceCommandTest, JudgesEveryClaimAndWritesTheReport) {
  const testing::TempDir dir;
  const auto out = dir.path() / "r";
  const auto run = run_arena("reproduce --seeds 1-2 --out " + quoted(out) +
                             " --perception detections --match-half-s 5 --t910-seeds 1"
                             " --t910-half-s 5 --jobs 2");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_PRED2(contains, run.output, "report: ");
  const Json report = parse_json_file(out / "reproduce.json");
  ASSERT_EQ(report.at("figures").size(), 4u);
  for (const Json& f : report.at("figures")) {
    EXPECT_EQ(f.at("seeds"), 2);
    EXPECT_EQ(f.at("runs").size(), 2u);
    const std::string verdict = f.at("verdict");
    EXPECT_TRUE(verdict == "reproduced" || verdict == "partly" || verdict == "not") << verdict;
    EXPECT_TRUE(f.at("wilson_95").is_array());
    EXPECT_PRED2(contains, f.at("verdict_rule").get<std::string>(), "of the seeds");
    EXPECT_TRUE(std::filesystem::exists(out / "figures" / f.at("claim").get<std::string>() /
                                        "seed-1" / "summary.json"));
  }
  const Json& t11 = report.at("table_11").at("result");
  EXPECT_EQ(t11.at("paper_rows"), 18);
  EXPECT_GE(t11.at("rows").size(), 18u);
  EXPECT_EQ(t11.at("rows").at(0).at("paper_count"), 209);
  ASSERT_EQ(report.at("tables_9_10").at("arena").size(), 2u);
  EXPECT_EQ(report.at("tables_9_10").at("arena").at(0).at("half_time").size(), 4u);
  const std::string html = read_text(out / "report.html");
  EXPECT_PRED2(contains, html, "Table 11");
  EXPECT_PRED2(contains, html, "Fig. 5: a deflection goal");
  EXPECT_PRED2(contains, html, "Table 10 (the paper: Field Rangers");
}

TEST(ReproduceCommandTest, BadFlagsExitWithTwo) {
  const testing::TempDir dir;
  const auto out = quoted(dir.path() / "r");
  auto run = run_arena("reproduce --seeds x --out " + out);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_PRED2(contains, run.output, "--seeds");
  run = run_arena("reproduce --perception eyes --out " + out);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_PRED2(contains, run.output, "--perception: expected pixels or detections");
  run = run_arena("reproduce --match-half-s 0 --out " + out);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_PRED2(contains, run.output, "--match-half-s: must be in");
}

}  // namespace
}  // namespace arena
