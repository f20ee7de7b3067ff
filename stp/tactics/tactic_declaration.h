// What a tactic declares beside its class (paper, Table 2): its name, the kinds of the
// parameters a play gives it (in order, trailing ones optional), the values written in for
// optional ones a play leaves out, and its factory. The registry (tactic_registry.cpp) lists
// every tactic's declaration; the play language reads and prints tactic lines by it and
// make_tactic builds tactics by it, so a new tactic is its own pair of files, its test and one
// line of the registry.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "stp/tactics/tactic.h"
#include "stp/tactics/tactic_spec.h"

namespace stp::tactics {

struct TacticTuning;  // tactic_tuning.h

// A parameter's kind: what the play language reads there and in which unit (the spec is SI).
enum class ParamKind {
  kDistance,      // millimetres -> metres
  kAngle,         // degrees -> radians
  kSpeed,         // mm/s -> m/s
  kAngularSpeed,  // deg/s -> rad/s
  kSide,          // an integer -1, 0 or 1
  kCoordinate,
  kRegion,
  kRole,
  kOpponentRole,
  kShootMode,  // A | N | D <role>: a Keyword, then a RoleRef after `D`
  kMarkMode,   // ball | our_goal | their_goal | shot: a Keyword
};

// Typed access to a spec's parameters; nullopt when absent or of another type. The team's
// tuning (tactic_tuning.h), when given, is what a tuned tactic's factory builds it with.
class TacticArgs {
 public:
  explicit TacticArgs(const TacticSpec& spec, const TacticTuning* tuning = nullptr)
      : spec_(spec), tuning_(tuning) {}
  const TacticTuning* tuning() const { return tuning_; }
  template <typename T>
  std::optional<T> get(std::size_t i) const {
    if (i >= spec_.params.size()) return std::nullopt;
    if (const T* v = std::get_if<T>(&spec_.params[i])) return *v;
    return std::nullopt;
  }

 private:
  const TacticSpec& spec_;
  const TacticTuning* tuning_;
};

// The tactic, or nullptr when the arguments do not fit its signature (a hand-built spec).
using TacticFactory = std::unique_ptr<Tactic> (*)(const TacticArgs& args);

struct TacticDeclaration {
  std::string_view name;  // as in Table 2
  std::vector<ParamKind> kinds;
  int required = 0;  // leading kinds that must be present
  // Written in when a play gives only the required parameters (CMDragons'02 lets a play leave
  // them out): one spec for one meaning, so `mark 0` and `mark 0 ball` print alike.
  std::vector<TacticParam> defaults;
  // Other names a play may use for it (CMDragons'02's `success` and `complete` are `stop`).
  std::vector<std::string_view> aliases;
  TacticFactory make = nullptr;
};

// Factories for the common signatures: a tactic made with no parameters, from one region, and
// from a coordinate and a heading.
template <typename T>
std::unique_ptr<Tactic> make_plain(const TacticArgs&) {
  return std::make_unique<T>();
}
template <typename T>
std::unique_ptr<Tactic> make_from_region(const TacticArgs& a) {
  const std::optional<Region> region = a.get<Region>(0);
  if (!region) return nullptr;
  return std::make_unique<T>(*region);
}
template <typename T>
std::unique_ptr<Tactic> make_from_coordinate_and_angle(const TacticArgs& a) {
  const std::optional<Coordinate> target = a.get<Coordinate>(0);
  const std::optional<double> theta = a.get<double>(1);
  if (!target || !theta) return nullptr;
  return std::make_unique<T>(*target, *theta);
}

}  // namespace stp::tactics
