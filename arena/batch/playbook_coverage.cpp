// Every play's APPLICABLE over a grid of game states; see playbook_coverage.h.
#include "arena/batch/playbook_coverage.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "stp/plays/play_executor.h"
#include "stp/world/world_model.h"

namespace arena {

namespace {

using sim::wire::Vec2;
using stp::world::Belief;
using stp::world::GameState;
using stp::world::Restart;
using stp::world::RunState;

// Robots other than the ball's holder keep this far from the ball, well beyond the possession
// radii (possession.h: 0.15 m to claim, 0.20 m to lose), so they never take part in the state.
constexpr double kClearOfBallM = 0.35;
// A holder's centre is this far behind the ball: a ball on the dribbler (robot front 0.09 m plus
// the ball's radius), inside the claim radius.
constexpr double kHolderM = 0.11;

GameState game_state(RefereeSituation r) {
  GameState g;
  auto restart = [&](RunState run, Restart kind, bool ours) {
    g.run = run;
    g.restart = kind;
    g.restart_ours = ours;
  };
  switch (r) {
    case RefereeSituation::kRunning:
      g.run = RunState::kRunning;
      break;
    case RefereeSituation::kStopped:
      g.run = RunState::kStopped;
      break;
    case RefereeSituation::kOurKickoff:
      restart(RunState::kRestartSetup, Restart::kKickoff, true);
      break;
    case RefereeSituation::kTheirKickoff:
      restart(RunState::kRestartSetup, Restart::kKickoff, false);
      break;
    case RefereeSituation::kOurFreeKick:
      restart(RunState::kRestartReady, Restart::kDirectFreeKick, true);
      break;
    case RefereeSituation::kTheirFreeKick:
      restart(RunState::kRestartReady, Restart::kDirectFreeKick, false);
      break;
    case RefereeSituation::kOurIndirect:
      restart(RunState::kRestartReady, Restart::kIndirectFreeKick, true);
      break;
    case RefereeSituation::kTheirIndirect:
      restart(RunState::kRestartReady, Restart::kIndirectFreeKick, false);
      break;
    case RefereeSituation::kOurPenalty:
      restart(RunState::kRestartSetup, Restart::kPenalty, true);
      break;
    case RefereeSituation::kTheirPenalty:
      restart(RunState::kRestartSetup, Restart::kPenalty, false);
      break;
  }
  return g;
}

// Spots for robots away from the ball, in one half (sign -1: ours, +1: theirs), nearest the
// half's middle first.
std::vector<Vec2> spots(const sim::wire::FieldGeometry& field, double sign, Vec2 ball) {
  std::vector<Vec2> out;
  const double hx = field.length_m / 2, hy = field.width_m / 2;
  for (double fx : {0.45, 0.2, 0.7, 0.9})
    for (double fy : {0.0, -0.35, 0.35, -0.7, 0.7}) {
      const Vec2 p{sign * fx * hx, fy * hy};
      if ((p - ball).norm() >= kClearOfBallM) out.push_back(p);
    }
  return out;
}

struct StateSpec {
  GameState game;
  BallOwner owner;
  int opponents_our_half;
  int robots;
};

// The state as a belief, or nothing when it cannot happen.
std::optional<Belief> state_belief(const StateSpec& s, Vec2 ball, const CoverageConfig& c) {
  Belief b;
  b.field = c.field;
  b.goalie_id = 0;
  b.game = s.game;
  b.ball.valid = true;
  b.ball.seen = true;
  b.ball.pos_m = ball;
  if (s.game.run == RunState::kRestartReady) b.game.ready_ball_m = ball;
  std::vector<Vec2> ours = spots(c.field, -1, ball), theirs = spots(c.field, +1, ball);
  // Our ball is on robot 1 (robot 0 is the goalie); every other robot takes a spot.
  if (s.owner == BallOwner::kOurs) b.own.push_back(seen_own_robot(1, ball - Vec2{kHolderM, 0}));
  std::vector<Vec2> own_spots = ours;
  own_spots.insert(own_spots.end(), theirs.begin(), theirs.end());
  std::size_t next_spot = 0;
  for (int id = 0; id < s.robots; ++id) {
    if (s.owner == BallOwner::kOurs && id == 1) continue;
    if (next_spot >= own_spots.size()) return std::nullopt;
    b.own.push_back(seen_own_robot(id, own_spots[next_spot++]));
  }
  std::sort(
      b.own.begin(), b.own.end(),
      [](const stp::world::OwnRobot& a, const stp::world::OwnRobot& c) { return a.id < c.id; });
  int need_ours = s.opponents_our_half, need_theirs = s.robots - s.opponents_our_half;
  if (s.owner == BallOwner::kTheirs) {
    const Vec2 holder = ball + Vec2{kHolderM, 0};
    (holder.x < 0 ? need_ours : need_theirs) -= 1;
    b.opponents.push_back(seen_opponent(0, holder));
  }
  if (need_ours < 0 || need_theirs < 0) return std::nullopt;
  if (need_ours > static_cast<int>(ours.size()) || need_theirs > static_cast<int>(theirs.size()))
    return std::nullopt;
  for (int i = 0; i < need_ours; ++i)
    b.opponents.push_back(
        seen_opponent(static_cast<int>(b.opponents.size()), ours[static_cast<std::size_t>(i)]));
  for (int i = 0; i < need_theirs; ++i)
    b.opponents.push_back(
        seen_opponent(static_cast<int>(b.opponents.size()), theirs[static_cast<std::size_t>(i)]));
  b.proximity = stp::world::ball_proximity(b);
  return b;
}

std::vector<double> centres(double extent_m, double cell_m) {
  const int n = std::max(1, static_cast<int>(std::ceil(extent_m / cell_m - 1e-9)));
  std::vector<double> out;
  const double step = extent_m / n;  // at most cell_m
  for (int i = 0; i < n; ++i) out.push_back(-extent_m / 2 + (i + 0.5) * step);
  return out;
}

}  // namespace

stp::world::OwnRobot seen_own_robot(int id, Vec2 pos_m, Vec2 vel_mps) {
  stp::world::OwnRobot r;
  r.id = id;
  r.pos_m = pos_m;
  r.vel_mps = vel_mps;
  r.seen = true;
  return r;
}

stp::world::Opponent seen_opponent(int track, Vec2 pos_m, Vec2 vel_mps) {
  stp::world::Opponent o;
  o.track_id = track;
  o.pos_m = pos_m;
  o.vel_mps = vel_mps;
  o.seen = true;
  return o;
}

const char* to_string(RefereeSituation r) {
  switch (r) {
    case RefereeSituation::kRunning:
      return "running";
    case RefereeSituation::kStopped:
      return "stopped";
    case RefereeSituation::kOurKickoff:
      return "our_kickoff";
    case RefereeSituation::kTheirKickoff:
      return "their_kickoff";
    case RefereeSituation::kOurFreeKick:
      return "our_freekick";
    case RefereeSituation::kTheirFreeKick:
      return "their_freekick";
    case RefereeSituation::kOurIndirect:
      return "our_indirect";
    case RefereeSituation::kTheirIndirect:
      return "their_indirect";
    case RefereeSituation::kOurPenalty:
      return "our_penalty";
    case RefereeSituation::kTheirPenalty:
      return "their_penalty";
  }
  return "?";
}

const char* to_string(BallOwner o) {
  switch (o) {
    case BallOwner::kOurs:
      return "ours";
    case BallOwner::kTheirs:
      return "theirs";
    case BallOwner::kLoose:
      return "loose";
  }
  return "?";
}

std::int64_t CoverageResult::states() const {
  std::int64_t n = 0;
  for (const CoverageSituation& s : situations)
    n += std::count_if(s.count.begin(), s.count.end(), [](int c) { return c >= 0; });
  return n;
}

std::int64_t CoverageResult::holes() const {
  std::int64_t n = 0;
  for (const CoverageSituation& s : situations) n += std::count(s.count.begin(), s.count.end(), 0);
  return n;
}

std::int64_t CoverageResult::crowded() const {
  std::int64_t n = 0;
  for (const CoverageSituation& s : situations)
    n += std::count_if(s.count.begin(), s.count.end(), [&](int c) { return c > many; });
  return n;
}

std::vector<std::int64_t> CoverageResult::states_per_play() const {
  std::vector<std::int64_t> out(plays.size(), 0);
  for (const CoverageSituation& s : situations)
    for (std::size_t j = 0; j < plays.size(); ++j)
      out[j] += std::count(s.applies[j].begin(), s.applies[j].end(), true);
  return out;
}

CoverageResult playbook_coverage(const stp::plays::Playbook& playbook,
                                 const CoverageConfig& config) {
  CoverageResult result;
  result.playbook = playbook.name;
  for (const stp::plays::PlaybookEntry& e : playbook.entries) result.plays.push_back(e.play.name);
  result.xs_m = centres(config.field.length_m, config.cell_m);
  result.ys_m = centres(config.field.width_m, config.cell_m);
  const int n_plays = static_cast<int>(playbook.entries.size());
  result.many = config.many > 0 ? config.many : (n_plays + 1) / 2;
  stp::world::Predicates prototype(config.predicates);
  stp::plays::watch_predicates(playbook, prototype);
  const sim::wire::TickRate rate{};
  const std::int64_t frame_ticks = std::max<std::int64_t>(1, rate.ticks(1.0 / 30));
  const int frames = std::max(1, static_cast<int>(std::ceil(config.settle_s * 30)));
  const std::size_t cells = result.xs_m.size() * result.ys_m.size();
  for (int r = 0; r < kRefereeSituations; ++r)
    for (int o = 0; o < kBallOwners; ++o)
      for (int n = 0; n <= config.robots_per_team; ++n) {
        CoverageSituation s{static_cast<RefereeSituation>(r), static_cast<BallOwner>(o), n,
                            std::vector<int>(cells, -1),
                            std::vector<std::vector<bool>>(static_cast<std::size_t>(n_plays),
                                                           std::vector<bool>(cells, false))};
        const StateSpec spec{game_state(s.referee), s.owner, n, config.robots_per_team};
        std::size_t cell = 0;
        for (double y : result.ys_m)
          for (double x : result.xs_m) {
            std::optional<Belief> belief = state_belief(spec, {x, y}, config);
            if (belief) {
              stp::world::Predicates predicates = prototype;
              for (int k = 0; k < frames; ++k) {
                belief->time = sim::wire::Time{k * frame_ticks};
                predicates.update(*belief);
              }
              int count = 0;
              for (int j = 0; j < n_plays; ++j) {
                if (!stp::plays::applicable(playbook.entries[static_cast<std::size_t>(j)].play,
                                            predicates))
                  continue;
                s.applies[static_cast<std::size_t>(j)][cell] = true;
                ++count;
              }
              s.count[cell] = count;
            }
            ++cell;
          }
        result.situations.push_back(std::move(s));
      }
  return result;
}

Json to_json(const CoverageResult& r) {
  Json j;
  j["format"] = "stp-arena-coverage";
  j["version"] = 1;
  j["playbook"] = r.playbook;
  j["grid"] = {{"xs_m", r.xs_m}, {"ys_m", r.ys_m}};
  const std::int64_t states = r.states();
  j["states"] = states;
  j["holes"] = r.holes();
  j["many"] = r.many;
  j["crowded"] = r.crowded();
  const std::vector<std::int64_t> per_play = r.states_per_play();
  Json plays = Json::array(), never = Json::array();
  for (std::size_t i = 0; i < r.plays.size(); ++i) {
    plays.push_back({{"play", r.plays[i]},
                     {"states", per_play[i]},
                     {"share", states > 0 ? static_cast<double>(per_play[i]) / states : 0.0}});
    if (per_play[i] == 0) never.push_back(r.plays[i]);
  }
  j["plays"] = plays;
  j["never_applicable"] = never;
  Json situations = Json::array();
  for (const CoverageSituation& s : r.situations) {
    situations.push_back({{"referee", to_string(s.referee)},
                          {"ball", to_string(s.owner)},
                          {"opponents_our_half", s.opponents_our_half},
                          {"holes", std::count(s.count.begin(), s.count.end(), 0)},
                          {"count", s.count}});
  }
  j["situations"] = situations;
  return j;
}

}  // namespace arena
