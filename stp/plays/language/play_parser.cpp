// The play-language parser; see play_parser.h. The file is read line by line; a line outside a
// role is a directive, a line inside a role is a tactic (tactic_line.h) or `none`. Errors
// are collected (up to kMaxErrors) and parsing goes on at the next line, so one run reports
// most of a file's mistakes.
#include "stp/plays/language/play_parser.h"

#include "stp/plays/language/spelling.h"
#include "stp/plays/language/tactic_line.h"
#include "stp/plays/language/tokenizer.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <variant>

#include "sim/wire/input_file.h"

namespace stp::plays {

namespace {

constexpr std::size_t kMaxLine = 4096;
constexpr std::size_t kMaxErrors = 20;

constexpr std::array<std::string_view, 7> kKeywords = {
    "PLAY", "APPLICABLE", "DONE", "TIMEOUT", "FIXEDROLES", "OROLE", "ROLE"};

constexpr std::array<OpponentCriterion, 9> kCriteria = {
    OpponentCriterion::kClosestToBall,      OpponentCriterion::kClosestToOurGoal,
    OpponentCriterion::kClosestToTheirGoal, OpponentCriterion::kBestShot,
    OpponentCriterion::kClosestToShot,      OpponentCriterion::kMostUpfield,
    OpponentCriterion::kMostDownfield,      OpponentCriterion::kGoalie,
    OpponentCriterion::kBestPass,
};

std::string criterion_list() {
  std::string out;
  for (std::size_t i = 0; i < kCriteria.size(); ++i) {
    if (i > 0) out += i + 1 == kCriteria.size() ? " or " : ", ";
    out += to_string(kCriteria[i]);
  }
  return out;
}

// The state of one parse: the play being built, the role being read, the errors so far.
class Parser {
 public:
  explicit Parser(std::string_view file) : file_(file) {}

  void line(std::string_view text, int number);
  PlayParse finish(int last_line);

 private:
  void error(int line, int column, std::string message) {
    if (errors_.size() < kMaxErrors) errors_.push_back({file_, line, column, std::move(message)});
  }
  void directive(const std::vector<Token>& tokens, std::string_view text, int line);
  void tactic(std::string_view text, std::size_t start, int line);
  std::optional<Conjunction> literals(const std::vector<Token>& tokens, std::size_t from, int line,
                                      int end_column);
  std::optional<Literal> literal(const std::vector<Token>& tokens, std::size_t& i, int line,
                                 int end_column);
  bool argument(const world::PredicateSpec& spec, const std::vector<Token>& tokens, std::size_t& i,
                int line, int end_column, Literal& out);
  void close_role_if_open(int line, const char* before);
  void check_references();

  std::string file_;
  Play play_;
  bool have_name_ = false;
  bool have_timeout_ = false;
  int play_line_ = 1;
  std::optional<std::size_t> open_role_;  // index into play_.roles
  int open_role_line_ = 0;
  bool role_had_error_ = false;  // a bad tactic line: "has no tactic" would only repeat it
  // Every teammate or opponent role a tactic names, where it is written, checked against the
  // ROLE and OROLE lines once the whole file is read (a role may be defined after its use).
  struct Reference {
    bool opponent = false;  // OpponentRoleRef (an OROLE), else RoleRef (a ROLE)
    int number = 0;
    int line = 0;
    int column = 0;
    std::string tactic;
  };
  std::vector<Reference> references_;
  std::vector<ParseError> errors_;
};

void Parser::close_role_if_open(int line, const char* before) {
  if (!open_role_) return;
  error(line, 1,
        "ROLE " + std::to_string(play_.roles[*open_role_].number) + " (line " +
            std::to_string(open_role_line_) + ") is not ended by 'none' before " + before);
  open_role_.reset();
}

void Parser::line(std::string_view raw, int number) {
  // Bytes: a play file is ASCII text; a comment may hold anything but NUL.
  std::string_view text = raw;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(raw[i]);
    if (c == '#') {
      text = raw.substr(0, i);
      break;
    }
    if (c == 0 || c >= 0x80 || (c < 0x20 && c != '\t' && c != '\r')) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02X", c);
      error(number, static_cast<int>(i) + 1,
            std::string("unexpected byte ") + hex + " (a play file is ASCII text)");
      return;
    }
  }
  if (raw.find('\0') != std::string_view::npos) {
    error(number, static_cast<int>(raw.find('\0')) + 1, "unexpected byte 0x00 in a comment");
    return;
  }
  const std::vector<Token> tokens = tokenize(text, 0, TokenRules{.bang_is_token = true});
  if (tokens.empty()) return;
  const std::string head = to_upper(tokens.front().text);
  if (open_role_) {
    if (to_lower(tokens.front().text) == "none") {
      if (tokens.size() > 1)
        error(number, tokens[1].column, "unexpected '" + tokens[1].text + "' after 'none'");
      if (play_.roles[*open_role_].tactics.empty() && !role_had_error_)
        error(number, tokens.front().column,
              "ROLE " + std::to_string(play_.roles[*open_role_].number) + " has no tactic");
      open_role_.reset();
      return;
    }
    if (std::find(kKeywords.begin(), kKeywords.end(), head) == kKeywords.end()) {
      tactic(text, static_cast<std::size_t>(tokens.front().column - 1), number);
      return;
    }
    close_role_if_open(number, head.c_str());
  }
  directive(tokens, text, number);
}

void Parser::tactic(std::string_view text, std::size_t start, int line) {
  std::string_view body = text.substr(start);
  while (!body.empty() && (body.back() == ' ' || body.back() == '\t' || body.back() == '\r'))
    body.remove_suffix(1);
  const TacticParse p = parse_tactic_line(body);
  if (p.error) {
    error(line, static_cast<int>(start) + p.error->column, p.error->message);
    role_had_error_ = true;
    return;
  }
  const std::vector<int> columns = role_reference_columns(body);
  std::size_t k = 0;
  for (const tactics::TacticParam& param : p.spec->params) {
    const auto* role = std::get_if<tactics::RoleRef>(&param);
    const auto* orole = std::get_if<tactics::OpponentRoleRef>(&param);
    if (role == nullptr && orole == nullptr) continue;
    const int column = k < columns.size() ? columns[k] : 1;
    ++k;
    references_.push_back({orole != nullptr, role != nullptr ? role->role : orole->orole, line,
                           static_cast<int>(start) + column, p.spec->name});
  }
  play_.roles[*open_role_].tactics.push_back(*p.spec);
}

void Parser::check_references() {
  for (const Reference& r : references_) {
    if (r.opponent) {
      const bool defined = std::any_of(play_.oroles.begin(), play_.oroles.end(),
                                       [&](const OpponentRole& o) { return o.index == r.number; });
      if (!defined)
        error(r.line, r.column,
              "'" + r.tactic + "' names opponent role " + std::to_string(r.number) +
                  ", but no OROLE " + std::to_string(r.number) + " defines it");
    } else {
      const bool defined = std::any_of(play_.roles.begin(), play_.roles.end(),
                                       [&](const Role& o) { return o.number == r.number; });
      if (!defined)
        error(r.line, r.column,
              "'" + r.tactic + "' names role " + std::to_string(r.number) + ", but no ROLE " +
                  std::to_string(r.number) + " defines it");
    }
  }
}

bool Parser::argument(const world::PredicateSpec& spec, const std::vector<Token>& tokens,
                      std::size_t& i, int line, int end_column, Literal& out) {
  if (spec.arity == 0) return true;
  const char* what =
      spec.param == world::ParamKind::kCount ? "a whole number" : "a distance in millimetres";
  if (i >= tokens.size() || tokens[i].text == "}" || tokens[i].text == "{" ||
      tokens[i].text == "!") {
    const int col = i < tokens.size() ? tokens[i].column : end_column;
    const std::string found =
        i < tokens.size() ? "'" + tokens[i].text + "'" : "the end of the line";
    error(line, col,
          "predicate '" + std::string(spec.name) + "' expects " + what + ", found " + found);
    return false;
  }
  const Token& t = tokens[i++];
  if (spec.param == world::ParamKind::kCount) {
    int n = 0;
    if (!parse_int(t.text, n) || n < 0) {
      error(line, t.column,
            "predicate '" + std::string(spec.name) + "' expects a whole number, found '" + t.text +
                "'");
      return false;
    }
    out.call.arg = n;
    return true;
  }
  double mm = 0.0;
  if (!parse_number(t.text, mm)) {
    error(line, t.column,
          "predicate '" + std::string(spec.name) + "' expects a distance in millimetres, found '" +
              t.text + "'");
    return false;
  }
  out.call.arg = mm / 1000.0;
  return true;
}

std::optional<Literal> Parser::literal(const std::vector<Token>& tokens, std::size_t& i, int line,
                                       int end_column) {
  Literal lit;
  if (tokens[i].text == "!") {
    lit.negated = true;
    ++i;
  }
  bool braced = false;
  if (i < tokens.size() && tokens[i].text == "{") {
    braced = true;
    ++i;
    if (i < tokens.size() && tokens[i].text == "!") {
      lit.negated = !lit.negated;
      ++i;
    }
  }
  if (i >= tokens.size() || tokens[i].text == "}" || tokens[i].text == "{" ||
      tokens[i].text == "!") {
    const int col = i < tokens.size() ? tokens[i].column : end_column;
    const std::string found =
        i < tokens.size() ? "'" + tokens[i].text + "'" : "the end of the line";
    error(line, col, "expected a predicate, found " + found);
    return std::nullopt;
  }
  const Token& name = tokens[i++];
  const std::optional<world::PredicateSpec> spec = world::find_predicate(name.text);
  if (!spec) {
    error(line, name.column,
          "unknown predicate '" + name.text + "' (did you mean '" +
              nearest_name(to_lower(name.text), world::predicate_names()) + "'?)");
    return std::nullopt;
  }
  lit.call.id = spec->id;
  if (!argument(*spec, tokens, i, line, end_column, lit)) return std::nullopt;
  if (braced) {
    if (i >= tokens.size() || tokens[i].text != "}") {
      const int col = i < tokens.size() ? tokens[i].column : end_column;
      const std::string found =
          i < tokens.size() ? "'" + tokens[i].text + "'" : "the end of the line";
      error(line, col, "expected '}' to close the predicate, found " + found);
      return std::nullopt;
    }
    ++i;
  }
  return lit;
}

std::optional<Conjunction> Parser::literals(const std::vector<Token>& tokens, std::size_t from,
                                            int line, int end_column) {
  Conjunction out;
  std::size_t i = from;
  while (i < tokens.size()) {
    std::optional<Literal> lit = literal(tokens, i, line, end_column);
    if (!lit) return std::nullopt;
    out.push_back(*lit);
  }
  if (out.empty()) {
    error(line, end_column, "expected at least one predicate, found the end of the line");
    return std::nullopt;
  }
  return out;
}

void Parser::directive(const std::vector<Token>& tokens, std::string_view text, int line) {
  const Token& head = tokens.front();
  const std::string kw = to_upper(head.text);
  const int end_column = static_cast<int>(text.size()) + 1;
  if (std::find(kKeywords.begin(), kKeywords.end(), kw) == kKeywords.end()) {
    error(line, head.column,
          "unknown keyword '" + head.text + "' (did you mean '" + nearest_name(kw, kKeywords) +
              "'? tactics go inside a ROLE)");
    return;
  }
  if (kw != "PLAY" && !have_name_) {
    error(line, head.column, "expected PLAY <name> first, found '" + head.text + "'");
    have_name_ = true;  // report this once
    return;
  }
  const auto arg_count = [&](std::size_t n) {
    if (tokens.size() == n + 1) return true;
    if (tokens.size() < n + 1) {
      error(line, end_column,
            kw + " expects " + std::to_string(n) + " argument(s), found " +
                std::to_string(tokens.size() - 1));
    } else {
      error(line, tokens[n + 1].column, "unexpected '" + tokens[n + 1].text + "' after " + kw);
    }
    return false;
  };
  if (kw == "PLAY") {
    if (have_name_ && !play_.name.empty()) {
      error(line, head.column, "a play file holds one play: second PLAY");
      return;
    }
    std::string_view name =
        text.substr(static_cast<std::size_t>(head.column - 1) + head.text.size());
    while (!name.empty() && (name.front() == ' ' || name.front() == '\t')) name.remove_prefix(1);
    while (!name.empty() && (name.back() == ' ' || name.back() == '\t' || name.back() == '\r'))
      name.remove_suffix(1);
    if (name.empty()) {
      error(line, end_column, "PLAY expects a name, found the end of the line");
      return;
    }
    play_.name = std::string(name);
    have_name_ = true;
    play_line_ = line;
  } else if (kw == "APPLICABLE") {
    if (auto c = literals(tokens, 1, line, end_column)) play_.applicable.push_back(*c);
  } else if (kw == "DONE") {
    if (tokens.size() < 2) {
      error(line, end_column, "DONE expects a result (succeeded, completed, aborted or failed)");
      return;
    }
    const std::optional<PlayResult> result = play_result_from(to_lower(tokens[1].text));
    if (!result) {
      error(line, tokens[1].column,
            "unknown result '" + tokens[1].text +
                "' (expected succeeded, completed, aborted or failed)");
      return;
    }
    if (auto c = literals(tokens, 2, line, end_column)) play_.done.push_back({*result, *c});
  } else if (kw == "TIMEOUT") {
    if (!arg_count(1)) return;
    double s = 0.0;
    if (!parse_number(tokens[1].text, s) || s < 0.0) {
      error(line, tokens[1].column,
            "TIMEOUT expects a number of seconds >= 0 (0: no timeout), found '" + tokens[1].text +
                "'");
      return;
    }
    if (have_timeout_) error(line, head.column, "second TIMEOUT");
    have_timeout_ = true;
    play_.timeout_s = s;
  } else if (kw == "FIXEDROLES") {
    // The paper's bare keyword, or CMDragons'02's role numbers after it.
    if (play_.fixed_roles) error(line, head.column, "second FIXEDROLES");
    play_.fixed_roles = true;
    play_.fixed_role_order.clear();
    for (std::size_t k = 1; k < tokens.size(); ++k) {
      int n = 0;
      if (!parse_int(tokens[k].text, n) || n < 1 || n > 9) {
        error(line, tokens[k].column,
              "FIXEDROLES expects role numbers 1-9, found '" + tokens[k].text + "'");
        return;
      }
      if (std::find(play_.fixed_role_order.begin(), play_.fixed_role_order.end(), n) !=
          play_.fixed_role_order.end()) {
        error(line, tokens[k].column, "role " + std::to_string(n) + " given twice in FIXEDROLES");
        return;
      }
      play_.fixed_role_order.push_back(n);
      references_.push_back({false, n, line, tokens[k].column, "FIXEDROLES"});
    }
  } else if (kw == "OROLE") {
    if (!arg_count(2)) return;
    int n = 0;
    if (!parse_int(tokens[1].text, n) || n < 0 || n > 9) {
      error(line, tokens[1].column,
            "OROLE expects an opponent role number 0-9, found '" + tokens[1].text + "'");
      return;
    }
    const std::optional<OpponentCriterion> criterion =
        opponent_criterion_from(to_lower(tokens[2].text));
    if (!criterion) {
      error(line, tokens[2].column,
            "unknown opponent criterion '" + tokens[2].text + "' (expected " + criterion_list() +
                ")");
      return;
    }
    for (const OpponentRole& o : play_.oroles) {
      if (o.index == n) {
        error(line, tokens[1].column, "OROLE " + std::to_string(n) + " given twice");
        return;
      }
    }
    play_.oroles.push_back({n, *criterion});
  } else if (kw == "ROLE") {
    if (!arg_count(1)) return;
    int n = 0;
    if (!parse_int(tokens[1].text, n) || n < 1 || n > 9) {
      error(line, tokens[1].column,
            "ROLE expects a role number 1-9, found '" + tokens[1].text + "'");
      return;
    }
    for (const Role& r : play_.roles) {
      if (r.number == n) {
        error(line, tokens[1].column, "ROLE " + std::to_string(n) + " given twice");
        return;
      }
    }
    play_.roles.push_back({n, {}});
    open_role_ = play_.roles.size() - 1;
    role_had_error_ = false;
    open_role_line_ = line;
  }
}

PlayParse Parser::finish(int last_line) {
  close_role_if_open(last_line, "the end of the file");
  check_references();
  // Whole-play errors point at the PLAY line (or, with none, at the file's first line).
  if (play_.name.empty() && errors_.empty())
    error(1, 1, "no PLAY line (a play file starts with PLAY <name>)");
  if (!play_.name.empty()) {
    if (play_.applicable.empty() && errors_.empty())
      error(play_line_, 1, "play '" + play_.name + "' has no APPLICABLE line");
    if (play_.roles.empty() && errors_.empty())
      error(play_line_, 1, "play '" + play_.name + "' has no ROLE");
  }
  if (!errors_.empty()) {
    std::stable_sort(errors_.begin(), errors_.end(), [](const ParseError& a, const ParseError& b) {
      return a.line != b.line ? a.line < b.line : a.column < b.column;
    });
    return {std::nullopt, std::move(errors_)};
  }
  std::sort(play_.roles.begin(), play_.roles.end(),
            [](const Role& a, const Role& b) { return a.number < b.number; });
  return {std::move(play_), {}};
}

std::string literal_arg(const Literal& l) {
  const world::PredicateSpec& spec = world::predicate_spec(l.call.id);
  if (spec.arity == 0) return "";
  if (spec.param == world::ParamKind::kCount) return " " + format_number(l.call.arg);
  return " " + format_number(l.call.arg * 1000.0);
}

}  // namespace

const char* to_string(PlayResult r) {
  switch (r) {
    case PlayResult::kSucceeded:
      return "succeeded";
    case PlayResult::kCompleted:
      return "completed";
    case PlayResult::kAborted:
      return "aborted";
    case PlayResult::kFailed:
      return "failed";
  }
  return "aborted";
}

std::optional<PlayResult> play_result_from(std::string_view word) {
  for (PlayResult r :
       {PlayResult::kSucceeded, PlayResult::kCompleted, PlayResult::kAborted, PlayResult::kFailed})
    if (word == to_string(r)) return r;
  return std::nullopt;
}

const char* to_string(OpponentCriterion c) {
  switch (c) {
    case OpponentCriterion::kClosestToBall:
      return "closest_to_ball";
    case OpponentCriterion::kClosestToOurGoal:
      return "closest_to_our_goal";
    case OpponentCriterion::kClosestToTheirGoal:
      return "closest_to_their_goal";
    case OpponentCriterion::kBestShot:
      return "best_shot";
    case OpponentCriterion::kClosestToShot:
      return "closest_to_shot";
    case OpponentCriterion::kMostUpfield:
      return "most_upfield";
    case OpponentCriterion::kMostDownfield:
      return "most_downfield";
    case OpponentCriterion::kGoalie:
      return "goalie";
    case OpponentCriterion::kBestPass:
      return "best_pass";
  }
  return "closest_to_ball";
}

std::optional<OpponentCriterion> opponent_criterion_from(std::string_view word) {
  for (OpponentCriterion c : kCriteria)
    if (word == to_string(c)) return c;
  return std::nullopt;
}

std::string ParseError::what() const {
  std::string out = file;
  if (line > 0) out += ":" + std::to_string(line);
  if (line > 0 && column > 0) out += ":" + std::to_string(column);
  return out + ": " + message;
}

PlayParse parse_play(std::string_view text, std::string_view file) {
  Parser parser(file);
  int number = 0;
  int last_content = 1;  // where "the end of the file" is reported
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    ++number;
    std::string_view line = text.substr(pos, end - pos);
    if (line.size() > kMaxLine) {
      PlayParse p;
      p.errors.push_back({std::string(file), number, static_cast<int>(kMaxLine) + 1,
                          "line longer than " + std::to_string(kMaxLine) + " characters"});
      return p;
    }
    parser.line(line, number);
    if (line.find_first_not_of(" \t\r") != std::string_view::npos) last_content = number;
    if (end == text.size()) break;
    pos = end + 1;
  }
  return parser.finish(last_content);
}

PlayParse load_play(const std::filesystem::path& path) {
  std::string text;
  std::string error;
  if (!sim::wire::read_input_file(path, text, error)) {
    PlayParse p;
    p.errors.push_back({path.string(), 0, 0,
                        error == "cannot open file" ? std::string("cannot read the file")
                                                    : "cannot read the file: " + error});
    return p;
  }
  return parse_play(text, path.string());
}

std::string to_text(const Literal& literal) {
  std::string out = literal.negated ? "!" : "";
  out += world::predicate_spec(literal.call.id).name;
  out += literal_arg(literal);
  return out;
}

std::string to_text(const Play& play) {
  std::string out = "PLAY " + play.name + "\n\n";
  const auto conj = [](const Conjunction& c) {
    std::string s;
    for (const Literal& l : c) {
      s += ' ';
      s += to_text(l);
    }
    return s;
  };
  for (const Conjunction& c : play.applicable) out += "APPLICABLE" + conj(c) + "\n";
  for (const DoneCondition& d : play.done)
    out += std::string("DONE ") + to_string(d.result) + conj(d.when) + "\n";
  if (play.timeout_s) out += "TIMEOUT " + format_number(*play.timeout_s) + "\n";
  if (play.fixed_roles) {
    out += "FIXEDROLES";
    for (int n : play.fixed_role_order) out += " " + std::to_string(n);
    out += "\n";
  }
  if (!play.oroles.empty()) out += "\n";
  for (const OpponentRole& o : play.oroles)
    out += "OROLE " + std::to_string(o.index) + " " + to_string(o.criterion) + "\n";
  out += "\n";
  for (const Role& r : play.roles) {
    out += "ROLE " + std::to_string(r.number) + "\n";
    for (const tactics::TacticSpec& t : r.tactics) out += "  " + to_string(t) + "\n";
    out += "  none\n";
  }
  return out;
}

}  // namespace stp::plays
