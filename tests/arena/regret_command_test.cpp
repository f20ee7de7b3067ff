// `arena regret` end to end (arena/tournament_cli.cpp, issue 6 section 4): on very short halves,
// the command plays the adaptive team and one fixed-play baseline per offensive play against an
// opponent, and writes regret.json with a curve, report.html with its plots, and a JUnit summary
// with a case per opponent and rule besides the matches.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "arena/json_reader.h"
#include "run_arena.h"
#include "temp_dir.h"

namespace arena {
namespace {

const std::filesystem::path kTeams =
    std::filesystem::path(STP_ARENA_SOURCE_DIR) / "playbooks/teams";

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(RegretCommandTest, WritesTheCurveThePageAndAJunitCasePerRule) {
  testing::TempDir dir;
  const std::filesystem::path config = dir.write(
      "m.json", R"({"perception": "detections", "referee": {"half_time_break_s": 0.5}})");
  const std::filesystem::path out = dir.path() / "r";
  const std::filesystem::path junit = dir.path() / "r.xml";
  const auto run = testing::run_arena(
      "regret --team " + testing::quoted(kTeams / "cmdragons.json") + " --opponent " +
      testing::quoted(kTeams / "wall.json") + " --seeds 1 --half-s 3 --jobs 2 --config " +
      testing::quoted(config) + " --out " + testing::quoted(out) + " --junit " +
      testing::quoted(junit));
  ASSERT_EQ(run.exit_code, 0) << run.output;

  const Json report = parse_json_file(out / "regret.json");
  ASSERT_TRUE(report.is_array());
  ASSERT_EQ(report.size(), 1u);  // one opponent
  const Json& rules = report.at(0).at("rules");
  ASSERT_EQ(rules.size(), 1u);  // the team's own rule
  EXPECT_EQ(rules.at(0).at("rule"), "cmdragons");
  EXPECT_FALSE(report.at(0).at("baselines").empty());

  const std::string page = read_text(out / "report.html");
  EXPECT_NE(page.find("<svg"), std::string::npos);
  // Self-contained: nothing to fetch (the SVG namespace URI is a name, not a link).
  EXPECT_EQ(page.find("src="), std::string::npos);
  EXPECT_EQ(page.find("href=\"http"), std::string::npos);
  EXPECT_EQ(page.find("url("), std::string::npos);
  EXPECT_NE(run.output.find("report    " + (out / "report.html").string()), std::string::npos)
      << run.output;

  const std::string xml = read_text(junit);
  EXPECT_NE(xml.find("classname=\"regret.wall\" name=\"cmdragons\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("classname=\"regret.matches\""), std::string::npos) << xml;
}

}  // namespace
}  // namespace arena
