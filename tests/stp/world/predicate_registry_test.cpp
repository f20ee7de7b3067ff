// The predicate names of the play language (stp/world/predicate_registry.cpp): every Table 6
// predicate by its canonical name with its arity and parameter kind, the paper's other
// spellings, case, and names that are no predicate.
#include "stp/world/predicate_registry.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace stp::world {
namespace {

TEST(PredicateRegistryTest, EveryTable6PredicateHasItsCanonicalName) {
  const std::vector<std::string_view> table6 = {"offense",
                                                "defense",
                                                "their_ball",
                                                "our_ball",
                                                "loose_ball",
                                                "ball_their_side",
                                                "ball_our_side",
                                                "ball_midfield",
                                                "ball_in_our_corner",
                                                "ball_in_their_corner",
                                                "nopponents_our_side",
                                                "our_kickoff",
                                                "their_kickoff",
                                                "our_freekick",
                                                "their_freekick",
                                                "our_penalty",
                                                "their_penalty",
                                                "ball_x_gt",
                                                "ball_x_lt",
                                                "ball_absy_gt",
                                                "ball_absy_lt"};
  EXPECT_EQ(predicate_names(), table6);
  for (std::string_view name : table6) {
    const std::optional<PredicateSpec> s = find_predicate(name);
    ASSERT_TRUE(s.has_value()) << name;
    EXPECT_EQ(s->name, name);
    EXPECT_EQ(predicate_spec(s->id), *s);
  }
}

TEST(PredicateRegistryTest, ParametersHaveTheirArityAndKind) {
  EXPECT_EQ(find_predicate("offense")->arity, 0);
  EXPECT_EQ(find_predicate("offense")->param, ParamKind::kNone);
  EXPECT_EQ(find_predicate("ball_x_gt")->arity, 1);
  EXPECT_EQ(find_predicate("ball_x_gt")->param, ParamKind::kDistance);
  EXPECT_EQ(find_predicate("ball_absy_lt")->param, ParamKind::kDistance);
  EXPECT_EQ(find_predicate("nopponents_our_side")->arity, 1);
  EXPECT_EQ(find_predicate("nopponents_our_side")->param, ParamKind::kCount);
  const auto with_args = std::count_if(predicate_specs().begin(), predicate_specs().end(),
                                       [](const PredicateSpec& s) { return s.arity == 1; });
  EXPECT_EQ(with_args, 5);
}

TEST(PredicateRegistryTest, ThePapersOtherSpellingsResolve) {
  // Table 6 prints dots for underscores; Table 7 drops the "ball_" of the corners.
  EXPECT_EQ(find_predicate("ball.their.side")->id, PredicateId::kBallTheirSide);
  EXPECT_EQ(find_predicate("ball.x.gt")->id, PredicateId::kBallXGt);
  EXPECT_EQ(find_predicate("nopponents.our.side")->id, PredicateId::kNOpponentsOurSide);
  EXPECT_EQ(find_predicate("ball.in.our.corner")->id, PredicateId::kBallInOurCorner);
  EXPECT_EQ(find_predicate("in_their_corner")->id, PredicateId::kBallInTheirCorner);
  EXPECT_EQ(find_predicate("in_our_corner")->id, PredicateId::kBallInOurCorner);
  EXPECT_EQ(find_predicate("in.their.corner")->id, PredicateId::kBallInTheirCorner);
  // An alias gives the canonical spec.
  EXPECT_EQ(find_predicate("in_their_corner")->name, "ball_in_their_corner");
}

TEST(PredicateRegistryTest, CaseDoesNotMatter) {
  EXPECT_EQ(find_predicate("Offense")->id, PredicateId::kOffense);
  EXPECT_EQ(find_predicate("BALL_X_LT")->id, PredicateId::kBallXLt);
  EXPECT_EQ(find_predicate("In.Their.Corner")->id, PredicateId::kBallInTheirCorner);
}

TEST(PredicateRegistryTest, UnknownNamesGiveNothing) {
  EXPECT_FALSE(find_predicate("").has_value());
  EXPECT_FALSE(find_predicate("offence").has_value());
  EXPECT_FALSE(find_predicate("ball_on_front").has_value());  // a skill's, not a play's
  EXPECT_FALSE(find_predicate("ball_x_gt 500").has_value());  // the parser splits the argument
  EXPECT_FALSE(find_predicate("!offense").has_value());       // and the negation
}

TEST(PredicateRegistryTest, DescribeShowsTheArgumentInItsUnit) {
  EXPECT_EQ(describe({PredicateId::kOffense, 0}), "offense");
  EXPECT_EQ(describe({PredicateId::kBallXGt, 0.5}), "ball_x_gt 0.5");
  EXPECT_EQ(describe({PredicateId::kBallAbsYLt, -0.25}), "ball_absy_lt -0.25");
  EXPECT_EQ(describe({PredicateId::kNOpponentsOurSide, 2}), "nopponents_our_side 2");
}

}  // namespace
}  // namespace stp::world
