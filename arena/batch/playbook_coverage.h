// Playbook coverage (paper, section 6.3: checking a playbook by hand is "a difficult and tedious
// process"): every play's APPLICABLE evaluated over a systematic grid of game states, to find the
// states where no play applies (the team would stand still), the plays that never apply, and the
// states where many compete.
//
// A game state is a referee situation (the game running, stopped, or one of the eight restarts
// called for one side), who has the ball (us, them, nobody), how many of the five opponents are
// in our half, and where the ball lies, on a grid of cells at most 0.1 m across that covers the
// field inside its walls (team frame: we attack +x). Each state is built as a belief: the ball at
// rest at the cell's centre; for our ball, robot 1 on it from our side; for theirs, an opponent
// on it from their side; every other robot on fixed spots away from the ball, in the half the
// opponent count asks for. The team's predicates (with the playbook's calls registered, as a
// team does when it loads it) are updated with the state, unchanged, for settle_s, longer than
// every hold time of their hysteresis, so each answer is the one the state earns when it lasts.
// A combination that cannot happen (our half holding no opponent while their robot has the
// ball there) is not a state.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "arena/io/json_reader.h"
#include "sim/wire/field_geometry.h"
#include "stp/plays/playbook.h"
#include "stp/world/belief.h"
#include "stp/world/predicates.h"

namespace arena {

enum class RefereeSituation {
  kRunning,
  kStopped,
  kOurKickoff,
  kTheirKickoff,
  kOurFreeKick,
  kTheirFreeKick,
  kOurIndirect,
  kTheirIndirect,
  kOurPenalty,
  kTheirPenalty,
};
inline constexpr int kRefereeSituations = 10;
enum class BallOwner { kOurs, kTheirs, kLoose };
inline constexpr int kBallOwners = 3;

const char* to_string(RefereeSituation r);
const char* to_string(BallOwner o);

struct CoverageConfig {
  double cell_m = 0.1;      // grid spacing, (0, 0.1]
  int robots_per_team = 5;  // opponents counted 0 .. this in our half
  double settle_s = 0.5;    // the state held this long before the plays are asked
  int many = 0;             // a state where more than this many plays apply is "crowded";
                            // 0: half the playbook, rounded up
  sim::wire::FieldGeometry field;
  stp::world::PredicatesConfig predicates;
};

// One situation: everything but the ball's position.
struct CoverageSituation {
  RefereeSituation referee = RefereeSituation::kRunning;
  BallOwner owner = BallOwner::kLoose;
  int opponents_our_half = 0;
  // Per grid cell (row-major, y rows then x columns): how many plays apply, or -1 where the
  // combination cannot happen.
  std::vector<int> count;
  // Per play, per cell: whether it applies.
  std::vector<std::vector<bool>> applies;
};

struct CoverageResult {
  std::string playbook;
  std::vector<std::string> plays;  // the playbook's entries, in order
  std::vector<double> xs_m, ys_m;  // cell centres
  int many = 0;
  std::vector<CoverageSituation> situations;  // referee, then owner, then opponent count

  std::int64_t states() const;   // possible states
  std::int64_t holes() const;    // possible states where no play applies
  std::int64_t crowded() const;  // states where more than `many` plays apply
  // Per play: the possible states where it applies.
  std::vector<std::int64_t> states_per_play() const;
};

// A robot of a coverage state, seen in the frame (both the grid and the logs build beliefs of
// them).
stp::world::OwnRobot seen_own_robot(int id, sim::wire::Vec2 pos_m, sim::wire::Vec2 vel_mps = {});
stp::world::Opponent seen_opponent(int track, sim::wire::Vec2 pos_m, sim::wire::Vec2 vel_mps = {});

// coverage.json: the grid, the totals, each play's share of the possible states, the plays that
// never apply, and per situation its counts (row-major; -1 where impossible) and hole count.
Json to_json(const CoverageResult& result);

CoverageResult playbook_coverage(const stp::plays::Playbook& playbook,
                                 const CoverageConfig& config = {});

}  // namespace arena
