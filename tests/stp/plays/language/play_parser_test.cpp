// Tests for the play-language parser (stp/plays/play_parser.cpp): the paper's three plays
// (Tables 5, 7, 8) parse to the structure printed, the canonical text round-trips, each kind of
// mistake is reported with its line and column, and arbitrary bytes never crash the parser.
#include "stp/plays/language/play_parser.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "sim/wire/random_stream.h"
#include "stp/plays/language/tactic_line.h"

namespace stp::plays {
namespace {

using world::PredicateId;

std::filesystem::path paper_play(const char* name) {
  return std::filesystem::path(STP_ARENA_SOURCE_DIR) / "playbooks" / "paper" / name;
}

Play load_ok(const char* name) {
  const PlayParse p = load_play(paper_play(name));
  for (const ParseError& e : p.errors) ADD_FAILURE() << e.what();
  return p.play.value_or(Play{});
}

std::string first_error(std::string_view text) {
  const PlayParse p = parse_play(text, "t.play");
  EXPECT_FALSE(p.play.has_value()) << text;
  return p.errors.empty() ? "no error" : p.errors.front().what();
}

TEST(PlayParserTest, NaiveOffenseOfTable5) {
  const Play p = load_ok("naive_offense.play");
  EXPECT_EQ(p.name, "Naive Offense");
  ASSERT_EQ(p.applicable.size(), 1u);
  EXPECT_EQ(p.applicable[0], (Conjunction{{{PredicateId::kOffense, 0}, false}}));
  ASSERT_EQ(p.done.size(), 1u);
  EXPECT_EQ(p.done[0].result, PlayResult::kAborted);
  EXPECT_EQ(p.done[0].when, (Conjunction{{{PredicateId::kOffense, 0}, true}}));
  EXPECT_FALSE(p.timeout_s.has_value());
  ASSERT_EQ(p.roles.size(), 4u);
  EXPECT_EQ(to_string(p.roles[0].tactics.at(0)), "shoot A");
  EXPECT_EQ(to_string(p.roles[1].tactics.at(0)), "defend_point {-1400 250} 0 700");
  EXPECT_EQ(to_string(p.roles[2].tactics.at(0)), "defend_lane {B 0 -200} {B 1175 -200}");
  EXPECT_EQ(to_string(p.roles[3].tactics.at(0)), "defend_point {-1400 -250} 0 1400");
}

TEST(PlayParserTest, CornerDribbleOfTable7) {
  const Play p = load_ok("two_attackers_corner_dribble_1.play");
  EXPECT_EQ(p.name, "Two Attackers, Corner Dribble 1");
  // `in_their_corner` is the paper's own spelling of ball_in_their_corner.
  EXPECT_EQ(p.applicable.at(0), (Conjunction{{{PredicateId::kOffense, 0}, false},
                                             {{PredicateId::kBallInTheirCorner, 0}, false}}));
  EXPECT_EQ(p.timeout_s, 15.0);
  ASSERT_EQ(p.roles.at(0).tactics.size(), 2u);
  EXPECT_EQ(to_string(p.roles[0].tactics[0]), "dribble_to_shoot {R {B 1100 800} {B 700 800} 300}");
  EXPECT_EQ(to_string(p.roles[0].tactics[1]), "shoot A");
  EXPECT_EQ(to_string(p.roles[1].tactics.at(0)), "block 320 900 -1");
}

TEST(PlayParserTest, PassOfTable8WithSequencesAndAnOpponentRole) {
  const Play p = load_ok("two_attackers_pass.play");
  ASSERT_EQ(p.oroles.size(), 1u);
  EXPECT_EQ(p.oroles[0], (OpponentRole{0, OpponentCriterion::kClosestToBall}));
  ASSERT_EQ(p.roles.size(), 4u);
  ASSERT_EQ(p.roles[0].tactics.size(), 2u);
  EXPECT_EQ(to_string(p.roles[0].tactics[1]), "mark 0 shot");
  ASSERT_EQ(p.roles[2].tactics.size(), 3u);
  EXPECT_EQ(p.roles[2].tactics[1].name, "receive_pass");
  EXPECT_EQ(p.roles[2].tactics[2].name, "shoot");
}

TEST(PlayParserTest, CanonicalTextRoundTrips) {
  for (const char* name :
       {"naive_offense.play", "two_attackers_corner_dribble_1.play", "two_attackers_pass.play"}) {
    const Play p = load_ok(name);
    const PlayParse again = parse_play(to_text(p), "canonical");
    for (const ParseError& e : again.errors) ADD_FAILURE() << e.what();
    EXPECT_EQ(again.play, p) << to_text(p);
  }
}

TEST(PlayParserTest, LiteralsWithParametersBracesNegationAndCase) {
  const PlayParse p = parse_play(
      "play x\napplicable {ball_x_gt 500} !ball_absy_lt 300 nopponents_our_side 2\n"
      "Applicable !{ball.their.side}\nrole 1\n shoot a\n NONE\n",
      "t.play");
  ASSERT_TRUE(p.play.has_value()) << (p.errors.empty() ? "" : p.errors[0].what());
  const Conjunction& c = p.play->applicable.at(0);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0], (Literal{{PredicateId::kBallXGt, 0.5}, false}));
  EXPECT_EQ(c[1], (Literal{{PredicateId::kBallAbsYLt, 0.3}, true}));
  EXPECT_EQ(c[2], (Literal{{PredicateId::kNOpponentsOurSide, 2}, false}));
  EXPECT_EQ(p.play->applicable.at(1), (Conjunction{{{PredicateId::kBallTheirSide, 0}, true}}));
  EXPECT_EQ(to_text(c[1]), "!ball_absy_lt 300");
}

TEST(PlayParserTest, MalformedPlaysNameLineAndColumn) {
  const std::string ok_roles = "ROLE 1\n  shoot A\n  none\n";
  EXPECT_EQ(first_error("PLAY p\nAPPLICABLE ofense\n" + ok_roles),
            "t.play:2:12: unknown predicate 'ofense' (did you mean 'offense'?)");
  EXPECT_EQ(first_error("PLAY p\nAPPLICABLE offense\nROLE 1\n  shoot A\n"),
            "t.play:4:1: ROLE 1 (line 3) is not ended by 'none' before the end of the file");
  EXPECT_EQ(
      first_error("PLAY p\nAPPLICABLE offense\nROLE 1\n  shoot A\nROLE 2\n  goalie\n  none\n"),
      "t.play:5:1: ROLE 1 (line 3) is not ended by 'none' before ROLE");
  // A whole-play error points at the PLAY line.
  EXPECT_EQ(first_error("# roles to come\nPLAY p\nAPPLICABLE offense\n"),
            "t.play:2:1: play 'p' has no ROLE");
  EXPECT_EQ(first_error("PLAY p\nAPPLICABLE offense\nDONE won offense\n" + ok_roles),
            "t.play:3:6: unknown result 'won' (expected succeeded, completed, aborted or failed)");
  EXPECT_EQ(first_error("PLAY p\nAPPLICABLE offense\nROLE 1\n  shoot_ball A\n  none\n"),
            "t.play:4:3: unknown tactic 'shoot_ball' (did you mean 'shoot'?)");
  EXPECT_EQ(
      first_error("PLAY p\nAPPLICABLE offense\nROLE 1\n  defend_point {-1400 250} 0\n  none\n"),
      "t.play:4:29: 'defend_point' expects 3 parameter(s); missing a distance in millimetres");
  EXPECT_EQ(first_error("PLAY p\nAPPLICABLE ball_x_gt\n" + ok_roles),
            "t.play:2:21: predicate 'ball_x_gt' expects a distance in millimetres, found the end "
            "of the line");
  EXPECT_EQ(first_error("PLAY p\nAPPLICABLE offense\nTIMEOUT -3\n" + ok_roles),
            "t.play:3:9: TIMEOUT expects a number of seconds >= 0 (0: no timeout), found '-3'");
  EXPECT_EQ(first_error("PLAY p\nAPPLICABLE offense\nOROLE 0 nearest\n" + ok_roles),
            "t.play:3:9: unknown opponent criterion 'nearest' (expected closest_to_ball, "
            "closest_to_our_goal, closest_to_their_goal, best_shot, closest_to_shot, "
            "most_upfield, most_downfield, goalie or best_pass)");
  EXPECT_EQ(first_error("APPLICABLE offense\n"),
            "t.play:1:1: expected PLAY <name> first, found 'APPLICABLE'");
  EXPECT_EQ(first_error("PLAY p\nAPLICABLE offense\n" + ok_roles),
            "t.play:2:1: unknown keyword 'APLICABLE' (did you mean 'APPLICABLE'? tactics go "
            "inside a ROLE)");
  EXPECT_EQ(first_error("PLAY p\nAPPLICABLE offense\nROLE 1\n  none\n"),
            "t.play:4:3: ROLE 1 has no tactic");
  EXPECT_EQ(first_error("PLAY p\nAPPLICABLE offense\n" + ok_roles + ok_roles),
            "t.play:6:6: ROLE 1 given twice");
  EXPECT_EQ(first_error("PLAY p\nAPPLICABLE offense {ball_x_gt 5\n" + ok_roles),
            "t.play:2:32: expected '}' to close the predicate, found the end of the line");
  EXPECT_EQ(first_error("PLAY p\nAPPLICABLE offense\xC3\xA9\n" + ok_roles),
            "t.play:2:19: unexpected byte 0xC3 (a play file is ASCII text)");
  EXPECT_EQ(first_error(""), "t.play:1:1: no PLAY line (a play file starts with PLAY <name>)");
}

TEST(PlayParserTest, RoleReferencesNeedARoleOrOroleThatDefinesThem) {
  const std::string head = "PLAY p\nAPPLICABLE offense\nOROLE 0 closest_to_ball\n";
  // `pass 7` with roles 1 and 2 only: the error points at the 7.
  EXPECT_EQ(first_error(head + "ROLE 1\n  pass 7\n  none\nROLE 2\n  receive_pass\n  none\n"),
            "t.play:5:8: 'pass' names role 7, but no ROLE 7 defines it");
  // `mark 3 ball` with only OROLE 0.
  EXPECT_EQ(first_error(head + "ROLE 1\n  shoot A\n  mark 3 ball\n  none\n"),
            "t.play:6:8: 'mark' names opponent role 3, but no OROLE 3 defines it");
  // The deflection's role, after its keyword.
  EXPECT_EQ(first_error(head + "ROLE 1\n    shoot Deflect 5\n  none\n"),
            "t.play:5:19: 'shoot' names role 5, but no ROLE 5 defines it");
  // A role defined after the line that names it is fine, and so is every shipped form.
  const PlayParse ok = parse_play(
      head + "ROLE 1\n  pass 2\n  mark 0 shot\n  none\nROLE 2\n  shoot D 1\n  none\n", "t.play");
  EXPECT_TRUE(ok.play.has_value()) << (ok.errors.empty() ? "" : ok.errors[0].what());
}

TEST(PlayParserTest, CommentsAndBlankLinesAreIgnored) {
  const PlayParse p = parse_play(
      "# a comment \xC3\xA9 with any bytes\n\n\tPLAY  Spaced Name  # trailing\nAPPLICABLE "
      "offense # why\n\nROLE 1 # first\n\tshoot A # go\n none\n",
      "t.play");
  ASSERT_TRUE(p.play.has_value()) << (p.errors.empty() ? "" : p.errors[0].what());
  EXPECT_EQ(p.play->name, "Spaced Name");
}

TEST(PlayParserTest, ArbitraryBytesNeverCrash) {
  sim::wire::RandomStream rng(3, "test/play-fuzz");
  const std::string alphabet = "PLAY ROLE none APPLICABLE DONE {}!#\n\t0123456789-.B R C shoot";
  for (int i = 0; i < 2000; ++i) {
    std::string text;
    const int n = static_cast<int>(rng.uniform(0, 300));
    for (int k = 0; k < n; ++k) {
      text += rng.uniform() < 0.8
                  ? alphabet[static_cast<std::size_t>(
                        rng.uniform(0, static_cast<double>(alphabet.size())))]
                  : static_cast<char>(static_cast<unsigned char>(rng.uniform(0, 256)));
    }
    const PlayParse p = parse_play(text, "fuzz");
    EXPECT_NE(p.play.has_value(), !p.errors.empty());
  }
}

}  // namespace
}  // namespace stp::plays
