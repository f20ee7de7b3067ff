// The tactic-line reader and printer; see tactic_line.h. A line is tokenised (tokenizer.h),
// its tactic is looked up in the registry, its parameters are read by the kinds the tactic
// declares (trailing ones optional, defaults written in) and converted to SI. Errors carry the
// 1-based column of the offending token and say what was found and what was expected.
#include "stp/plays/language/tactic_line.h"

#include <cctype>
#include <cmath>
#include <numbers>

#include "stp/plays/language/spelling.h"
#include "stp/plays/language/tokenizer.h"
#include "stp/tactics/tactic_registry.h"

namespace stp::plays {

using tactics::CircleArea;
using tactics::Coordinate;
using tactics::Keyword;
using tactics::OpponentRoleRef;
using tactics::ParamKind;
using tactics::RectArea;
using tactics::Region;
using tactics::RoleRef;
using tactics::TacticDeclaration;
using tactics::TacticParam;
using tactics::TacticSpec;
using tactics::YAxis;
using Kind = tactics::ParamKind;

namespace {

const char* describe(Kind k) {
  switch (k) {
    case Kind::kDistance:
      return "a distance in millimetres";
    case Kind::kAngle:
      return "an angle in degrees";
    case Kind::kSpeed:
      return "a speed in mm/s";
    case Kind::kAngularSpeed:
      return "an angular speed in deg/s";
    case Kind::kSide:
      return "a side preference (-1, 0 or 1)";
    case Kind::kCoordinate:
      return "a coordinate ({x y}, {B x y}; letters A B S O D, or {BB x y} (CMDragons'02))";
    case Kind::kRegion:
      return "a region ({R c1 c2 width} or {C c radius})";
    case Kind::kRole:
      return "a role number";
    case Kind::kOpponentRole:
      return "an opponent role number";
    case Kind::kShootMode:
      return "A, N or D <role> (Aim, Noaim, Deflect)";
    case Kind::kMarkMode:
      return "ball, our_goal, their_goal or shot";
  }
  return "a parameter";
}

// Reads tokens left to right; every failure is a TacticParseError at the token's column.
class Reader {
 public:
  Reader(std::vector<Token> tokens, int end_column)
      : tokens_(std::move(tokens)), end_column_(end_column) {}

  bool done() const { return next_ >= tokens_.size(); }
  const Token* peek() const { return done() ? nullptr : &tokens_[next_]; }
  int column() const { return done() ? end_column_ : tokens_[next_].column; }
  Token take() { return tokens_[next_++]; }
  // Splits the next token after its first n characters into two tokens.
  void split_next(std::size_t n) {
    Token& t = tokens_[next_];
    Token rest{t.text.substr(n), t.column + static_cast<int>(n)};
    t.text.resize(n);
    tokens_.insert(tokens_.begin() + static_cast<std::ptrdiff_t>(next_) + 1, std::move(rest));
  }

  std::optional<TacticParseError> number(double& out, const char* what) {
    if (done()) return error("expected " + std::string(what) + ", found the end of the line");
    const Token t = take();
    if (!parse_number(t.text, out)) {
      return TacticParseError{t.column,
                              "expected " + std::string(what) + ", found '" + t.text + "'"};
    }
    return std::nullopt;
  }
  std::optional<TacticParseError> integer(int& out, const char* what) {
    const int col = column();
    double v = 0.0;
    if (auto e = number(v, what)) return e;
    if (v != std::floor(v) || std::abs(v) > 1e6) {
      return TacticParseError{col, "expected " + std::string(what) + ", found a non-integer"};
    }
    out = static_cast<int>(v);
    return std::nullopt;
  }
  std::optional<TacticParseError> expect(std::string_view text, const std::string& what) {
    if (done())
      return error("expected '" + std::string(text) + "' " + what + ", found the end of the line");
    const Token t = take();
    if (t.text != text) {
      return TacticParseError{
          t.column, "expected '" + std::string(text) + "' " + what + ", found '" + t.text + "'"};
    }
    return std::nullopt;
  }
  TacticParseError error(std::string message) const { return {column(), std::move(message)}; }

 private:
  std::vector<Token> tokens_;
  std::size_t next_ = 0;
  int end_column_;
};

// The CMDragons'02 coordinate word (tactic_params.h): [side A|B|S|O|G][origin A|B][d], read only
// when it is more than one letter (or the release's own `G`): a single letter is the paper's form.
std::optional<Coordinate> release_coordinate_word(std::string_view w) {
  if (w.size() < 2 && w != "G") return std::nullopt;
  Coordinate c;
  std::size_t i = 0;
  if (i < w.size() && std::string_view("ABSOG").find(w[i]) != std::string_view::npos) {
    switch (w[i]) {
      case 'B':
        c.axis = YAxis::kBallSide;
        break;
      case 'S':
        c.axis = YAxis::kOpponentSide;
        break;
      case 'O':
        c.axis = YAxis::kBallOrOpponentSide;
        break;
      default:  // A, and G: the GUI's side, which the team frame already is
        c.axis = YAxis::kFixed;
    }
    ++i;
  }
  if (i < w.size() && (w[i] == 'A' || w[i] == 'B')) {
    if (w[i] == 'B') c.origin = Coordinate::Origin::kBall;
    ++i;
  }
  if (i < w.size() && w[i] == 'd') {
    c.dynamic = true;
    ++i;
  }
  if (i != w.size()) return std::nullopt;
  // Without `d` the release fixes the whole coordinate when the tactic starts.
  c.origin_fixed_at_start = !c.dynamic && c.origin == Coordinate::Origin::kBall;
  if (c.axis == YAxis::kFixed) c.dynamic = false;  // nothing to recompute
  return c;
}

std::optional<TacticParseError> read_coordinate(Reader& r, Coordinate& out) {
  if (auto e = r.expect("{", "to open a coordinate")) return e;
  out = Coordinate{};
  bool ball_side = false;
  bool opponent_side = false;
  bool release_form = false;
  if (r.peek() != nullptr) {
    // The release reads the number straight after its letters: `{BB-300 600}`.
    const std::string& t = r.peek()->text;
    const std::size_t letters = t.find_first_not_of("ABSOGd");
    if (letters != std::string::npos && letters > 0 &&
        t.find_first_of("0123456789") != std::string::npos &&
        std::string_view("0123456789+-.").find(t[letters]) != std::string_view::npos &&
        release_coordinate_word(std::string_view(t).substr(0, letters)))
      r.split_next(letters);
    if (std::optional<Coordinate> c = release_coordinate_word(r.peek()->text)) {
      r.take();
      out = *c;
      release_form = true;
    }
  }
  // Letters (tactic_params.h): A B S O D, each at most once, in any order.
  std::string seen;
  while (!release_form && r.peek() != nullptr && r.peek()->text.size() == 1 &&
         std::string_view("abBsSoOdDA").find(r.peek()->text[0]) != std::string_view::npos) {
    const Token t = r.take();
    const char letter = static_cast<char>(std::toupper(static_cast<unsigned char>(t.text[0])));
    if (seen.find(letter) != std::string::npos) {
      return TacticParseError{t.column,
                              std::string("coordinate letter '") + letter + "' given twice"};
    }
    if ((letter == 'A' && seen.find('B') != std::string::npos) ||
        (letter == 'B' && seen.find('A') != std::string::npos)) {
      return TacticParseError{t.column, "a coordinate is either absolute (A) or ball-relative (B)"};
    }
    seen += letter;
    if (letter == 'B') out.origin = Coordinate::Origin::kBall;
    if (letter == 'S') ball_side = true;
    if (letter == 'O') opponent_side = true;
    if (letter == 'D') out.dynamic = true;
  }
  if (!release_form) {
    out.axis = ball_side && opponent_side ? YAxis::kCombined
               : ball_side                ? YAxis::kBallSide
               : opponent_side            ? YAxis::kOpponentSide
                                          : YAxis::kFixed;
  }
  double x = 0.0;
  double y = 0.0;
  if (auto e = r.number(x, "the coordinate's x in millimetres")) return e;
  if (auto e = r.number(y, "the coordinate's y in millimetres")) return e;
  if (auto e = r.expect("}", "to close the coordinate")) return e;
  out.offset_m = {x / 1000.0, y / 1000.0};
  return std::nullopt;
}

std::optional<TacticParseError> read_region(Reader& r, Region& out) {
  if (auto e = r.expect("{", "to open a region")) return e;
  if (r.done()) return r.error("expected R or C after '{', found the end of the line");
  const Token kind = r.take();
  const std::string k = to_lower(kind.text);
  if (k == "r") {
    RectArea rect;
    double width = 0.0;
    if (auto e = read_coordinate(r, rect.a)) return e;
    if (auto e = read_coordinate(r, rect.b)) return e;
    const int col = r.column();
    if (auto e = r.number(width, "the rectangle's width in millimetres")) return e;
    if (width <= 0.0) return TacticParseError{col, "expected a positive rectangle width"};
    rect.width_m = width / 1000.0;
    out.shape = rect;
  } else if (k == "c") {
    CircleArea circle;
    double radius = 0.0;
    if (auto e = read_coordinate(r, circle.centre)) return e;
    const int col = r.column();
    if (auto e = r.number(radius, "the circle's radius in millimetres")) return e;
    if (radius <= 0.0) return TacticParseError{col, "expected a positive circle radius"};
    circle.radius_m = radius / 1000.0;
    out.shape = circle;
  } else {
    return TacticParseError{
        kind.column, "expected R (rectangle) or C (circle) after '{', found '" + kind.text + "'"};
  }
  return r.expect("}", "to close the region");
}

std::optional<TacticParseError> read_role(Reader& r, int& out, const char* what,
                                          std::vector<int>& columns) {
  const int col = r.column();
  columns.push_back(col);
  if (auto e = r.integer(out, what)) return e;
  if (out < 0)
    return TacticParseError{col, std::string("expected ") + what + ", found a negative number"};
  return std::nullopt;
}

std::optional<TacticParseError> read_shoot_mode(Reader& r, std::vector<TacticParam>& params,
                                                std::vector<int>& columns) {
  if (r.done())
    return r.error(std::string("expected ") + describe(Kind::kShootMode) +
                   ", found the end of the line");
  const Token t = r.take();
  const std::string w = to_lower(t.text);
  if (w == "a" || w == "aim") {
    params.push_back(Keyword{"aim"});
  } else if (w == "n" || w == "noaim") {
    params.push_back(Keyword{"noaim"});
  } else if (w == "d" || w == "deflect") {
    params.push_back(Keyword{"deflect"});
    int role = 0;
    if (auto e = read_role(r, role, "the role to deflect to", columns)) return e;
    params.push_back(RoleRef{role});
  } else {
    return TacticParseError{t.column, std::string("expected ") + describe(Kind::kShootMode) +
                                          ", found '" + t.text + "'"};
  }
  return std::nullopt;
}

std::optional<TacticParseError> read_mark_mode(Reader& r, std::vector<TacticParam>& params) {
  if (r.done())
    return r.error(std::string("expected ") + describe(Kind::kMarkMode) +
                   ", found the end of the line");
  const Token t = r.take();
  std::string w = to_lower(t.text);
  // Table 8 writes `mark 0 from_shot` where Table 2 lists `shot`: accept a from_ prefix.
  if (w.starts_with("from_")) w = w.substr(5);
  for (const char* m : {"ball", "our_goal", "their_goal", "shot"}) {
    if (w == m) {
      params.push_back(Keyword{m});
      return std::nullopt;
    }
  }
  return TacticParseError{
      t.column, std::string("expected ") + describe(Kind::kMarkMode) + ", found '" + t.text + "'"};
}

std::optional<TacticParseError> read_param(Reader& r, Kind kind, std::vector<TacticParam>& params,
                                           std::vector<int>& columns) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  double v = 0.0;
  switch (kind) {
    case Kind::kDistance:
    case Kind::kSpeed:
      if (auto e = r.number(v, describe(kind))) return e;
      params.push_back(v / 1000.0);
      return std::nullopt;
    case Kind::kAngle:
    case Kind::kAngularSpeed:
      if (auto e = r.number(v, describe(kind))) return e;
      params.push_back(v * kDeg);
      return std::nullopt;
    case Kind::kSide: {
      const int col = r.column();
      int side = 0;
      if (auto e = r.integer(side, describe(kind))) return e;
      if (side < -1 || side > 1)
        return TacticParseError{col, "expected a side preference of -1, 0 or 1"};
      params.push_back(static_cast<double>(side));
      return std::nullopt;
    }
    case Kind::kCoordinate: {
      Coordinate c;
      if (auto e = read_coordinate(r, c)) return e;
      params.push_back(c);
      return std::nullopt;
    }
    case Kind::kRegion: {
      Region region;
      if (auto e = read_region(r, region)) return e;
      params.push_back(region);
      return std::nullopt;
    }
    case Kind::kRole: {
      int role = 0;
      if (auto e = read_role(r, role, describe(kind), columns)) return e;
      params.push_back(RoleRef{role});
      return std::nullopt;
    }
    case Kind::kOpponentRole: {
      int role = 0;
      if (auto e = read_role(r, role, describe(kind), columns)) return e;
      params.push_back(OpponentRoleRef{role});
      return std::nullopt;
    }
    case Kind::kShootMode:
      return read_shoot_mode(r, params, columns);
    case Kind::kMarkMode:
      return read_mark_mode(r, params);
  }
  return std::nullopt;
}

// The paper's form where it can say it; the CMDragons'02 word for a ball origin fixed at start
// and for its `O` side, which the paper's letters have no spelling for.
std::string format_coordinate(const Coordinate& c) {
  std::string out = "{";
  const bool release_form = c.origin_fixed_at_start || c.axis == YAxis::kBallOrOpponentSide;
  if (release_form) {
    out += c.axis == YAxis::kBallSide             ? "B"
           : c.axis == YAxis::kOpponentSide       ? "S"
           : c.axis == YAxis::kBallOrOpponentSide ? "O"
                                                  : "A";
    out += c.origin == Coordinate::Origin::kBall ? "B" : "A";
    if (c.dynamic) out += "d";
    out += " ";
  } else {
    if (c.origin == Coordinate::Origin::kBall) out += "B ";
    if (c.axis == YAxis::kBallSide || c.axis == YAxis::kCombined) out += "S ";
    if (c.axis == YAxis::kOpponentSide || c.axis == YAxis::kCombined) out += "O ";
    if (c.dynamic) out += "D ";
  }
  out += format_number(c.offset_m.x * 1000.0) + " " + format_number(c.offset_m.y * 1000.0) + "}";
  return out;
}

std::string format_param(const TacticParam& p, Kind kind) {
  constexpr double kDeg = 180.0 / std::numbers::pi;
  if (const auto* d = std::get_if<double>(&p)) {
    if (kind == Kind::kAngle || kind == Kind::kAngularSpeed) return format_number(*d * kDeg);
    if (kind == Kind::kSide) return format_number(*d);
    return format_number(*d * 1000.0);
  }
  if (const auto* c = std::get_if<Coordinate>(&p)) return format_coordinate(*c);
  if (const auto* r = std::get_if<Region>(&p)) {
    if (const auto* rect = std::get_if<RectArea>(&r->shape)) {
      return "{R " + format_coordinate(rect->a) + " " + format_coordinate(rect->b) + " " +
             format_number(rect->width_m * 1000.0) + "}";
    }
    const CircleArea& c = std::get<CircleArea>(r->shape);
    return "{C " + format_coordinate(c.centre) + " " + format_number(c.radius_m * 1000.0) + "}";
  }
  if (const auto* role = std::get_if<RoleRef>(&p)) return std::to_string(role->role);
  if (const auto* o = std::get_if<OpponentRoleRef>(&p)) return std::to_string(o->orole);
  const std::string& w = std::get<Keyword>(p).word;
  if (w == "aim") return "A";
  if (w == "noaim") return "N";
  if (w == "deflect") return "D";
  return w;
}

}  // namespace

namespace {

// The parameters a play left out, written in from the tactic's declaration
// (docs/play-language.md lists these defaults).
void fill_defaults(TacticSpec& spec, const TacticDeclaration& d) {
  if (static_cast<int>(spec.params.size()) != d.required) return;
  for (const TacticParam& p : d.defaults) spec.params.push_back(p);
}

// parse_tactic_line, collecting the column of every role reference into `columns`.
TacticParse parse_line(std::string_view line, std::vector<int>& columns) {
  std::vector<Token> tokens = tokenize(line, 0, TokenRules{.comma_is_blank = true});
  const int end_column = static_cast<int>(line.size()) + 1;
  if (tokens.empty())
    return {std::nullopt, TacticParseError{1, "expected a tactic, found nothing"}};
  const Token head = tokens.front();
  const std::string name = to_lower(head.text);
  // An alias reads as its tactic: CMDragons'02's `success` and `complete` halt the robot; they
  // are not active tactics, so the status they report never reaches the play (its executor
  // reads only the active one's): in a role they are `stop`.
  const TacticDeclaration* sig = tactics::find_tactic(name);
  if (sig == nullptr) {
    return {std::nullopt,
            TacticParseError{head.column, "unknown tactic '" + head.text + "' (did you mean '" +
                                              nearest_name(name, tactics::tactic_names()) + "'?)"}};
  }
  tokens.erase(tokens.begin());
  Reader r(std::move(tokens), end_column);
  TacticSpec spec{std::string(sig->name), {}};
  for (std::size_t i = 0; i < sig->kinds.size(); ++i) {
    if (r.done() && static_cast<int>(i) >= sig->required) break;
    if (r.done()) {
      return {std::nullopt, r.error("'" + spec.name + "' expects " + std::to_string(sig->required) +
                                    " parameter(s); missing " + describe(sig->kinds[i]))};
    }
    if (auto e = read_param(r, sig->kinds[i], spec.params, columns)) return {std::nullopt, e};
  }
  if (!r.done()) {
    return {std::nullopt, r.error("unexpected '" + r.peek()->text + "' after the parameters of '" +
                                  spec.name + "'")};
  }
  fill_defaults(spec, *sig);
  return {std::move(spec), std::nullopt};
}

}  // namespace

TacticParse parse_tactic_line(std::string_view line) {
  std::vector<int> columns;
  return parse_line(line, columns);
}

std::vector<int> role_reference_columns(std::string_view line) {
  std::vector<int> columns;
  if (!parse_line(line, columns).spec) return {};
  return columns;
}

std::string to_string(const TacticSpec& spec) {
  const TacticDeclaration* sig = tactics::find_tactic(spec.name);
  std::string out = spec.name;
  std::size_t k = 0;
  for (const TacticParam& p : spec.params) {
    // The shoot mode's role follows its keyword; it prints as a plain number.
    const Kind kind = sig != nullptr && k < sig->kinds.size() ? sig->kinds[k] : Kind::kRole;
    out += ' ';
    out += format_param(p, kind);
    if (!std::holds_alternative<RoleRef>(p) || kind == Kind::kRole) ++k;
  }
  return out;
}

}  // namespace stp::plays
