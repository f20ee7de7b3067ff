// The names of the play predicates; see predicate_registry.h.
#include "stp/world/predicate_registry.h"

#include <array>
#include <cmath>
#include <cstdio>

namespace stp::world {

namespace {

constexpr std::array<PredicateSpec, 21> kSpecs{{
    {PredicateId::kOffense, "offense", 0, ParamKind::kNone},
    {PredicateId::kDefense, "defense", 0, ParamKind::kNone},
    {PredicateId::kTheirBall, "their_ball", 0, ParamKind::kNone},
    {PredicateId::kOurBall, "our_ball", 0, ParamKind::kNone},
    {PredicateId::kLooseBall, "loose_ball", 0, ParamKind::kNone},
    {PredicateId::kBallTheirSide, "ball_their_side", 0, ParamKind::kNone},
    {PredicateId::kBallOurSide, "ball_our_side", 0, ParamKind::kNone},
    {PredicateId::kBallMidfield, "ball_midfield", 0, ParamKind::kNone},
    {PredicateId::kBallInOurCorner, "ball_in_our_corner", 0, ParamKind::kNone},
    {PredicateId::kBallInTheirCorner, "ball_in_their_corner", 0, ParamKind::kNone},
    {PredicateId::kNOpponentsOurSide, "nopponents_our_side", 1, ParamKind::kCount},
    {PredicateId::kOurKickoff, "our_kickoff", 0, ParamKind::kNone},
    {PredicateId::kTheirKickoff, "their_kickoff", 0, ParamKind::kNone},
    {PredicateId::kOurFreekick, "our_freekick", 0, ParamKind::kNone},
    {PredicateId::kTheirFreekick, "their_freekick", 0, ParamKind::kNone},
    {PredicateId::kOurPenalty, "our_penalty", 0, ParamKind::kNone},
    {PredicateId::kTheirPenalty, "their_penalty", 0, ParamKind::kNone},
    {PredicateId::kBallXGt, "ball_x_gt", 1, ParamKind::kDistance},
    {PredicateId::kBallXLt, "ball_x_lt", 1, ParamKind::kDistance},
    {PredicateId::kBallAbsYGt, "ball_absy_gt", 1, ParamKind::kDistance},
    {PredicateId::kBallAbsYLt, "ball_absy_lt", 1, ParamKind::kDistance},
}};

// predicate_spec() indexes kSpecs by id.
constexpr bool specs_in_id_order() {
  for (std::size_t i = 0; i < kSpecs.size(); ++i)
    if (static_cast<std::size_t>(kSpecs[i].id) != i) return false;
  return true;
}
static_assert(specs_in_id_order());
static_assert(kSpecs.size() == static_cast<std::size_t>(PredicateId::kBallAbsYLt) + 1);

struct Alias {
  std::string_view spelling;  // normalised: lower case, underscores
  PredicateId id;
};

constexpr std::array<Alias, 6> kAliases{{
    {"in_their_corner", PredicateId::kBallInTheirCorner},  // Table 7
    {"in_our_corner", PredicateId::kBallInOurCorner},
    {"their_side", PredicateId::kBallTheirSide},  // CMDragons'02 play files
    {"our_side", PredicateId::kBallOurSide},
    {"midfield", PredicateId::kBallMidfield},
    {"n_opponents_our_side", PredicateId::kNOpponentsOurSide},
}};

// Lower case, dots to underscores.
std::string normalise(std::string_view name) {
  std::string s(name);
  for (char& c : s) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    if (c == '.') c = '_';
  }
  return s;
}

}  // namespace

std::span<const PredicateSpec> predicate_specs() {
  return kSpecs;
}

const PredicateSpec& predicate_spec(PredicateId id) {
  return kSpecs[static_cast<std::size_t>(id)];
}

std::optional<PredicateSpec> find_predicate(std::string_view name) {
  const std::string key = normalise(name);
  for (const PredicateSpec& s : kSpecs)
    if (s.name == key) return s;
  for (const Alias& a : kAliases)
    if (a.spelling == key) return predicate_spec(a.id);
  return std::nullopt;
}

std::vector<std::string_view> predicate_names() {
  std::vector<std::string_view> names;
  names.reserve(kSpecs.size());
  for (const PredicateSpec& s : kSpecs) names.push_back(s.name);
  return names;
}

std::string describe(const PredicateCall& call) {
  const PredicateSpec& s = predicate_spec(call.id);
  std::string text(s.name);
  if (s.param == ParamKind::kNone) return text;
  char buf[32];
  if (s.param == ParamKind::kCount) {
    std::snprintf(buf, sizeof buf, " %lld", static_cast<long long>(std::llround(call.arg)));
  } else {
    std::snprintf(buf, sizeof buf, " %g", call.arg);
  }
  return text + buf;
}

}  // namespace stp::world
