// Tests for the tactic-line parser (stp/plays/language/tactic_line.h): the paper's own tactic lines
// (Tables 5, 7, 8) parse to typed SI values, canonical printing round-trips, and bad lines give
// the right column and message.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "stp/plays/language/tactic_line.h"
#include "stp/tactics/tactic_registry.h"

namespace stp::plays {
namespace {

using namespace stp::tactics;

TacticSpec parse_ok(std::string_view line) {
  TacticParse p = parse_tactic_line(line);
  EXPECT_TRUE(p.spec.has_value()) << line << ": " << (p.error ? p.error->message : "");
  EXPECT_FALSE(p.error.has_value());
  return p.spec.value_or(TacticSpec{});
}

TacticParseError parse_error(std::string_view line) {
  TacticParse p = parse_tactic_line(line);
  EXPECT_FALSE(p.spec.has_value()) << line;
  return p.error.value_or(TacticParseError{0, "no error"});
}

TEST(TacticLineTest, DefendPointFromTable5InMetres) {
  const TacticSpec s = parse_ok("defend_point {-1400 250} 0 700");
  EXPECT_EQ(s.name, "defend_point");
  ASSERT_EQ(s.params.size(), 3u);
  const Coordinate c = std::get<Coordinate>(s.params[0]);
  EXPECT_EQ(c.origin, Coordinate::Origin::kAbsolute);
  EXPECT_DOUBLE_EQ(c.offset_m.x, -1.4);
  EXPECT_DOUBLE_EQ(c.offset_m.y, 0.25);
  EXPECT_DOUBLE_EQ(std::get<double>(s.params[1]), 0.0);
  EXPECT_DOUBLE_EQ(std::get<double>(s.params[2]), 0.7);
}

TEST(TacticLineTest, BallRelativeCoordinatesOfTable5) {
  const TacticSpec s = parse_ok("defend_lane {B 0 -200} {B 1175 -200}");
  const Coordinate b = std::get<Coordinate>(s.params[1]);
  EXPECT_EQ(b.origin, Coordinate::Origin::kBall);
  EXPECT_DOUBLE_EQ(b.offset_m.x, 1.175);
  EXPECT_DOUBLE_EQ(b.offset_m.y, -0.2);
}

TEST(TacticLineTest, RegionWithSpacesInsideBracesOfTable7) {
  const TacticSpec s = parse_ok("dribble_to_shoot { R { B 1100 800 } { B 700 800 } 300 }");
  const Region r = std::get<Region>(s.params[0]);
  const RectArea rect = std::get<RectArea>(r.shape);
  EXPECT_EQ(rect.a.origin, Coordinate::Origin::kBall);
  EXPECT_DOUBLE_EQ(rect.a.offset_m.x, 1.1);
  EXPECT_DOUBLE_EQ(rect.b.offset_m.x, 0.7);
  EXPECT_DOUBLE_EQ(rect.width_m, 0.3);
}

TEST(TacticLineTest, CircleRegion) {
  const TacticSpec s = parse_ok("position_for_loose_ball {C {500 -300} 250}");
  const CircleArea c = std::get<CircleArea>(std::get<Region>(s.params[0]).shape);
  EXPECT_DOUBLE_EQ(c.centre.offset_m.x, 0.5);
  EXPECT_DOUBLE_EQ(c.radius_m, 0.25);
}

TEST(TacticLineTest, ShootModesAndBothSpellingsOfMark) {
  EXPECT_EQ(std::get<Keyword>(parse_ok("shoot A").params[0]).word, "aim");
  EXPECT_EQ(std::get<Keyword>(parse_ok("shoot Noaim").params[0]).word, "noaim");
  const TacticSpec d = parse_ok("shoot Deflect 3");
  EXPECT_EQ(std::get<Keyword>(d.params[0]).word, "deflect");
  EXPECT_EQ(std::get<RoleRef>(d.params[1]).role, 3);
  EXPECT_EQ(parse_ok("shoot D 1"), (TacticSpec{"shoot", {Keyword{"deflect"}, RoleRef{1}}}));
  // Table 8 writes from_shot, Table 2 lists shot.
  EXPECT_EQ(parse_ok("mark 0 from_shot"), parse_ok("mark 0 shot"));
  EXPECT_EQ(std::get<OpponentRoleRef>(parse_ok("mark 2 ball").params[0]).orole, 2);
}

TEST(TacticLineTest, AnglesInDegreesAndSpeedsInMillimetres) {
  const TacticSpec p = parse_ok("position {0 -500} 90");
  EXPECT_NEAR(std::get<double>(p.params[1]), std::numbers::pi / 2, 1e-12);
  const TacticSpec v = parse_ok("velocity 500 0 -180");
  EXPECT_DOUBLE_EQ(std::get<double>(v.params[0]), 0.5);
  EXPECT_NEAR(std::get<double>(v.params[2]), -std::numbers::pi, 1e-12);
  EXPECT_DOUBLE_EQ(std::get<double>(parse_ok("block 320 900 -1").params[2]), -1.0);
}

TEST(TacticLineTest, OptionalParametersAndCase) {
  EXPECT_TRUE(parse_ok("steal").params.empty());
  EXPECT_EQ(parse_ok("steal {1400 0}").params.size(), 1u);
  EXPECT_EQ(parse_ok("GOALIE").name, "goalie");
  EXPECT_EQ(parse_ok("\tpass   3  ").params.size(), 1u);
}

TEST(TacticLineTest, CanonicalFormRoundTrips) {
  for (const char* line :
       {"shoot A", "shoot D 2", "defend_point {-1400 250} 0 700",
        "defend_lane {B 0 -200} {B 1175 -200}", "dribble_to_shoot {R {B 1100 800} {B 700 800} 300}",
        "mark 0 shot", "block 320 900 -1", "velocity 100 -50 30", "position {123.5 -7} 45",
        "position_for_pass {C {1000 0} 500}", "goalie"}) {
    const TacticSpec s = parse_ok(line);
    EXPECT_EQ(to_string(s), line);
    EXPECT_EQ(parse_ok(to_string(s)), s) << line;
  }
}

TEST(TacticLineTest, UnknownTacticSuggestsTheNearestName) {
  const TacticParseError e = parse_error("  defend_lien {0 0} {1 1}");
  EXPECT_EQ(e.column, 3);
  EXPECT_EQ(e.message, "unknown tactic 'defend_lien' (did you mean 'defend_line'?)");
}

TEST(TacticLineTest, MissingAndExtraParametersNameTheColumn) {
  const TacticParseError missing = parse_error("defend_point {-1400 250} 0");
  EXPECT_EQ(missing.column, 27);
  EXPECT_EQ(missing.message,
            "'defend_point' expects 3 parameter(s); missing a distance in millimetres");
  const TacticParseError extra = parse_error("goalie 3");
  EXPECT_EQ(extra.column, 8);
  EXPECT_EQ(extra.message, "unexpected '3' after the parameters of 'goalie'");
}

TEST(TacticLineTest, WrongTypesNameWhatWasExpected) {
  EXPECT_EQ(parse_error("pass A").message, "expected a role number, found 'A'");
  EXPECT_EQ(parse_error("shoot X").message,
            "expected A, N or D <role> (Aim, Noaim, Deflect), found 'X'");
  const TacticParseError coord = parse_error("position {0 x} 0");
  EXPECT_EQ(coord.column, 13);
  EXPECT_EQ(coord.message, "expected the coordinate's y in millimetres, found 'x'");
  EXPECT_EQ(parse_error("position {0 0 0").message,
            "expected '}' to close the coordinate, found '0'");
  EXPECT_EQ(parse_error("dribble_to_region {Q {0 0} 1}").message,
            "expected R (rectangle) or C (circle) after '{', found 'Q'");
  EXPECT_EQ(parse_error("block 300 900 2").message, "expected a side preference of -1, 0 or 1");
  EXPECT_EQ(parse_error("mark 0 everything").message,
            "expected ball, our_goal, their_goal or shot, found 'everything'");
  EXPECT_EQ(parse_error("").message, "expected a tactic, found nothing");
  EXPECT_EQ(parse_error("position {0 0} nan").message, "expected an angle in degrees, found 'nan'");
}

TEST(TacticLineTest, TableTwoNamesInOrder) {
  const auto names = tactic_names();
  // Table 2's 28, then the arena's additions (defend_zone, docs/play-language.md).
  ASSERT_EQ(names.size(), 29u);
  EXPECT_EQ(names.front(), "shoot");
  EXPECT_EQ(names[27], "position");
  EXPECT_EQ(names.back(), "defend_zone");
}

TEST(TacticLineTest, SideLettersOfSection523) {
  const Coordinate s = std::get<Coordinate>(parse_ok("position {S 0 300} 0").params[0]);
  EXPECT_EQ(s.axis, YAxis::kBallSide);
  EXPECT_FALSE(s.dynamic);
  const Coordinate c = std::get<Coordinate>(parse_ok("position {B o s D 0 300} 0").params[0]);
  EXPECT_EQ(c.origin, Coordinate::Origin::kBall);
  EXPECT_EQ(c.axis, YAxis::kCombined);
  EXPECT_TRUE(c.dynamic);
  EXPECT_EQ(to_string(parse_ok("position {B o s D 0 300} 0")), "position {B S O D 0 300} 0");
  EXPECT_EQ(parse_error("position {S S 0 0} 0").message, "coordinate letter 'S' given twice");
  EXPECT_EQ(parse_error("position {A B 0 0} 0").message,
            "a coordinate is either absolute (A) or ball-relative (B)");
}

TEST(TacticLineTest, SideDependentCoordinatesResolveAndBind) {
  world::Belief b;
  b.ball.pos_m = {0.2, -0.5};
  for (const Vec2 p : {Vec2{0.0, 0.4}, Vec2{0.5, 0.6}}) {
    world::Opponent o;
    o.pos_m = p;
    b.opponents.push_back(o);
  }
  Coordinate ball_side;
  ball_side.offset_m = {1.0, 0.3};
  ball_side.axis = YAxis::kBallSide;
  EXPECT_DOUBLE_EQ(ball_side.resolve(b).y, -0.3);
  Coordinate opp_side;
  opp_side.offset_m = {1.0, 0.3};
  opp_side.axis = YAxis::kOpponentSide;
  EXPECT_DOUBLE_EQ(opp_side.resolve(b).y, 0.3);
  // Ball side -1 plus opponents' side +1: a tie, the ball's side wins.
  Coordinate combined;
  combined.offset_m = {1.0, 0.3};
  combined.axis = YAxis::kCombined;
  EXPECT_DOUBLE_EQ(combined.resolve(b).y, -0.3);
  // Bound once, the side no longer follows the ball; a dynamic one does.
  const Coordinate fixed = ball_side.bound(b);
  Coordinate dynamic = ball_side;
  dynamic.dynamic = true;
  const Coordinate still_dynamic = dynamic.bound(b);
  b.ball.pos_m.y = 0.5;
  EXPECT_DOUBLE_EQ(fixed.resolve(b).y, -0.3);
  EXPECT_DOUBLE_EQ(still_dynamic.resolve(b).y, 0.3);
}

}  // namespace
}  // namespace stp::plays
