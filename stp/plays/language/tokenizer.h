// The play language's one tokenizer (paper, section 5.2; docs/play-language.md): a line into
// words with their 1-based columns, `{` and `}` as tokens of their own, and the numbers a word
// may spell. Play directives also split off a leading `!` (negation); tactic lines also take a
// comma for a blank (CMDragons'02 writes `{ 900, 500 }`).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace stp::plays {

struct Token {
  std::string text;
  int column = 1;  // 1-based, in the line given to tokenize
};

struct TokenRules {
  bool comma_is_blank = false;  // tactic lines
  bool bang_is_token = false;   // directives: `!` at the start of a word is a token
};

// The tokens of `line` from index `from` on; blanks are space, tab and carriage return.
std::vector<Token> tokenize(std::string_view line, std::size_t from, TokenRules rules);
// A finite decimal number, an optional leading `+`, nothing else.
bool parse_number(std::string_view text, double& out);
// A whole number of at most a million in magnitude, as parse_number spells it.
bool parse_int(std::string_view text, int& out);

}  // namespace stp::plays
