// The play predicates with hysteresis; see predicates.h for each rule and its thresholds.
#include "stp/world/predicates.h"

#include <cmath>

namespace stp::world {

namespace {

// `v > threshold` with a dead band of `band` either side of the threshold; a state without a
// value takes the plain comparison.
bool above(std::optional<bool>& state, double v, double threshold, double band) {
  if (!state) {
    state = v > threshold;
  } else if (*state && v < threshold - band) {
    state = false;
  } else if (!*state && v > threshold + band) {
    state = true;
  }
  return *state;
}

// `v < threshold`, likewise.
bool below(std::optional<bool>& state, double v, double threshold, double band) {
  return above(state, -v, -threshold, band);
}

// The corners begin a robot radius before the defense area's front edge (along x).
double corner_x(const Belief& b) {
  return b.field.half_length() - b.field.defense_area_depth_m - b.robot_radius_m;
}

}  // namespace

Predicates::Predicates(const PredicatesConfig& config)
    : config_(config), possession_(config.possession) {}

void Predicates::update(const Belief& b) {
  possession_.update(b);
  ball_valid_ = b.ball.valid;
  ball_m_ = b.ball.pos_m;
  game_ = b.game;
  update_positions(b);
  update_opponents(b);
  update_offense(b);
  for (auto& [key, state] : calls_) param_value(key.first, key.second, state);
}

void Predicates::update_positions(const Belief& b) {
  if (!b.ball.valid) {
    for (std::optional<bool>* s :
         {&their_side_, &our_side_, &midfield_, &their_corner_x_, &our_corner_x_, &corner_y_}) {
      s->reset();
    }
    return;
  }
  const Vec2 p = b.ball.pos_m;
  const double band = config_.band_m;
  above(their_side_, p.x, 0.0, band);
  below(our_side_, p.x, 0.0, band);
  below(midfield_, std::abs(p.x), config_.midfield_fraction * b.field.half_length(), band);
  above(their_corner_x_, p.x, corner_x(b), band);
  below(our_corner_x_, p.x, -corner_x(b), band);
  above(corner_y_, std::abs(p.y), b.field.defense_area_width_m / 2, band);
}

void Predicates::update_opponents(const Belief& b) {
  std::map<int, bool> sides;
  opponents_our_side_ = 0;
  for (const Opponent& o : b.opponents) {
    std::optional<bool> state;
    if (const auto it = opponent_our_side_.find(o.track_id); it != opponent_our_side_.end()) {
      state = it->second;
    }
    const bool ours = below(state, o.pos_m.x, 0.0, config_.band_m);
    sides[o.track_id] = ours;
    opponents_our_side_ += ours ? 1 : 0;
  }
  opponent_our_side_ = std::move(sides);  // lost tracks are forgotten
}

bool Predicates::offense_rule(const Belief& b) const {
  const PossessionState& p = possession_.state();
  if (p.owner == BallOwner::kOurs) return true;
  if (p.owner == BallOwner::kTheirs) return false;
  // A loose ball: who had it last, if recently.
  std::optional<std::pair<bool, sim::wire::Time>> last;
  const auto consider = [&](bool ours, std::optional<sim::wire::Time> t) {
    if (t && (!last || *t > last->second)) last = std::pair{ours, *t};
  };
  consider(true, p.last_ours);
  consider(false, p.last_theirs);
  if (restart_credit_) consider(restart_credit_->first, restart_credit_->second);
  if (last && b.seconds_since(last->second) <= config_.memory_s) return last->first;
  // Nobody had it lately: where it is.
  if (their_side_.value_or(false)) return true;
  if (our_side_.value_or(false)) return false;
  return offense_.value_or(false);
}

void Predicates::update_offense(const Belief& b) {
  const GameState& g = b.game;
  if (g.restart_pending()) {
    restart_was_pending_ = true;
    restart_was_ours_ = g.restart_ours;
    offense_candidate_.reset();
    return;
  }
  if (restart_was_pending_) {
    restart_was_pending_ = false;
    if (g.run == RunState::kRunning) {  // the kick (or a force start): the taker attacks
      restart_credit_ = std::pair{restart_was_ours_, b.time};
      offense_ = restart_was_ours_;
      offense_candidate_.reset();
      return;
    }
  }
  if (g.run != RunState::kRunning && offense_) {  // no ball in play: keep the answer
    offense_candidate_.reset();
    return;
  }
  const bool raw = offense_rule(b);
  if (!offense_ || raw == *offense_) {
    offense_ = raw;
    offense_candidate_.reset();
    return;
  }
  if (offense_candidate_ != raw) {
    offense_candidate_ = raw;
    offense_candidate_since_ = b.time;
  }
  if (b.seconds_since(offense_candidate_since_) + 1e-9 >= config_.hold_s) {
    offense_ = raw;
    offense_candidate_.reset();
  }
}

bool Predicates::fixed_value(PredicateId id) const {
  const GameState& g = game_;
  const BallOwner owner = possession_.state().owner;
  switch (id) {
    case PredicateId::kOffense:
      return !g.restart_coming() && offense_.value_or(false);
    case PredicateId::kDefense:
      return !g.restart_coming() && offense_ && !*offense_;
    case PredicateId::kTheirBall:
      return owner == BallOwner::kTheirs;
    case PredicateId::kOurBall:
      return owner == BallOwner::kOurs;
    case PredicateId::kLooseBall:
      return owner == BallOwner::kLoose;
    case PredicateId::kBallTheirSide:
      return their_side_.value_or(false);
    case PredicateId::kBallOurSide:
      return our_side_.value_or(false);
    case PredicateId::kBallMidfield:
      return midfield_.value_or(false);
    case PredicateId::kBallInOurCorner:
      return our_corner_x_.value_or(false) && corner_y_.value_or(false);
    case PredicateId::kBallInTheirCorner:
      return their_corner_x_.value_or(false) && corner_y_.value_or(false);
    case PredicateId::kOurKickoff:
      return g.prepares(Restart::kKickoff, true);
    case PredicateId::kTheirKickoff:
      return g.prepares(Restart::kKickoff, false);
    case PredicateId::kOurFreekick:
      return g.is(Restart::kDirectFreeKick, true) || g.is(Restart::kIndirectFreeKick, true);
    case PredicateId::kTheirFreekick:
      return g.is(Restart::kDirectFreeKick, false) || g.is(Restart::kIndirectFreeKick, false);
    case PredicateId::kOurPenalty:
      return g.prepares(Restart::kPenalty, true);
    case PredicateId::kTheirPenalty:
      return g.prepares(Restart::kPenalty, false);
    case PredicateId::kNOpponentsOurSide:
    case PredicateId::kBallXGt:
    case PredicateId::kBallXLt:
    case PredicateId::kBallAbsYGt:
    case PredicateId::kBallAbsYLt:
      break;  // parameterised
  }
  return false;
}

bool Predicates::param_value(PredicateId id, double arg, std::optional<bool>& state) const {
  if (id == PredicateId::kNOpponentsOurSide) {
    state = opponents_our_side_ >= std::llround(arg);
    return *state;
  }
  if (!ball_valid_) {
    state.reset();
    return false;
  }
  const double band = config_.band_m;
  switch (id) {
    case PredicateId::kBallXGt:
      return above(state, ball_m_.x, arg, band);
    case PredicateId::kBallXLt:
      return below(state, ball_m_.x, arg, band);
    case PredicateId::kBallAbsYGt:
      return above(state, std::abs(ball_m_.y), arg, band);
    case PredicateId::kBallAbsYLt:
      return below(state, std::abs(ball_m_.y), arg, band);
    default:
      return false;
  }
}

void Predicates::watch(const PredicateCall& call) {
  if (predicate_spec(call.id).arity == 0) return;
  if (!std::isfinite(call.arg)) return;  // never a key: NaN would break the map's order
  const auto [it, inserted] = calls_.try_emplace(Key{call.id, call.arg});
  if (inserted) param_value(call.id, call.arg, it->second);
}

bool Predicates::value(const PredicateCall& call) const {
  const PredicateSpec& spec = predicate_spec(call.id);
  if (spec.arity == 0) return fixed_value(call.id);
  if (!std::isfinite(call.arg)) return false;
  if (const auto it = calls_.find(Key{call.id, call.arg}); it != calls_.end())
    return it->second.value_or(false);
  std::optional<bool> unregistered;
  return param_value(call.id, call.arg, unregistered);
}

std::vector<PredicateValue> Predicates::values() const {
  std::vector<PredicateValue> out;
  for (const PredicateSpec& s : predicate_specs()) {
    if (s.arity == 0) out.push_back({std::string(s.name), fixed_value(s.id)});
  }
  for (const auto& [key, state] : calls_) {
    out.push_back({describe(PredicateCall{key.first, key.second}), state.value_or(false)});
  }
  return out;
}

}  // namespace stp::world
