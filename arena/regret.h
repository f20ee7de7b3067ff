// The adaptation regret report (issue 6, section 4; paper section 5.4 and Tables 9 and 10): how
// well play-weight adaptation did against an opponent, compared with the best fixed offensive
// play in hindsight.
//
// An offensive play is a playbook entry every one of whose APPLICABLE lines requires `offense`.
// For each offensive play j, a baseline team is the same team with j its only offensive play
// (the other offensive entries removed, all else equal, weights fixed): its matches against the
// opponent on the report's seeds give j's mean reward per selection (the one reward table,
// stp/plays/outcome_reward.h). The adaptive team (one per rule with --rules) plays the same seeds
// and colours; its offensive selections in order, each with the reward of the result its weight
// was updated with, give its cumulative reward, and the regret after k selections is
// k * (best baseline mean) - (its reward over its first k selections): the pseudo-regret against
// the best fixed arm, as in the bandit literature (Auer et al. 2002). The curve is the mean over
// the runs (seeds x colours) with a 95 % normal band, up to the shortest run's length.
// The report also gives each rule's Tables 9 and 10 (mean weight, selections, selection %, at
// half time and at the end), the trajectory of each offensive play's weight over the
// selections (mean over the runs; the journal's records carry the weights after each play,
// match_record.h) and whether the rule ranks the plays as the baselines do.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "arena/json_reader.h"
#include "arena/statistics.h"
#include "arena/tournament_spec.h"
#include "stp/plays/adaptation_rule.h"
#include "stp/plays/play_engine.h"

namespace arena {

// The offensive entries of a playbook, by index.
std::vector<std::size_t> offensive_entries(const stp::plays::Playbook& book);

// One run of a team: its offensive selections in order and their rewards.
struct SelectionRun {
  std::vector<std::string> plays;
  std::vector<double> rewards;
};

// The weight of every playbook entry after each play record's updates, by record: the rule
// replayed over the history. The play engine (stp/plays/play_engine.h) keeps no weights in its
// records, so the trajectory is reconstructed here from what it does keep, in the order the
// engine applies the updates: a record's own result when it was credited, then the late result
// a referee outcome credited to it, before the next record's; a record without either leaves the
// weights as they were. The rule's update ignores the random stream, so the replay is exact.
// Empty when the config does not validate.
std::vector<std::vector<double>> weights_after_each_record(
    const stp::plays::AdaptationConfig& adaptation, const stp::plays::Playbook& book,
    const std::vector<stp::plays::PlayRecord>& history);

struct RegretCurve {
  std::vector<double> mean;  // by selection k = 1 .. K
  std::vector<double> low;   // 95 % normal band of the mean
  std::vector<double> high;
  int runs = 0;
};

// The pseudo-regret curve of `runs` against a fixed arm with mean reward `best`.
RegretCurve regret_curve(const std::vector<SelectionRun>& runs, double best);

struct PlayBaseline {
  std::string play;
  int selections = 0;
  double mean_reward = 0.0;
  std::optional<Interval> ci;  // 95 % bootstrap of the mean reward per selection
};

struct TableRow {
  std::string play;
  double weight = 0.0;  // mean over runs
  double selections = 0.0;
  double selection_percent = 0.0;
};

// An offensive play's weight against the number of offensive selections: mean[0] is its
// playbook weight, mean[k] its weight after the adaptive team's k-th offensive selection, the
// mean over the runs, up to the shortest run's length.
struct WeightTrajectory {
  std::string play;
  std::vector<double> mean;
};

struct RuleResult {
  std::string rule;
  RegretCurve regret;
  // One per offensive play, in playbook order; empty when the journal lines carry no weights.
  std::vector<WeightTrajectory> weights;
  double mean_reward = 0.0;         // per offensive selection
  std::vector<TableRow> half_time;  // offensive plays only, like Tables 9 and 10
  std::vector<TableRow> end;
  std::vector<std::string> ranking;  // offensive plays by mean final weight, best first
};

struct OpponentRegret {
  std::string opponent;
  std::vector<PlayBaseline> baselines;  // best first
  std::vector<RuleResult> rules;
};

struct RegretSetup {
  std::filesystem::path team;
  std::vector<std::filesystem::path> opponents;
  std::vector<std::uint64_t> seeds;
  std::vector<stp::plays::RuleKind> rules;  // empty: the team's own rule
  MatchConfig match;
  Json match_json = Json::object();
};

// The tournament: teams "adaptive_<rule>" per rule, then "fixed<k>" per offensive entry k, then
// the opponents; every team but the opponents plays every opponent.
Result<TournamentSpec> regret_spec(const RegretSetup& setup);

// The report from the finished tournament's journal (lines with records, spec.journal_records).
std::vector<OpponentRegret> regret_report(const TournamentSpec& spec,
                                          const std::vector<Json>& entries);

Json to_json(const std::vector<OpponentRegret>& report);
std::string format_regret(const std::vector<OpponentRegret>& report);

}  // namespace arena
