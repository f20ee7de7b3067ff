// The play-language parser (paper, section 5.2; DESIGN.md section 6). A play file holds one
// play; keywords are case-insensitive; `#` starts a comment; blank lines, tabs and spaces are
// free. The directives:
//
//   PLAY <name ...>                  the rest of the line is the name (first directive, once)
//   APPLICABLE <literal> ...         a conjunction; several lines are a disjunction (DNF)
//   DONE <result> <literal> ...      result: succeeded | completed | aborted | failed
//   TIMEOUT <seconds>                0: never times out (CMDragons'02)
//   FIXEDROLES [<role> ...]          role numbers after it: CMDragons'02
//   OROLE <n> <criterion>            closest_to_ball | closest_to_our_goal | closest_to_their_goal
//                                    | best_shot | closest_to_shot | most_upfield | most_downfield
//                                    | goalie | best_pass
//   ROLE <n>                         then one tactic per line (Table 2), ended by `none`
//
// Both the paper's form and the CMDragons'02 release's (`.ply` files) are read, with no flag;
// docs/play-language.md has both side by side and where they differ.
//
// A literal is a predicate of Table 6, `!` for negation, with its parameter after it when it
// takes one, optionally in braces: `ball_x_gt 500`, `{ball_x_gt 500}`, `!{ball_x_gt 500}`.
// Distances in plays are millimetres; the parser converts them to metres.
//
// Every error names the file, line and column, what was found and what was expected (a whole-play
// error, such as a play with no ROLE, points at its PLAY line); a role number that no ROLE or
// OROLE defines is an error where it is written. Whatever
// the bytes, the parser returns (a NUL, an overlong line or invalid UTF-8 is an error, never a
// crash or a hang).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "stp/plays/play.h"

namespace stp::plays {

struct ParseError {
  std::string file;
  int line = 0;    // 1-based; 0 for a file that could not be read
  int column = 0;  // 1-based; 0 when the whole line or file is meant
  std::string message;
  // "file:line:column: message" (line and column left out when 0).
  std::string what() const;
};

struct PlayParse {
  std::optional<Play> play;
  std::vector<ParseError> errors;  // empty exactly when play is set
};

// `file` is used in messages only.
PlayParse parse_play(std::string_view text, std::string_view file);
PlayParse load_play(const std::filesystem::path& path);

// The play in canonical form (upper-case keywords, canonical tactic lines, millimetres); parsing
// it gives the same Play.
std::string to_text(const Play& play);

// A literal as the play language writes it (`!ball_x_gt 500`).
std::string to_text(const Literal& literal);

}  // namespace stp::plays
