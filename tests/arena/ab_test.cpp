// Tests for the A/B comparison (arena/batch/ab.cpp) and the JUnit summaries
// (arena/batch/junit.cpp): pairing by opponent, seed and colour on synthetic journals with known
// answers, the gate, and a real comparison of a team with itself, which must come out exactly even.
#include "arena/batch/ab.h"

#include <gtest/gtest.h>

#include "arena/batch/junit.h"
#include "run_arena.h"
#include "temp_dir.h"

namespace arena {
namespace {

const std::string kTeams = std::string(STP_ARENA_SOURCE_DIR) + "/playbooks/teams/";

TournamentSpec spec_with(const std::vector<std::string>& opponents) {
  AbSetup s;
  s.a = kTeams + "cmdragons.json";
  s.b = kTeams + "paper.json";
  for (const std::string& o : opponents) s.opponents.emplace_back(kTeams + o + ".json");
  s.seeds = {1, 2, 3, 4, 5, 6, 7, 8};
  return ab_spec(s).value();
}

// A journal line of team `us` against `them` on `seed`, `us` yellow or blue, with goals.
Json line(const std::string& us, const std::string& them, std::uint64_t seed, bool us_yellow,
          int ours, int theirs) {
  Json j;
  j["yellow"] = us_yellow ? us : them;
  j["blue"] = us_yellow ? them : us;
  j["seed"] = seed;
  j["score"] = {{"yellow", us_yellow ? ours : theirs}, {"blue", us_yellow ? theirs : ours}};
  return j;
}

TEST(AbSpecTest, PairsAAndBWithEveryOpponentAndRefusesATakenName) {
  const TournamentSpec spec = spec_with({"wall", "press"});
  ASSERT_EQ(spec.teams.size(), 4u);
  EXPECT_EQ(spec.teams[0].name, "A");
  EXPECT_EQ(spec.teams[1].name, "B");
  ASSERT_EQ(spec.pairings.size(), 4u);
  EXPECT_EQ(match_jobs(spec).size(), 4u * 8 * 2);
  testing::TempDir dir;
  const std::filesystem::path a_json = dir.write("A.json", R"({"goalie": 0})");
  AbSetup s;
  s.a = s.b = kTeams + "wall.json";
  s.opponents = {a_json};
  s.seeds = {1};
  const Result<TournamentSpec> taken = ab_spec(s);
  ASSERT_FALSE(taken.ok());
  EXPECT_NE(std::string(taken.error().what()).find("the name 'A' (the file's stem) is taken"),
            std::string::npos);
}

TEST(AbReportTest, BWorseOnEverySeedIsABetterAndFailsTheGate) {
  const TournamentSpec spec = spec_with({"wall"});
  std::vector<Json> entries;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    for (bool yellow : {true, false}) {
      entries.push_back(line("A", "wall", seed, yellow, 2, 0));
      entries.push_back(line("B", "wall", seed, yellow, 0, 1));
    }
  }
  const AbReport r = ab_report(spec, entries);
  ASSERT_EQ(r.opponents.size(), 1u);
  EXPECT_EQ(r.overall.paired.pairs, 16);
  EXPECT_DOUBLE_EQ(*r.overall.paired.mean_a, 2.0);
  EXPECT_DOUBLE_EQ(*r.overall.paired.mean_b, -1.0);
  EXPECT_DOUBLE_EQ(*r.overall.paired.mean_difference, -3.0);
  EXPECT_EQ(r.overall.a.wins, 16);
  EXPECT_EQ(r.overall.b.losses, 16);
  EXPECT_EQ(r.overall.verdict_text.rfind("A better (Wilcoxon signed-rank on B - A", 0), 0u)
      << r.overall.verdict_text;
  EXPECT_EQ(r.opponents[0].verdict, Verdict::kABetter);
  // 16 pairs all on one side: the sign test gives 2 / 2^16.
  EXPECT_NEAR(r.overall.paired.sign_test_p, 2.0 / 65536, 1e-12);
  EXPECT_TRUE(r.gate_fails);
}

// Against wall B loses 12 of 16 pairs by a goal and wins 4: Wilcoxon's p is 0.049 (normal
// approximation with ties, z = 33.5 / 17), "A better" at 5 % for one opponent. Against press
// nothing changes (p = 1). Holm over the two opponents doubles the smaller p to 0.098: no verdict,
// and the gate passes. The issue's case: "wall: B better" on p = 0.0425 with no correction.
TEST(AbReportTest, HolmOverTheOpponentsDecidesTheVerdictsAndTheGate) {
  const TournamentSpec spec = spec_with({"wall", "press"});
  std::vector<Json> entries;
  int pair = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    for (bool yellow : {true, false}) {
      entries.push_back(line("A", "wall", seed, yellow, 1, 0));
      const bool b_wins = pair++ % 4 == 0;
      entries.push_back(line("B", "wall", seed, yellow, b_wins ? 2 : 0, 0));
      entries.push_back(line("A", "press", seed, yellow, 1, 1));
      entries.push_back(line("B", "press", seed, yellow, 1, 1));
    }
  }
  const AbReport r = ab_report(spec, entries);
  ASSERT_EQ(r.opponents.size(), 2u);
  const AbComparison& wall = r.opponents[0];
  EXPECT_EQ(wall.opponent, "wall");
  EXPECT_NEAR(wall.paired.wilcoxon.p_value, 2.0 * normal_cdf(-33.5 / 17.0), 1e-12);
  EXPECT_LT(wall.paired.wilcoxon.p_value, 0.05);
  EXPECT_NEAR(wall.p_corrected, 2.0 * wall.paired.wilcoxon.p_value, 1e-12);
  EXPECT_EQ(wall.family, 2);
  EXPECT_EQ(wall.verdict, Verdict::kNoDifference);
  EXPECT_NE(wall.verdict_text.find("Holm-corrected over 2 opponents p = 0.0975"), std::string::npos)
      << wall.verdict_text;
  EXPECT_FALSE(r.gate_fails);
  EXPECT_NE(format_ab(r).find("after Holm's correction over the 2 opponents"), std::string::npos);
  EXPECT_EQ(to_json(r).at("opponents").at(0).at("verdict"), "no_difference");
}

TEST(AbReportTest, PartnersAreMatchedBySeedAndColourAndOrphansAreCounted) {
  const TournamentSpec spec = spec_with({"wall"});
  // A wins as yellow and loses as blue; B does the opposite: paired by colour, B - A is -2 as
  // yellow and +2 as blue, so the mean is 0 (paired by seed alone it would not be).
  std::vector<Json> entries = {line("A", "wall", 1, true, 1, 0), line("A", "wall", 1, false, 0, 1),
                               line("B", "wall", 1, true, 0, 1), line("B", "wall", 1, false, 1, 0),
                               line("A", "wall", 2, true, 3, 0)};  // B's partner failed
  const AbReport r = ab_report(spec, entries);
  EXPECT_EQ(r.overall.paired.pairs, 2);
  EXPECT_DOUBLE_EQ(*r.overall.paired.mean_difference, 0.0);
  EXPECT_EQ(r.missing_pairs, 1);
  EXPECT_FALSE(r.gate_fails);
}

// A line with game-quality figures: `us` took `shots` and completed `passes` of 4, in
// `game_time_s` of play.
Json quality_line(const std::string& us, std::uint64_t seed, bool us_yellow, double shots,
                  int passes, double game_time_s = 1200) {
  Json j = line(us, "wall", seed, us_yellow, 1, 0);
  const Json ours = {{"shots", shots}, {"passes", {{"tried", 4}, {"completed", passes}}}};
  const Json theirs = {{"shots", 0}};
  j["quality"] = {
      {"game_time_s", game_time_s},
      {"teams", {{"yellow", us_yellow ? ours : theirs}, {"blue", us_yellow ? theirs : ours}}}};
  return j;
}

// B - A of the game-quality figures on the same pairs: counts per 20 min paired (B takes 2 to 6
// more shots per 20 min in every pair), proportions pooled with Newcombe's interval (passes 8/32
// against 24/32), an orphan left out, and a 600 s match scaled to 20 min.
TEST(AbReportTest, GameQualityFiguresArePairedLikeTheGoalDifference) {
  const TournamentSpec spec = spec_with({"wall"});
  std::vector<Json> entries;
  const double extra[] = {4, 2, 6, 4, 4, 2, 6, 4};
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    for (bool yellow : {true, false}) {
      const double time =
          seed == 4 ? 600 : 1200;  // the same shots in half the time: twice the rate
      const double more = extra[2 * (seed - 1) + (yellow ? 0 : 1)] * time / 1200;
      entries.push_back(quality_line("A", seed, yellow, 10 * time / 1200, 1, time));
      entries.push_back(quality_line("B", seed, yellow, 10 * time / 1200 + more, 3, time));
    }
  }
  entries.push_back(quality_line("A", 5, true, 100, 4));  // its partner failed
  const AbReport r = ab_report(spec, entries);
  ASSERT_EQ(r.quality.size(), 2u);  // wall, overall
  const PairedQuality& overall = r.quality.back();
  EXPECT_EQ(overall.opponent, "overall");
  EXPECT_EQ(overall.pairs, 8);
  const auto find = [&](const std::string& name) {
    for (const PairedQualityFigure& f : overall.figures)
      if (f.figure == name) return f;
    ADD_FAILURE() << name;
    return PairedQualityFigure{};
  };
  const PairedQualityFigure shots = find("shots per 20 min");
  EXPECT_EQ(shots.paired.pairs, 8);
  EXPECT_DOUBLE_EQ(*shots.paired.mean_a, 10.0);
  EXPECT_DOUBLE_EQ(*shots.paired.mean_difference, 4.0);
  EXPECT_DOUBLE_EQ(shots.paired.wilcoxon.w_plus, 36.0);  // every sign positive: all 8 ranks
  EXPECT_LT(shots.paired.wilcoxon.p_value, 0.05);
  EXPECT_TRUE(paired_difference_clear(shots));
  const PairedQualityFigure passes = find("pass completion");
  EXPECT_EQ(passes.a_successes, 8);
  EXPECT_EQ(passes.a_trials, 32);
  EXPECT_EQ(passes.b_successes, 24);
  EXPECT_EQ(passes.b_trials, 32);
  ASSERT_TRUE(passes.difference_ci);
  EXPECT_EQ(*passes.difference_ci, *newcombe_difference_interval(8, 32, 24, 32));
  EXPECT_GT(passes.difference_ci->low, 0.0);
  EXPECT_TRUE(paired_difference_clear(passes));
  EXPECT_FALSE(paired_difference_clear(find("defense-area fouls per 20 min")));  // 0 and 0
  // In the report's JSON and text, beside the verdicts on the goal difference.
  const Json j = to_json(r).at("quality").back();
  EXPECT_EQ(j.at("pairs"), 8);
  EXPECT_NE(format_ab(r).find("B - A +4.00 ["), std::string::npos) << format_ab(r);
  EXPECT_NE(format_ab(r).find("25.0% (8/32) -> 75.0% (24/32)  B - A +50.0% ["), std::string::npos);
}

TEST(AbCommandTest, ATeamAgainstItselfComesOutExactlyEvenAndTheGatePasses) {
  testing::TempDir dir;
  const std::filesystem::path config =
      dir.write("m.json", R"({"perception": "detections", "referee": {"half_time_break_s": 0.5}})");
  const std::filesystem::path junit = dir.path() / "ab.xml";
  const auto run = testing::run_arena(
      "ab --a " + testing::quoted(kTeams + "cmdragons.json") + " --b " +
      testing::quoted(kTeams + "cmdragons.json") + " --opponents " +
      testing::quoted(kTeams + "wall.json") + " --seeds 1-2 --half-s 3 --config " +
      testing::quoted(config) + " --gate --junit " + testing::quoted(junit) + " --out " +
      testing::quoted(dir.path() / "ab"));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const Json report = parse_json_file(dir.path() / "ab" / "ab.json");
  EXPECT_EQ(report.at("overall").at("pairs"), 4);
  EXPECT_EQ(report.at("overall").at("mean_difference_b_minus_a"), 0.0);
  EXPECT_EQ(report.at("overall").at("verdict"), "no_difference");
  EXPECT_NE(run.output.find("gate      passed"), std::string::npos) << run.output;
  // The same team plays the same matches: every game-quality difference is none.
  const Json& quality = report.at("quality").back();
  EXPECT_EQ(quality.at("pairs"), 4);
  for (const Json& f : quality.at("figures")) EXPECT_FALSE(f.at("clear").get<bool>()) << f;
  const std::string page = [&] {
    std::ifstream in(dir.path() / "ab" / "report.html");
    return std::string(std::istreambuf_iterator<char>(in), {});
  }();
  EXPECT_NE(page.find("Game quality, B \u2212 A"), std::string::npos);
  EXPECT_NE(page.find("All opponents, 4 pairs"), std::string::npos);
  const std::string xml = [&] {
    std::ifstream in(junit);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }();
  // Two verdicts (wall, overall) and eight matches (A and B, two seeds, two colours).
  EXPECT_NE(xml.find("<testsuite name=\"ab\" tests=\"10\" failures=\"0\""), std::string::npos)
      << xml;

  const auto bad = testing::run_arena("ab --a x.json --b y.json --opponents z.json --seeds 5-1");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(
      bad.output.find("--seeds: expected a seed (7), a range (1-20) or a list (1,2,9), got '5-1'"),
      std::string::npos)
      << bad.output;
}

TEST(JunitTest, EscapesTextAndCountsFailures) {
  const std::string xml = junit_xml(
      "t <1>", {{"c", "a&b", 1.5, std::nullopt, "x \"y\""}, {"c", "d", 0.25, "lost 0:3", ""}});
  EXPECT_NE(xml.find("<testsuite name=\"t &lt;1&gt;\" tests=\"2\" failures=\"1\" errors=\"0\" "
                     "time=\"1.750\">"),
            std::string::npos)
      << xml;
  EXPECT_NE(xml.find("name=\"a&amp;b\""), std::string::npos);
  EXPECT_NE(xml.find("<system-out>x &quot;y&quot;</system-out>"), std::string::npos);
  EXPECT_NE(xml.find("<failure message=\"lost 0:3\"/>"), std::string::npos);
}

}  // namespace
}  // namespace arena
