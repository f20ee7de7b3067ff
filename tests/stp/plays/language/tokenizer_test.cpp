// Tests for the play language's tokenizer (stp/plays/language/tokenizer.h): braces are tokens,
// columns are 1-based in the whole line, and the two rule sets of directives and tactic lines.
#include "stp/plays/language/tokenizer.h"

#include <gtest/gtest.h>

namespace stp::plays {
namespace {

std::vector<std::string> texts(const std::vector<Token>& tokens) {
  std::vector<std::string> out;
  for (const Token& t : tokens) out.push_back(t.text);
  return out;
}

TEST(TokenizerTest, BracesAreTokensAndColumnsCountFromTheLineStart) {
  const std::vector<Token> t = tokenize("ROLE 1 {R{B 10 -5}}", 5, {});
  EXPECT_EQ(texts(t), (std::vector<std::string>{"1", "{", "R", "{", "B", "10", "-5", "}", "}"}));
  EXPECT_EQ(t.front().column, 6);
  EXPECT_EQ(t[2].column, 9);
}

TEST(TokenizerTest, DirectivesSplitALeadingBangAndKeepCommas) {
  const TokenRules rules{.bang_is_token = true};
  EXPECT_EQ(
      texts(tokenize("APPLICABLE !{ball_x_gt 500} a!b x,y", 0, rules)),
      (std::vector<std::string>{"APPLICABLE", "!", "{", "ball_x_gt", "500", "}", "a!b", "x,y"}));
}

TEST(TokenizerTest, TacticLinesTakeACommaForABlank) {
  const TokenRules rules{.comma_is_blank = true};
  EXPECT_EQ(
      texts(tokenize("position_for_pass { R { 800, -600 } !x", 0, rules)),
      (std::vector<std::string>{"position_for_pass", "{", "R", "{", "800", "-600", "}", "!x"}));
}

TEST(TokenizerTest, NumbersAreFiniteDecimalsAndIntegersWhole) {
  double v = 0.0;
  EXPECT_TRUE(parse_number("+12.5", v));
  EXPECT_EQ(v, 12.5);
  EXPECT_FALSE(parse_number("12mm", v));
  EXPECT_FALSE(parse_number("inf", v));
  int n = 0;
  EXPECT_TRUE(parse_int("-3", n));
  EXPECT_EQ(n, -3);
  EXPECT_FALSE(parse_int("2.5", n));
  EXPECT_FALSE(parse_int("2000000", n));
}

}  // namespace
}  // namespace stp::plays
