// The play engine; see play_engine.h.
#include "stp/plays/play_engine.h"

namespace stp::plays {

const char* to_string(PlayEndCause c) {
  switch (c) {
    case PlayEndCause::kDone:
      return "done";
    case PlayEndCause::kSequenceFinished:
      return "sequence_finished";
    case PlayEndCause::kActiveFailed:
      return "active_failed";
    case PlayEndCause::kTimeout:
      return "timeout";
    case PlayEndCause::kGoalFor:
      return "goal_for";
    case PlayEndCause::kGoalAgainst:
      return "goal_against";
    case PlayEndCause::kPenaltyFor:
      return "penalty_for";
    case PlayEndCause::kPenaltyAgainst:
      return "penalty_against";
    case PlayEndCause::kFreeKickFor:
      return "free_kick_for";
    case PlayEndCause::kFreeKickAgainst:
      return "free_kick_against";
    case PlayEndCause::kBreak:
      return "break";
  }
  return "done";
}

namespace {

std::vector<double> initial_weights(const Playbook& book) {
  std::vector<double> w;
  for (const PlaybookEntry& e : book.entries) w.push_back(e.weight);
  return w;
}

PlayEndCause cause_of(EndCause c) {
  switch (c) {
    case EndCause::kDone:
      return PlayEndCause::kDone;
    case EndCause::kSequenceFinished:
      return PlayEndCause::kSequenceFinished;
    case EndCause::kActiveFailed:
      return PlayEndCause::kActiveFailed;
    case EndCause::kTimeout:
      return PlayEndCause::kTimeout;
  }
  return PlayEndCause::kDone;
}

bool in_break(const world::GameState& g) {
  return g.run == world::RunState::kHalted || g.half_time || g.timeout;
}

bool is_goal_or_penalty(PlayEndCause c) {
  return c == PlayEndCause::kGoalFor || c == PlayEndCause::kGoalAgainst ||
         c == PlayEndCause::kPenaltyFor || c == PlayEndCause::kPenaltyAgainst;
}

}  // namespace

PlayEngine::PlayEngine(const Playbook& playbook, const PlayEngineConfig& config)
    : playbook_(playbook),
      config_(config),
      rule_(config.adaptation, initial_weights(playbook)),
      selections_(playbook.entries.size(), 0) {}

// A referee award is seen in the game state: a score that went up, or a restart newly awarded.
std::optional<std::pair<PlayResult, PlayEndCause>> PlayEngine::referee_outcome(
    const world::GameState& g) {
  const std::optional<world::GameState> last = last_game_;
  last_game_ = g;
  if (!last) return std::nullopt;
  if (g.our_goals > last->our_goals) return {{PlayResult::kSucceeded, PlayEndCause::kGoalFor}};
  if (g.their_goals > last->their_goals) return {{PlayResult::kFailed, PlayEndCause::kGoalAgainst}};
  const bool new_restart =
      g.restart_pending() && (!last->restart_pending() || last->restart != g.restart ||
                              last->restart_ours != g.restart_ours);
  if (!new_restart) return std::nullopt;
  switch (g.restart) {
    case world::Restart::kPenalty:
      return g.restart_ours ? std::pair{PlayResult::kSucceeded, PlayEndCause::kPenaltyFor}
                            : std::pair{PlayResult::kFailed, PlayEndCause::kPenaltyAgainst};
    case world::Restart::kDirectFreeKick:
    case world::Restart::kIndirectFreeKick:
      return g.restart_ours ? std::pair{PlayResult::kCompleted, PlayEndCause::kFreeKickFor}
                            : std::pair{PlayResult::kAborted, PlayEndCause::kFreeKickAgainst};
    case world::Restart::kKickoff:  // after a goal, already judged; at a half's start, nothing
    case world::Restart::kNone:
      return std::nullopt;
  }
  return std::nullopt;
}

void PlayEngine::update_rule(PlayRecord& record, PlayResult result) {
  if (!rule_.update(record.play, result, record.probability)) ++diagnostics_.rejected_updates;
}

void PlayEngine::finish(PlayResult result, PlayEndCause cause, double now_s) {
  if (!running_ || history_.empty()) return;
  PlayRecord& r = history_.back();
  r.end_s = now_s;
  r.result = result;
  r.cause = cause;
  r.credited = now_s - r.start_s >= config_.credit.min_run_s;
  if (r.credited) update_rule(r, result);
  running_.reset();
}

void PlayEngine::credit_late(PlayResult result, PlayEndCause cause, double now_s) {
  // The previous play: the last one that ended before the running one started.
  const std::size_t n = history_.size();
  const std::size_t prev = running_ ? n - 2 : n - 1;
  if (n < (running_ ? 2u : 1u)) return;
  PlayRecord& p = history_[prev];
  const double window =
      is_goal_or_penalty(cause) ? config_.credit.goal_window_s : config_.credit.blame_window_s;
  if (!p.end_s || p.late_result || now_s - *p.end_s > window) return;
  p.late_result = result;
  update_rule(p, result);
}

bool PlayEngine::start(const world::Belief& belief, const world::Predicates& predicates,
                       sim::wire::RandomStream& selection) {
  std::vector<bool> ok;
  for (const PlaybookEntry& e : playbook_.entries) ok.push_back(applicable(e.play, predicates));
  const std::optional<PlaySelection> pick = rule_.select(ok, selection);
  if (!pick) return false;
  running_.emplace(playbook_.entries[pick->play].play, belief, config_.executor);
  std::vector<std::size_t> choice;
  for (std::size_t i = 0; i < ok.size(); ++i)
    if (ok[i]) choice.push_back(i);
  history_.push_back({pick->play,
                      playbook_.entries[pick->play].play.name,
                      belief.time_s(),
                      pick->probability,
                      {},
                      {},
                      {},
                      false,
                      {},
                      std::move(choice)});
  ++selections_[pick->play];
  return true;
}

EngineFrame PlayEngine::step(const world::Belief& belief, const world::Predicates& predicates,
                             std::span<const int> robots, DecisionStreams& streams) {
  EngineFrame out;
  const double now = belief.time_s();
  if (const auto award = referee_outcome(belief.game)) {
    const bool current_counts =
        running_ && !history_.empty() && now - history_.back().start_s >= config_.credit.min_run_s;
    if (!current_counts) credit_late(award->first, award->second, now);
    if (running_) {
      finish(award->first, award->second, now);
      out.ended = history_.size() - 1;
    }
  }
  if (in_break(belief.game)) {
    if (running_) {
      history_.back().end_s = now;
      history_.back().result = PlayResult::kAborted;
      history_.back().cause = PlayEndCause::kBreak;
      running_.reset();
      out.ended = history_.size() - 1;
    }
    return out;
  }
  if (!running_) {
    if (start(belief, predicates, streams.selection())) {
      out.started = history_.size() - 1;
    } else {
      ++diagnostics_.frames_without_play;
      return out;
    }
  }
  ExecutionFrame frame = running_->step(belief, predicates, robots, streams);
  out.tasks = std::move(frame.tasks);
  if (frame.ended) {
    finish(frame.ended->result, cause_of(frame.ended->cause), now);
    out.ended = history_.size() - 1;
  }
  return out;
}

void PlayEngine::resume(const std::vector<PlayCredit>& credits,
                        const std::optional<ResumedPlay>& play, const world::Belief& belief,
                        const world::Belief& at_start) {
  for (const PlayCredit& c : credits) {
    if (c.entry < playbook_.entries.size()) rule_.update(c.entry, c.result, c.probability);
  }
  last_game_ = belief.game;
  if (!play || play->entry >= playbook_.entries.size()) return;
  const Play& p = playbook_.entries[play->entry].play;
  running_.emplace(p, belief, config_.executor);
  running_->resume(play->step, play->roles, play->start_s, at_start);
  PlayRecord record;
  record.play = play->entry;
  record.name = p.name;
  record.start_s = play->start_s;
  record.probability = play->probability;
  history_.push_back(std::move(record));
}

std::vector<PlayUsage> PlayEngine::usage() const {
  std::vector<PlayUsage> out;
  int total = 0;
  for (int s : selections_) total += s;
  const std::vector<double> w = rule_.weights();
  for (std::size_t i = 0; i < playbook_.entries.size(); ++i) {
    out.push_back({playbook_.entries[i].play.name, w[i], selections_[i],
                   total > 0 ? static_cast<double>(selections_[i]) / total : 0.0});
  }
  return out;
}

}  // namespace stp::plays
