// `arena branch`: matches started from one moment of a logged match (docs/branch.md). Frame K of
// the log is read back (run/logged_moment.h); each seed then plays `for_s` seconds from it, the
// world restored (sim::WorldState) and every perceiving team started warm (stp::WarmStart), and
// the outcomes are counted over the seeds: did each team score, who had the ball at the end, which
// plays ran. Each team is the one logged (a team of pinned tactics, "idle" or "none" is rebuilt
// from the log's header; a playbook team, whose playbook the log names but does not hold, must be
// given) or the team config given for its colour. A team keeps the logged play running at K only
// when its playbook is the logged one (same name, and the running play at the same entry);
// otherwise it selects afresh.
//
// The paired form (`--a A.json --b B.json --side COLOUR`) puts A, then B, on the side named by
// --side, the other side unchanged, on every seed: seed i of A and seed i of B start from the
// same moment with the same random streams, so their outcomes are paired. Goal for (the side
// scored) and goal against (the other side scored) are compared by the exact McNemar test (the
// sign test on the discordant seeds), the goal difference (for - against) by Wilcoxon's
// signed-rank test on B - A (statistics.h).
//
// Outcomes are in seed order and independent of --jobs: each seed's run is deterministic.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "arena/batch/statistics.h"
#include "arena/io/json_reader.h"
#include "arena/io/team_setup.h"
#include "arena/log/log_sink.h"
#include "arena/run/logged_moment.h"
#include "arena/run/scenario_run.h"

namespace arena {

struct BranchSpec {
  std::filesystem::path log;
  std::int64_t frame = 0;
  std::array<std::optional<std::filesystem::path>, 2> teams;  // --yellow, --blue (wire::index)
  std::optional<std::filesystem::path> a;                     // the paired form
  std::optional<std::filesystem::path> b;
  std::optional<sim::wire::TeamColour> side;  // the side A and B play (required with them)
  std::vector<std::uint64_t> seeds;
  double for_s = 10.0;
  int jobs = 1;
  // When set, each run's match log is written there: seed-N.jsonl (a-seed-N, b-seed-N paired).
  std::optional<std::filesystem::path> logs;
};

// One colour of a branch: who plays it and how it starts.
struct BranchTeam {
  std::string name;  // the file's stem, or what the log says ("none", "idle", "tactics", ...)
  TeamSetup setup;
  std::optional<stp::WarmStart> warm;  // none: no team, or it starts cold
  std::string start;                   // how it starts, in words, for the reports
};

// Everything the runs of a branch share: the moment and the two teams.
struct BranchPlan {
  LoggedMoment moment;
  Scenario scenario;  // the config, perception and duration of each run
  std::array<BranchTeam, 2> teams;
  RunStart start() const;
};

// Reads the moment and sets up the teams (`setups` by wire::index: a team config file, or
// nothing for the logged team). Errors name the log or the file and key.
Result<BranchPlan> plan_branch(const std::filesystem::path& log, std::int64_t frame,
                               const std::array<std::optional<std::filesystem::path>, 2>& teams,
                               double for_s);
// The plan with the team of `colour` replaced by the team config file `path`.
Result<BranchPlan> with_team(BranchPlan plan, sim::wire::TeamColour colour,
                             const std::filesystem::path& path);

enum class EndPossession { kYellow, kBlue, kContested, kLoose };
const char* to_string(EndPossession p);

struct BranchRun {
  std::uint64_t seed = 0;
  sim::Score goals;  // scored during the run
  EndPossession possession = EndPossession::kLoose;
  std::array<std::vector<std::string>, 2> plays;  // the plays that ran, in order (by index)
  std::string log_digest;
};

// One seed of a plan, its log to `sink`. A team possesses the ball at the end when its nearest
// robot centre is within 0.2 m of the ball and the other team's nearest at least 0.09 m farther
// (the game-quality figures' rule, arena/run/game_quality.h); loose when no robot is within 0.2 m.
BranchRun run_branch_seed(const BranchPlan& plan, std::uint64_t seed, LogSink& sink);

// A proportion over the seeds with its 95 % Wilson interval.
struct Proportion {
  std::int64_t count = 0;
  std::int64_t n = 0;
  std::optional<Interval> ci95;
};
Proportion proportion(std::int64_t count, std::int64_t n);

// McNemar's exact test on paired yes/no outcomes: the discordant seeds, the sign test on them.
struct McNemar {
  std::int64_t a_only = 0;  // yes for A, no for B
  std::int64_t b_only = 0;
  std::int64_t n = 0;  // pairs
  double p = 1.0;
};

struct BranchResult {
  std::string log;  // as given
  std::int64_t frame = 0;
  std::int64_t tick = 0;
  double t_s = 0.0;
  std::string phase;
  sim::Score score;  // at K
  double for_s = 0.0;
  std::array<std::string, 2> names;   // by wire::index
  std::array<std::string, 2> starts;  // how each team started
  std::vector<BranchRun> runs;        // one per seed; A's in the paired form
  // The paired form: B's runs, the side and the two teams' names.
  std::optional<sim::wire::TeamColour> side;
  std::vector<BranchRun> runs_b;
  std::string a_name, b_name;
  std::string a_start, b_start;
};

// Runs every seed (on `jobs` threads); errors name the log or the file.
Result<BranchResult> run_branch(const BranchSpec& spec);

// DIR/branch.json's content: the moment, the teams, every run, and the distributions.
Json to_json(const BranchResult& result);
// The terminal summary.
std::string summary_text(const BranchResult& result);

// The outcome counts the reports show, per colour (wire::index) over `runs`.
struct BranchOutcomes {
  std::array<Proportion, 2> scored;      // the team scored at least once
  std::array<Proportion, 4> possession;  // by EndPossession
  // Per colour: each play that ran, and the seeds it ran on.
  std::array<std::vector<std::pair<std::string, Proportion>>, 2> plays;
};
BranchOutcomes outcomes_of(const std::vector<BranchRun>& runs);

// The paired tests of the two sets of runs for `side`.
struct BranchPairedTests {
  McNemar goal_for;
  McNemar goal_against;
  WilcoxonResult goal_difference;  // of (for - against) B - A
  double mean_difference = 0.0;
};
BranchPairedTests paired_tests(const BranchResult& result);

}  // namespace arena
