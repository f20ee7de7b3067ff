// Tests for the HTML reports (arena/report/tournament_html_report.cpp, ab_html_report.cpp,
// regret_html_report.cpp, match_html_report.cpp, team_totals_report.cpp, html_report_tables.cpp)
// and the journal data they need (arena/batch/match_record.cpp: Table 11 per team and the weights
// after each play record; arena/batch/regret.cpp: the weights replayed and their trajectories), all
// on synthetic journals and summaries: no match is played.
#include <gtest/gtest.h>

#include <cmath>

#include "arena/batch/match_record.h"
#include "arena/batch/regret.h"
#include "arena/batch/tournament.h"
#include "arena/io/html_escape.h"
#include "arena/report/ab_html_report.h"
#include "arena/report/match_html_report.h"
#include "arena/report/match_report.h"
#include "arena/report/regret_html_report.h"
#include "arena/report/team_totals_report.h"
#include "arena/report/tournament_html_report.h"
#include "temp_dir.h"

namespace arena {
namespace {

using testing::contains;

const std::string kTeams = std::string(STP_ARENA_SOURCE_DIR) + "/playbooks/teams/";

int count(const std::string& text, const std::string& part) {
  int n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

Json side(double ball_mm, const Json& transitions) {
  return {{"plays",
           {{"rule", "cmdragons"},
            {"plays", 4},
            {"results", {{"succeeded", 1}, {"completed", 1}, {"aborted", 2}, {"failed", 0}}},
            {"usage", Json::array({{{"play", "o1"}, {"weight", 2.0}, {"selections", 3}},
                                   {{"play", "d1"}, {"weight", 0.5}, {"selections", 1}}})}}},
          {"perception",
           {{"ball_mm", ball_mm},
            {"ball_seen_fraction", 0.8},
            {"own_mm", 5.0},
            {"opponents_mm", 30.0}}},
          {"transitions", transitions}};
}

// A journal line as match_record.cpp writes it: yellow's side has one Table 11 row, blue's
// another, so that a team's totals show which side it was read from.
Json entry(int index, const std::string& yellow, const std::string& blue, std::uint64_t seed,
           int yellow_goals, int blue_goals) {
  const Json y = side(10.0, Json::array({Json::array({"GotoBall", "Command", "Position", 1})}));
  const Json b = side(20.0, Json::array({Json::array({"Position", "Command", "GotoBall", 2})}));
  Json e = {{"index", index},
            {"key", yellow + "|" + blue + "|seed=" + std::to_string(seed)},
            {"yellow", yellow},
            {"blue", blue},
            {"seed", seed},
            {"score", {{"yellow", yellow_goals}, {"blue", blue_goals}}},
            {"log_digest", "0123456789abcdef0123"},
            {"wall", {{"wall_time_s", 1.25}, {"speed_factor", 40.0}}}};
  for (const char* key : {"plays", "perception", "transitions"})
    e[key] = {{"yellow", y.at(key)}, {"blue", b.at(key)}};
  return e;
}

TournamentHtmlInput small_tournament() {
  TournamentHtmlInput in;
  in.title = "Tournament small";
  in.command = "arena tournament spec.json --out runs/t";
  in.facts = {{"spec digest", "feedbeef"}};
  in.entries = {entry(0, "alpha", "beta", 1, 2, 1), entry(1, "beta", "alpha", 1, 0, 0),
                entry(2, "alpha", "beta", 2, 0, 3), entry(3, "<b>&", "beta", 3, 1, 1)};
  Json failed = {{"index", 4}, {"key", "beta|alpha|seed=2"}, {"yellow", "beta"}, {"blue", "alpha"},
                 {"seed", 2},  {"error", "boom <here>"}};
  in.entries.push_back(failed);
  in.standings = journal_standings(in.entries, "feedbeef");
  for (const Json& e : in.entries)
    in.replay.push_back("arena match --yellow 'my teams/" + e.at("yellow").get<std::string>() +
                        ".json' --seed " + std::to_string(e.at("seed").get<int>()));
  return in;
}

TEST(TournamentHtmlTest, EachTeamHasItsStandingRowAndEachMatchItsReplayCommand) {
  const TournamentHtmlInput in = small_tournament();
  const std::string html = tournament_html(in);
  // beta lost 1:2, drew 0:0, won 3:0, drew 1:1: P4 W1 D2 L1, GF 5, GA 3, 5 points, ranked
  // first; alpha won 2:1, drew 0:0, lost 0:3: P3 W1 D1 L1, GF 2, GA 4, 4 points.
  EXPECT_PRED2(contains, html,
               "<td class=\"num\">1</td><td>beta</td><td class=\"num\">4</td><td "
               "class=\"num\">1</td><td class=\"num\">2</td><td class=\"num\">1</td><td "
               "class=\"num\">5</td><td class=\"num\">3</td><td class=\"num\">+2</td><td "
               "class=\"num\">5</td>");
  EXPECT_PRED2(contains, html,
               "<td class=\"num\">2</td><td>alpha</td><td class=\"num\">3</td><td "
               "class=\"num\">1</td><td class=\"num\">1</td><td class=\"num\">1</td><td "
               "class=\"num\">2</td><td class=\"num\">4</td><td class=\"num\">-2</td><td "
               "class=\"num\">4</td>");
  // Every match's replay command, escaped, and the failed match's error instead of a score.
  for (const std::string& r : in.replay)
    EXPECT_PRED2(contains, html, "<td class=\"code\"><code>" + xml_escaped(r) + "</code></td>");
  EXPECT_PRED2(contains, html, "arena match --yellow &apos;my teams/alpha.json&apos; --seed 1");
  EXPECT_PRED2(contains, html, "<td>failed: boom &lt;here&gt;</td>");
  EXPECT_PRED2(contains, html, "<code>0123456789ab</code>");   // the digest's first 12
  EXPECT_PRED2(contains, html, "<td class=\"num\">1.2</td>");  // wall 1.25 s, one decimal
  // A team named <b>& is text everywhere, never markup.
  EXPECT_PRED2(contains, html, "<td>&lt;b&gt;&amp;</td>");
  EXPECT_PRED2(contains, html, "<h3>&lt;b&gt;&amp;</h3>");
  EXPECT_FALSE(contains(html, "<b>&"));
  EXPECT_FALSE(contains(html, "nan"));
  // Self-contained: no script, no external reference.
  EXPECT_FALSE(contains(html, "<script"));
  EXPECT_FALSE(contains(html, "http://"));
  EXPECT_FALSE(contains(html, "https://"));
}

TEST(TournamentHtmlTest, TheSameInputGivesTheSameBytes) {
  const std::string a = tournament_html(small_tournament());
  const std::string b = tournament_html(small_tournament());
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(a.substr(a.size() - 8), "</html>\n");
}

TEST(TeamTotalsTest, Table11SumsTheMatchesWithPercentsOfTheSkill) {
  const Json a = Json::parse(R"([["GotoBall", "Command", "Position", 3],
                                 ["GotoBall", "CanSteal", "StealBall", 1],
                                 ["Position", "Command", "GotoBall", 2]])");
  const Json b = Json::parse(R"([["StealBall", "BallAwayFromMe", "GotoBall", 4],
                                 ["GotoBall", "WithinDriveRange", "DriveToGoal", 5],
                                 ["NewSkill", "Command", "Stop", 1],
                                 ["GotoBall", "Command", "Position", 1],
                                 ["broken", 2]])");
  const std::vector<TransitionTotal> rows = sum_transitions({&a, &b});
  // Table 11's order: skills GotoBall, StealBall, ..., Position; within GotoBall the causes
  // Command, WithinDriveRange, CanSteal; the unknown skill and the malformed row skipped.
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0], (TransitionTotal{"GotoBall", "Command", "Position", 4, 40.0, true}));
  EXPECT_EQ(rows[1],
            (TransitionTotal{"GotoBall", "WithinDriveRange", "DriveToGoal", 5, 50.0, false}));
  EXPECT_EQ(rows[2], (TransitionTotal{"GotoBall", "CanSteal", "StealBall", 1, 10.0, false}));
  EXPECT_EQ(rows[3], (TransitionTotal{"StealBall", "BallAwayFromMe", "GotoBall", 4, 100.0, true}));
  EXPECT_EQ(rows[4], (TransitionTotal{"Position", "Command", "GotoBall", 2, 100.0, true}));
}

TEST(TeamTotalsTest, ATeamsSidesAreSummedAcrossColoursAndFailedMatchesLeftOut) {
  const TournamentHtmlInput in = small_tournament();
  const std::vector<TeamTotals> t = team_totals(in.entries, {"alpha"});
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].matches, 3);  // yellow in 0 and 2, blue in 1; the failed line 4 is not counted
  ASSERT_EQ(t[0].transitions.size(), 2u);
  EXPECT_EQ(t[0].transitions[0], (TransitionTotal{"GotoBall", "Command", "Position", 2, 100.0,
                                                  true}));  // its two yellow sides
  EXPECT_EQ(t[0].transitions[1].count, 2);                  // its one blue side
  ASSERT_TRUE(t[0].perception);
  EXPECT_NEAR(t[0].perception->ball_mm, (10.0 + 20.0 + 10.0) / 3, 1e-12);
  ASSERT_EQ(t[0].plays.size(), 2u);
  EXPECT_EQ(t[0].plays[0].play, "o1");
  EXPECT_EQ(t[0].plays[0].selections, 9);
  EXPECT_DOUBLE_EQ(t[0].plays[0].selection_percent, 75.0);
  EXPECT_DOUBLE_EQ(t[0].plays[0].mean_weight, 2.0);
  EXPECT_EQ(t[0].results[2], 6);  // aborted: 2 per match
  // The page prints them as Table 11 and Tables 9 and 10.
  const std::string html = tournament_html(in);
  EXPECT_PRED2(contains, html,
               "<td class=\"head\">GotoBall</td><td>Command</td><td>Position</td><td "
               "class=\"num\">2</td><td class=\"num\">100.00%</td>");
  EXPECT_PRED2(contains, html,
               "<td>o1</td><td class=\"num\">2.000</td><td class=\"num\">9</td><td "
               "class=\"num\">75.0%</td>");
}

AbComparison comparison(const std::string& opponent, double difference, double low, double high,
                        double wilcoxon_p) {
  AbComparison c;
  c.opponent = opponent;
  c.paired.pairs = 8;
  c.paired.mean_a = 1.0;
  c.paired.mean_b = 1.0 + difference;
  c.paired.mean_difference = difference;
  c.paired.difference_ci = Interval{low, high};
  c.paired.wilcoxon.p_value = wilcoxon_p;
  c.paired.sign_test_p = 0.0703125;
  c.a = {5, 2, 1};
  c.b = {1, 2, 5};
  c.seeds_needed = 6;
  c.verdict_text = wilcoxon_p < 0.05 ? "A better" : "no significant difference";
  return c;
}

TEST(AbHtmlTest, AForestRowPerOpponentAndOverallThenTheVerdictsAndTheTournament) {
  AbReport r;
  r.opponents = {comparison("wall", -1.0, -2.0, -0.5, 0.0078125),
                 comparison("press", 0.25, -0.5, 1.0, 0.5)};
  r.overall = comparison("overall", -0.375, -1.0, 0.0, 0.03125);
  r.gate_fails = true;
  const std::string html = ab_html(small_tournament(), r, true);
  EXPECT_EQ(count(html, "<circle class=\"estimate\""), 3);
  EXPECT_EQ(count(html, "<line class=\"interval\""), 3);
  EXPECT_EQ(count(html, "<line class=\"zero\""), 1);
  EXPECT_PRED2(contains, html, ">vs wall</text>");
  EXPECT_PRED2(contains, html, "<td class=\"num\">0.0078</td>");  // Wilcoxon p, four decimals
  EXPECT_PRED2(contains, html, "<td class=\"num\">[-2.00, -0.50]</td>");
  EXPECT_PRED2(contains, html, "<td class=\"num\">5/2/1</td>");
  EXPECT_PRED2(contains, html, "<td>A better</td>");
  EXPECT_PRED2(contains, html, "Gate: FAILED");
  // Everything of the tournament's page follows.
  EXPECT_PRED2(contains, html, "<section id=\"standings\">");
  EXPECT_PRED2(contains, html, "<section id=\"matches\">");
  EXPECT_EQ(html, ab_html(small_tournament(), r, true));
}

RuleResult rule_result(const std::string& rule, const std::vector<std::string>& ranking) {
  RuleResult r;
  r.rule = rule;
  r.regret.mean = {0.1, 0.3, 0.4};
  r.regret.low = {0.0, 0.1, 0.1};
  r.regret.high = {0.2, 0.5, 0.7};
  r.regret.runs = 4;
  r.reward_per_selection = {4, 0.412, Interval{0.35, 0.47}};
  r.regret_per_selection = {4, 0.031, Interval{0.01, 0.05}};
  for (const char* play : {"o1_a", "o1_b", "o2_c"})
    r.weights.push_back({play, {1.0, 1.5, 2.0, 1.0}, {1.0, 1.0, 1.5, 0.5}, {1.0, 2.0, 2.5, 1.5}});
  r.half_time = {{"o1_a", 2.0, 3.0, 60.0}, {"o1_b", 0.5, 1.5, 30.0}, {"o2_c", 0.25, 0.5, 10.0}};
  r.end = r.half_time;
  r.ranking = ranking;
  return r;
}

TestVerdict verdict(const std::string& sentence, double p, bool significant) {
  TestVerdict v;
  v.test = "a test";
  v.statistic_name = "T";
  v.statistic = 1.5;
  v.p = p;
  v.n = 40;
  v.n_unit = "selections";
  v.significant = significant;
  v.verdict = sentence;
  return v;
}

TEST(RegretHtmlTest, CurvesRatesTrajectoriesWithBandsAndEveryVerdictWithItsTest) {
  OpponentRegret wall;
  wall.opponent = "wall";
  wall.baselines = {{"o1_a", 12, 0.6, Interval{0.4, 0.8}}, {"o1_b", 10, 0.3, std::nullopt}};
  wall.times_s = {0.0, 10.0, 20.0, 30.0};
  wall.rules = {rule_result("cmdragons", {"o1_a", "o1_b", "o2_c"}),
                rule_result("exp3", {"o1_a", "o1_b", "o2_c"})};
  wall.median_test.verdict =
      verdict("no play is significantly better than the median play", 0.4, false);
  wall.oracle.reward_per_selection = 0.5;
  wall.oracle.contexts = {{{"o1_a", "o1_b"}, 7, "o1_a", 0.6}};
  OpponentRegret press = wall;
  press.opponent = "press";
  RegretReport report;
  report.opponents = {wall, press};
  report.best_play.verdict = verdict("the best play differs between the opponents", 0.0123, true);
  report.rankings = {{"cmdragons", {}, {}}};
  report.rankings[0].test.verdict = verdict("rankings differ no more than counts", 0.6, false);
  const std::string html = regret_html(small_tournament(), report);
  // Per opponent: one regret curve per rule, each with its band ...
  EXPECT_EQ(count(html, "<polyline class=\"series\" data-series=\"cmdragons (4 runs)\""), 2);
  EXPECT_EQ(count(html, "<polygon class=\"band\" data-series=\"exp3 (4 runs)\""), 2);
  // ... and per rule a trajectory for each offensive play, with its band over the runs.
  EXPECT_EQ(count(html, "<polyline class=\"series\" data-series=\"o1_b\""), 4);
  EXPECT_EQ(count(html, "<polygon class=\"band\" data-series=\"o1_b\""), 4);
  EXPECT_EQ(count(html, "<polyline class=\"series\""), 2 * (2 + 2 * 3));
  // Tables 9 and 10 at half time and at the end, per rule and opponent.
  EXPECT_EQ(count(html, "<caption>Offensive weights at the end of the first half"), 4);
  EXPECT_PRED2(contains, html,
               "<td>o1_a</td><td class=\"num\">2.000</td><td class=\"num\">3</td><td "
               "class=\"num\">60.0%</td>");
  EXPECT_PRED2(contains, html, "<td class=\"num\">[0.400, 0.800]</td>");
  // The rules by rates, with the oracle row, and the contexts the oracle chose in.
  EXPECT_PRED2(contains, html, "<td class=\"num\">0.412 [0.350, 0.470]</td>");
  EXPECT_PRED2(contains, html, "<td class=\"head\">oracle</td>");
  EXPECT_PRED2(contains, html, "<td>o1_a, o1_b</td><td class=\"num\">7</td><td>o1_a</td>");
  // Every verdict with its test, statistic, p and n; no untested ranking sentence.
  EXPECT_PRED2(contains, html,
               "<td>the best play differs between the opponents</td><td>a "
               "test</td><td>T = 1.500</td><td class=\"num\">0.012</td><td "
               "class=\"num\">40 selections</td><td>yes</td>");
  EXPECT_EQ(count(html, "<td>a test</td>"), 4);
  EXPECT_FALSE(contains(html, "the ranking of the plays differs"));
  EXPECT_PRED2(contains, html, "<section id=\"matches\">");
  EXPECT_FALSE(contains(html, "nan"));
}

TEST(WeightsAfterEachRecordTest, ReplaysTheRuleInTheOrderTheEngineUpdates) {
  stp::plays::Playbook book;
  book.entries.resize(2);
  book.entries[0].play.name = "a";
  book.entries[1].play.name = "b";
  book.entries[1].weight = 2.0;
  using stp::plays::PlayResult;
  std::vector<stp::plays::PlayRecord> history(4);
  history[0].play = 0;  // succeeded, credited: x4
  history[0].result = PlayResult::kSucceeded;
  history[0].credited = true;
  history[1].play = 1;  // failed but ran too short to be credited: no change
  history[1].result = PlayResult::kFailed;
  history[2].play = 1;  // aborted (x3/4), then a goal against credited late (x1/4)
  history[2].result = PlayResult::kAborted;
  history[2].credited = true;
  history[2].late_result = PlayResult::kFailed;
  history[3].play = 0;  // ended by a break: no result anyone is credited with
  history[3].result = PlayResult::kAborted;
  history[3].cause = stp::plays::PlayEndCause::kBreak;
  const std::vector<std::vector<double>> w =
      weights_after_each_record(stp::plays::AdaptationConfig{}, book, history);
  ASSERT_EQ(w.size(), 4u);
  EXPECT_EQ(w[0], (std::vector<double>{4.0, 2.0}));
  EXPECT_EQ(w[1], (std::vector<double>{4.0, 2.0}));
  EXPECT_DOUBLE_EQ(w[2][1], 2.0 * 0.75 * 0.25);
  EXPECT_EQ(w[3], w[2]);
}

TEST(MatchRecordTest, JournalLinesCarryTable11AndTheWeightsAfterEachRecord) {
  TournamentSpec spec;
  const Result<SpecTeam> team = load_spec_team("cmdragons", kTeams + "cmdragons.json", {});
  ASSERT_TRUE(team.ok()) << team.error().what();
  spec.teams = {team.value()};
  spec.pairings = {{0, 0}};
  spec.journal_records = true;
  const stp::plays::Playbook& book = *team.value().as_yellow.setup.config.playbook;
  MatchJob job;
  job.key = "k";
  MatchSummary s;
  TeamPlaySummary plays;
  plays.rule = "cmdragons";
  stp::plays::PlayRecord r;
  r.play = 1;
  r.name = book.entries[1].play.name;
  r.result = stp::plays::PlayResult::kSucceeded;
  r.credited = true;
  r.start_s = 2.0;
  r.end_s = 6.5;
  r.probability = 0.25;
  r.applicable = {0, 1, 4};
  plays.history = {r};
  s.plays = {plays};
  TeamSkillSummary skills;
  skills.robots.resize(2);
  skills.robots[0].transitions.add(stp::skills::Skill::kGotoBall, stp::skills::Cause::kCommand,
                                   stp::skills::Skill::kPosition, 3);
  skills.robots[1].transitions.add(stp::skills::Skill::kGotoBall, stp::skills::Cause::kCommand,
                                   stp::skills::Skill::kPosition, 2);
  s.skills = {skills};
  const Json j = match_entry(spec, job, s);
  // Table 11 summed over the robots, compact.
  EXPECT_EQ(j.at("transitions").at("yellow"),
            Json::parse(R"([["GotoBall","Command","Position",5]])"));
  const Json& rec = j.at("plays").at("yellow").at("records").at(0);
  EXPECT_DOUBLE_EQ(rec.at("weight").get<double>(), 4.0 * book.entries[1].weight);
  ASSERT_EQ(rec.at("weights").size(), book.entries.size());
  EXPECT_DOUBLE_EQ(rec.at("weights").at(0).get<double>(), book.entries[0].weight);
  // What the contextual regret and its null replays read (regret.h): the plays that applied at
  // the selection, its probability, its end and the results its weight was updated with.
  EXPECT_EQ(rec.at("applicable"), Json::parse("[0, 1, 4]"));
  EXPECT_DOUBLE_EQ(rec.at("p").get<double>(), 0.25);
  EXPECT_DOUBLE_EQ(rec.at("end_t").get<double>(), 6.5);
  EXPECT_EQ(rec.at("updates"), Json::parse(R"(["succeeded"])"));
  EXPECT_FALSE(j.at("wall").is_null());
}

// A record of the adaptive team: entry, play name, result and the weights after it.
Json record(const stp::plays::Playbook& book, std::size_t entry, const std::string& result,
            const std::vector<double>& weights, double end_s) {
  return {{"entry", entry},
          {"play", book.entries[entry].play.name},
          {"result", result},
          {"end_t", end_s},
          {"weights", weights}};
}

TEST(RegretTrajectoryTest, TheWeightsOfEachOffensivePlayAgainstMatchTimeWithABandOverRuns) {
  RegretSetup setup;
  setup.team = kTeams + "cmdragons.json";
  setup.opponents = {kTeams + "wall.json"};
  setup.seeds = {1, 2};
  Result<MatchConfig> match = with_half_duration(MatchConfig{}, 30.0);
  ASSERT_TRUE(match.ok());
  setup.match = match.value();
  const Result<TournamentSpec> spec = regret_spec(setup);
  ASSERT_TRUE(spec.ok()) << spec.error().what();
  const stp::plays::Playbook& book = *spec.value().teams[0].as_yellow.setup.config.playbook;
  const std::vector<std::size_t> off = offensive_entries(book);
  ASSERT_EQ(off.size(), 7u);  // the CMDragons playbook's seven offensive plays
  std::size_t defensive = 0;
  while (std::find(off.begin(), off.end(), defensive) != off.end()) ++defensive;
  std::vector<double> w(book.entries.size(), 1.0);
  auto run = [&](std::uint64_t seed, double first, double second) {
    std::vector<double> a = w, b = w, c = w;
    a[off[0]] = first;
    b = a;
    b[defensive] = 9.0;  // a defensive play's update: not an offensive play's weight
    c = b;
    c[off[1]] = second;
    Json records = Json::array({record(book, off[0], "succeeded", a, 5.0),
                                record(book, defensive, "completed", b, 9.0),
                                record(book, off[1], "aborted", c, 25.0)});
    return Json{{"yellow", "adaptive_cmdragons"},
                {"blue", "wall"},
                {"seed", seed},
                {"plays", {{"yellow", {{"records", records}, {"usage", Json::array()}}}}}};
  };
  const RegretReport r = regret_report(spec.value(), {run(1, 4.0, 0.5), run(2, 2.0, 0.25)});
  ASSERT_EQ(r.opponents.size(), 1u);
  ASSERT_EQ(r.opponents[0].rules.size(), 1u);
  // 61 times from 0 to the match's 60 s, one a second.
  const std::vector<double>& times = r.opponents[0].times_s;
  ASSERT_EQ(times.size(), 61u);
  EXPECT_DOUBLE_EQ(times[10], 10.0);
  const std::vector<WeightTrajectory>& t = r.opponents[0].rules[0].weights;
  ASSERT_EQ(t.size(), 7u);  // one per offensive play, in playbook order
  EXPECT_EQ(t[0].play, book.entries[off[0]].play.name);
  // The playbook weight until the first record ends at 5 s, then the mean over the two runs.
  EXPECT_DOUBLE_EQ(t[0].mean[4], book.entries[off[0]].weight);
  EXPECT_DOUBLE_EQ(t[0].mean[5], 3.0);
  EXPECT_DOUBLE_EQ(t[0].low[5], 2.2);   // 10th percentile of {2, 4}
  EXPECT_DOUBLE_EQ(t[0].high[5], 3.8);  // 90th
  EXPECT_DOUBLE_EQ(t[1].mean[24], 1.0);
  EXPECT_DOUBLE_EQ(t[1].mean[25], 0.375);
  EXPECT_DOUBLE_EQ(t[1].mean[60], 0.375);
  const Json j = to_json(r);
  EXPECT_EQ(j.at("opponents").at(0).at("rules").at(0).at("weight_trajectories").size(), 7u);
}

TEST(MatchHtmlTest, ScoreGoalTimesPlaysTablesAndTheReplayCommand) {
  MatchSetup setup;
  setup.yellow.name = "<b>&";
  setup.yellow.setup.source = "teams/a b.json";
  setup.blue.name = "wall";
  setup.blue.setup.source = "teams/wall.json";
  setup.config.world.referee.half_duration_s = 30;
  MatchSummary s;
  s.seed = 7;
  s.ticks = 240 * 62;
  s.score = {1, 0};
  s.log_digest = "abc123";
  s.referee_events = {{sim::wire::Time{3000}, "goal", sim::wire::TeamColour::kYellow, ""}};
  TeamPlaySummary plays;
  plays.rule = "cmdragons";
  stp::plays::PlayRecord r;
  r.name = "o1_<x>";
  r.start_s = 1.0;
  r.end_s = 12.5;
  r.result = stp::plays::PlayResult::kSucceeded;
  r.cause = stp::plays::PlayEndCause::kGoalFor;
  r.credited = true;
  r.probability = 0.25;
  plays.history = {r};
  plays.half_time = std::vector<stp::plays::PlayUsage>{{"o1_<x>", 4.0, 1, 1.0}};
  plays.end = *plays.half_time;
  s.plays = {plays};
  TeamSkillSummary skills;
  skills.robots.resize(1);
  skills.robots[0].transitions.add(stp::skills::Skill::kGotoBall, stp::skills::Cause::kGotAShot,
                                   stp::skills::Skill::kKick, 3);
  skills.robots[0].transitions.add(stp::skills::Skill::kGotoBall, stp::skills::Cause::kCommand,
                                   stp::skills::Skill::kPosition, 1);
  s.skills = {skills};
  PerceptionReport seeing;
  seeing.ball_seen_m.add(0.01);
  s.perception = {seeing};
  const std::string replay = match_replay_command(setup, s.seed, "runs/m/match.json");
  EXPECT_EQ(replay,
            "arena match --yellow 'teams/a b.json' --blue teams/wall.json --config "
            "runs/m/match.json --seed 7");
  const std::string html = match_html(setup, s, replay);
  EXPECT_PRED2(contains, html, "<title>Match: &lt;b&gt;&amp; (yellow) vs wall (blue), seed 7");
  EXPECT_PRED2(contains, html, "<td class=\"num\">12.5</td><td class=\"head\">goal</td>");
  EXPECT_PRED2(contains, html, "<td>o1_&lt;x&gt;</td><td class=\"num\">1.0</td>");
  EXPECT_PRED2(contains, html, "<td class=\"num\">0.250</td>");  // selection probability
  // Tables 9 and 10 at half time and the end, Table 11 with the skill in bold on its first row.
  EXPECT_PRED2(contains, html, "<caption>Weights at the end of the first half");
  EXPECT_PRED2(contains, html,
               "<td class=\"head\">GotoBall</td><td>Command</td><td>Position</td><td "
               "class=\"num\">1</td><td class=\"num\">25.00%</td>");
  EXPECT_PRED2(contains, html,
               "<td></td><td>GotAShot</td><td>Kick</td><td class=\"num\">3</td><td "
               "class=\"num\">75.00%</td>");
  EXPECT_PRED2(contains, html, "<td class=\"num\">10.0</td>");  // ball RMS 10 mm
  EXPECT_PRED2(contains, html, "<pre class=\"command\">" + xml_escaped(replay) + "</pre>");
  EXPECT_FALSE(contains(html, "<b>&"));
  EXPECT_EQ(html, match_html(setup, s, replay));
  EXPECT_FALSE(contains(html, "view.html")) << "no replay page given, no link";
  EXPECT_PRED2(contains, match_html(setup, s, replay, "view.html"),
               "<a href=\"view.html\">view.html</a>");
}

TEST(MatchReplayConfigTest, TheWrittenMatchConfigLoadsBackAsTheSameConfig) {
  // run_match_to_dir writes DIR/match.json this way for the report's replay command.
  const Result<MatchConfig> config = with_half_duration(MatchConfig{}, 30);
  ASSERT_TRUE(config.ok());
  const Json written = to_json(config.value().world, config.value().perception);
  testing::TempDir dir;
  const std::filesystem::path file = dir.write("match.json", written.dump(2));
  const Result<MatchConfig> loaded = load_match_config(file);
  ASSERT_TRUE(loaded.ok()) << loaded.error().what();
  EXPECT_EQ(to_json(loaded.value().world, loaded.value().perception), written);
  EXPECT_DOUBLE_EQ(loaded.value().world.referee.half_duration_s, 30.0);
}

}  // namespace
}  // namespace arena
