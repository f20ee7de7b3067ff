// The CMDragons'02 play dialect (docs/play-language.md): the project's own corpus of
// plays written in it (tests/stp/plays/dialect/*.ply, dialect.plb) parses to the values the
// release's forms mean, the release's forms and the paper's give the same spec where they mean
// the same, every play round-trips through the canonical text, and each malformed variant is
// reported at its exact line and column.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "stp/plays/language/play_parser.h"
#include "stp/plays/language/tactic_line.h"
#include "stp/plays/playbook.h"

namespace stp::plays {
namespace {

namespace fs = std::filesystem;
using tactics::Coordinate;
using tactics::Keyword;
using tactics::OpponentRoleRef;
using tactics::Region;
using tactics::TacticSpec;
using tactics::YAxis;

fs::path corpus() {
  return fs::path(STP_ARENA_SOURCE_DIR) / "tests" / "stp" / "plays" / "dialect";
}

Play load_ok(const fs::path& path) {
  const PlayParse p = load_play(path);
  for (const ParseError& e : p.errors) ADD_FAILURE() << e.what();
  return p.play.value_or(Play{});
}

TacticSpec tactic(std::string_view line) {
  const TacticParse p = parse_tactic_line(line);
  EXPECT_TRUE(p.spec.has_value()) << line << ": " << (p.error ? p.error->message : "");
  return p.spec.value_or(TacticSpec{});
}

std::string first_error(std::string_view text) {
  const PlayParse p = parse_play(text, "t.ply");
  EXPECT_FALSE(p.play.has_value()) << text;
  return p.errors.empty() ? "no error" : p.errors.front().what();
}

const Coordinate& rect_end(const TacticSpec& spec, int end) {
  const auto& rect = std::get<tactics::RectArea>(std::get<Region>(spec.params.at(0)).shape);
  return end == 0 ? rect.a : rect.b;
}

TEST(PlayDialectTest, CornerDribbleWithFixedRolesNoTimeoutAndBallWords) {
  const Play p = load_ok(corpus() / "o_corner_dribble_fixed.ply");
  EXPECT_EQ(p.name, "corner_dribble_fixed");
  EXPECT_EQ(p.timeout_s.value_or(-1.0), 0.0);  // TIMEOUT 0: no timeout
  EXPECT_TRUE(p.fixed_roles);
  EXPECT_EQ(p.fixed_role_order, (std::vector<int>{2, 1, 3, 4}));
  ASSERT_EQ(p.oroles.size(), 2u);
  EXPECT_EQ(p.oroles[0], (OpponentRole{0, OpponentCriterion::kClosestToShot}));
  EXPECT_EQ(p.oroles[1], (OpponentRole{1, OpponentCriterion::kMostUpfield}));
  ASSERT_EQ(p.roles.size(), 4u);
  // {BB 1100 800}: +y toward the ball's side, origin at the ball, both fixed at the start.
  const Coordinate& bb = rect_end(p.roles[0].tactics[0], 0);
  EXPECT_EQ(bb.origin, Coordinate::Origin::kBall);
  EXPECT_EQ(bb.axis, YAxis::kBallSide);
  EXPECT_FALSE(bb.dynamic);
  EXPECT_TRUE(bb.origin_fixed_at_start);
  EXPECT_DOUBLE_EQ(bb.offset_m.x, 1.1);
  EXPECT_DOUBLE_EQ(bb.offset_m.y, 0.8);
  // `shoot` alone aims; `mark 0` marks from the ball.
  EXPECT_EQ(p.roles[0].tactics[1], (TacticSpec{"shoot", {Keyword{"aim"}}}));
  EXPECT_EQ(p.roles[1].tactics[0], (TacticSpec{"mark", {OpponentRoleRef{0}, Keyword{"ball"}}}));
  // {BBd 1000, 0}: followed every frame; the comma separates like a space.
  const Coordinate& bbd = rect_end(p.roles[2].tactics[0], 0);
  EXPECT_EQ(bbd.origin, Coordinate::Origin::kBall);
  EXPECT_TRUE(bbd.dynamic);
  EXPECT_FALSE(bbd.origin_fixed_at_start);
  EXPECT_DOUBLE_EQ(bbd.offset_m.x, 1.0);
  EXPECT_DOUBLE_EQ(bbd.offset_m.y, 0.0);
}

TEST(PlayDialectTest, DefenseWithReleaseCriteriaAndSideWords) {
  const Play p = load_ok(corpus() / "d_best_shot.ply");
  EXPECT_EQ(p.applicable.size(), 2u);
  EXPECT_EQ(p.done.size(), 2u);
  ASSERT_EQ(p.oroles.size(), 3u);
  EXPECT_EQ(p.oroles[0].criterion, OpponentCriterion::kBestShot);
  EXPECT_EQ(p.oroles[1].criterion, OpponentCriterion::kMostDownfield);
  // {SA -1400 250}: the strong (opponents') side, absolute origin: the paper's {O -1400 250}.
  EXPECT_EQ(p.roles[2].tactics[0], tactic("defend_point {O -1400 250} 0 500"));
  // {OAd ...}: the ball's side when it is out wide, else the opponents', every frame.
  const auto& line = p.roles[3].tactics[0];
  const Coordinate& oad = std::get<Coordinate>(line.params.at(0));
  EXPECT_EQ(oad.axis, YAxis::kBallOrOpponentSide);
  EXPECT_TRUE(oad.dynamic);
  EXPECT_EQ(std::get<Coordinate>(line.params.at(1)), (Coordinate{{}, {-1.4, -0.35}}));
  EXPECT_EQ(p.roles[3].tactics[1], (TacticSpec{"mark", {OpponentRoleRef{2}, Keyword{"ball"}}}));
}

TEST(PlayDialectTest, KickoffPositionsWithoutAnAngle) {
  const Play p = load_ok(corpus() / "k_kickoff_positions.ply");
  EXPECT_TRUE(p.fixed_roles);
  EXPECT_TRUE(p.fixed_role_order.empty());
  EXPECT_FALSE(p.timeout_s.has_value());
  EXPECT_EQ(p.roles[0].tactics[0], tactic("position_for_start {-150 0} 0"));
  EXPECT_EQ(p.roles[1].tactics[0], tactic("position_for_start {S D -300 600} 90"));
  EXPECT_EQ(p.roles[2].tactics[0], tactic("position {-1000 0} 0"));  // G: the team frame's side
  const Coordinate& ab = std::get<Coordinate>(p.roles[3].tactics[0].params.at(0));
  EXPECT_EQ(ab.axis, YAxis::kFixed);
  EXPECT_TRUE(ab.origin_fixed_at_start);
}

TEST(PlayDialectTest, ReleaseAndPaperFormsOfOneMeaningGiveOneSpec) {
  EXPECT_EQ(tactic("position {ABd 100 0} 0"), tactic("position {B 100 0} 0"));
  EXPECT_EQ(tactic("position {BA 0 600} 0"), tactic("position {S 0 600} 0"));
  EXPECT_EQ(tactic("position {Bd 0 600} 0"), tactic("position {S D 0 600} 0"));
  EXPECT_EQ(tactic("position {AA 0 600} 0"), tactic("position {0 600} 0"));
  EXPECT_EQ(tactic("position {100, 0} 0"), tactic("position {100 0} 0"));
  // The release reads the number straight after its letters.
  EXPECT_EQ(tactic("position {BB-300 600} 0"), tactic("position {BB -300 600} 0"));
  EXPECT_EQ(tactic("position {Bd100,0}"), tactic("position {S D 100 0} 0"));
  EXPECT_EQ(tactic("mark 0"), tactic("mark 0 ball"));
  EXPECT_EQ(tactic("shoot"), tactic("shoot A"));
  EXPECT_EQ(tactic("success"), tactic("stop"));
  EXPECT_EQ(tactic("complete"), tactic("stop"));
  EXPECT_EQ(tactic("dribble_to_position {0 0}"), tactic("dribble_to_position {0 0} 0"));
  // A single letter keeps the paper's meaning: {B x y} is ball-relative, not the release's side.
  EXPECT_EQ(std::get<Coordinate>(tactic("position {B 1 2} 0").params[0]).origin,
            Coordinate::Origin::kBall);
  // The canonical text keeps the release's word where the paper has none.
  EXPECT_EQ(to_string(tactic("position {BB 100 -50}")), "position {BB 100 -50} 0");
  EXPECT_EQ(to_string(tactic("position {OAd 1 2}")), "position {OAd 1 2} 0");
  EXPECT_EQ(to_string(tactic("position {SB 1 2}")), "position {SB 1 2} 0");
}

TEST(PlayDialectTest, BallWordsWithoutDFixTheOriginWhenTheTacticStarts) {
  world::Belief b;
  b.ball.pos_m = {0.5, -0.2};
  const TacticSpec fixed = tactics::bind_sides(tactic("position {BB 100 200}"), b);
  const TacticSpec dynamic = tactics::bind_sides(tactic("position {BBd 100 200}"), b);
  b.ball.pos_m = {-0.5, 0.3};  // the ball moves after the tactic started
  // Fixed: where the ball was, its side then (-1): (0.5 + 0.1, -0.2 - 0.2).
  const sim::wire::Vec2 f = std::get<Coordinate>(fixed.params[0]).resolve(b);
  EXPECT_NEAR(f.x, 0.6, 1e-12);
  EXPECT_NEAR(f.y, -0.4, 1e-12);
  // Dynamic: the ball now, its side now (+1).
  const sim::wire::Vec2 d = std::get<Coordinate>(dynamic.params[0]).resolve(b);
  EXPECT_NEAR(d.x, -0.4, 1e-12);
  EXPECT_NEAR(d.y, 0.5, 1e-12);
}

TEST(PlayDialectTest, BallOrStrongSideFollowsAWideBallElseTheOpponents) {
  world::Belief b;  // goal 0.7 m wide: the ball decides beyond |y| = 0.35
  for (const sim::wire::Vec2 p : {sim::wire::Vec2{0.0, -0.4}, sim::wire::Vec2{0.5, -0.6}}) {
    world::Opponent o;
    o.pos_m = p;
    b.opponents.push_back(o);
  }
  Coordinate c;
  c.axis = YAxis::kBallOrOpponentSide;
  b.ball.pos_m = {0.0, 0.5};
  EXPECT_EQ(c.side(b), 1);
  b.ball.pos_m = {0.0, 0.2};
  EXPECT_EQ(c.side(b), -1);
}

TEST(PlayDialectTest, EveryPlayRoundTripsThroughTheCanonicalText) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(corpus()))
    if (e.path().extension() == ".ply") files.push_back(e.path());
  EXPECT_GE(files.size(), 3u);
  for (const auto& e :
       fs::recursive_directory_iterator(fs::path(STP_ARENA_SOURCE_DIR) / "playbooks"))
    if (e.path().extension() == ".play" || e.path().extension() == ".ply")
      files.push_back(e.path());
  for (const fs::path& f : files) {
    const Play p = load_ok(f);
    const std::string text = to_text(p);
    const PlayParse again = parse_play(text, f.string());
    ASSERT_TRUE(again.play.has_value()) << f << "\n" << text << again.errors.front().what();
    EXPECT_EQ(*again.play, p) << f << "\n" << text;
    EXPECT_EQ(to_text(*again.play), text) << f;
  }
}

TEST(PlayDialectTest, MalformedDialectPlaysNameLineAndColumn) {
  const std::string head = "PLAY p\nAPPLICABLE offense\n";
  const std::string role1 = "ROLE 1\n  shoot\n  none\n";
  const std::string two_roles = role1 + "ROLE 2\n  mark 0\n  none\n";
  EXPECT_EQ(first_error(head + "OROLE 0 best_shot\nFIXEDROLES 1 2 7\n" + two_roles),
            "t.ply:4:16: 'FIXEDROLES' names role 7, but no ROLE 7 defines it");
  EXPECT_EQ(first_error(head + "FIXEDROLES 1 two\n" + role1),
            "t.ply:3:14: FIXEDROLES expects role numbers 1-9, found 'two'");
  EXPECT_EQ(first_error(head + "FIXEDROLES 1 1\n" + role1),
            "t.ply:3:14: role 1 given twice in FIXEDROLES");
  EXPECT_EQ(first_error(head + "TIMEOUT -1\n" + role1),
            "t.ply:3:9: TIMEOUT expects a number of seconds >= 0 (0: no timeout), found '-1'");
  EXPECT_EQ(first_error(head + "OROLE 0 best_shots\n" + role1).substr(0, 55),
            "t.ply:3:9: unknown opponent criterion 'best_shots' (exp");
  // The release's one-parameter mark still needs its OROLE.
  EXPECT_EQ(first_error(head + two_roles),
            "t.ply:7:8: 'mark' names opponent role 0, but no OROLE 0 defines it");
  EXPECT_EQ(first_error(head + "ROLE 1\n  position_for_start { BX 0 0 }\n  none\n"),
            "t.ply:4:24: expected the coordinate's x in millimetres, found 'BX'");
  EXPECT_EQ(first_error(head + "ROLE 1\n  position_for_start { BBd 0 }\n  none\n"),
            "t.ply:4:30: expected the coordinate's y in millimetres, found '}'");
  EXPECT_EQ(first_error("# no roles\n\nPLAY p\nAPPLICABLE offense\nTIMEOUT 0\n"),
            "t.ply:3:1: play 'p' has no ROLE");
  EXPECT_EQ(first_error("PLAY p\nTIMEOUT 0\n" + role1),
            "t.ply:1:1: play 'p' has no APPLICABLE line");
}

TEST(PlayDialectTest, PlaybookOfStemsWithCommentedOutLines) {
  const PlaybookParse p = load_playbook(corpus() / "dialect.plb");
  for (const ParseError& e : p.errors) ADD_FAILURE() << e.what();
  ASSERT_TRUE(p.playbook.has_value());
  ASSERT_EQ(p.playbook->entries.size(), 3u);
  EXPECT_EQ(p.playbook->entries[0].play.name, "corner_dribble_fixed");
  EXPECT_EQ(p.playbook->entries[1].weight, 0.5);
  EXPECT_EQ(p.playbook->entries[2].play.name, "our_kickoff_positions");
}

TEST(PlayDialectTest, PlaybookLineNamingAMissingPlayIsAnErrorAndTheRestIsChecked) {
  const fs::path dir = fs::temp_directory_path() / "stp_play_dialect_test";
  fs::create_directories(dir);
  std::ofstream(dir / "good.ply") << "PLAY good\nAPPLICABLE offense\nROLE 1\n  shoot\n  none\n";
  std::ofstream(dir / "bad.ply") << "PLAY bad\nAPPLICABLE offense\nROLE 1\n  shot\n  none\n";
  std::ofstream(dir / "book.plb") << "1\tgood\n# 1\tgone_too\n1\tgone\n2\tbad\n";
  const PlaybookParse p = load_playbook(dir / "book.plb");
  EXPECT_FALSE(p.playbook.has_value());
  ASSERT_EQ(p.errors.size(), 2u);
  EXPECT_EQ(p.errors[0].file, (dir / "book.plb").string());
  EXPECT_EQ(p.errors[0].line, 3);
  EXPECT_EQ(p.errors[0].column, 3);
  EXPECT_NE(p.errors[0].message.find("no play named 'gone'"), std::string::npos);
  EXPECT_NE(p.errors[0].message.find("nor a play file 'gone.ply'"), std::string::npos);
  // The play after it was still read, and its error is its own file's.
  EXPECT_EQ(p.errors[1].what(),
            (dir / "bad.ply").string() + ":4:3: unknown tactic 'shot' (did you mean 'shoot'?)");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace stp::plays
