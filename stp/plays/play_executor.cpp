// Play execution; see play_executor.h.
#include "stp/plays/play_executor.h"

#include <algorithm>

#include "stp/eval/aim.h"
#include "stp/eval/shapes.h"
#include "stp/plays/language/tactic_line.h"
#include "stp/plays/placement_assignment.h"
#include "stp/tactics/tactic_registry.h"

namespace stp::plays {

const char* to_string(EndCause c) {
  switch (c) {
    case EndCause::kDone:
      return "done";
    case EndCause::kSequenceFinished:
      return "sequence_finished";
    case EndCause::kActiveFailed:
      return "active_failed";
    case EndCause::kTimeout:
      return "timeout";
  }
  return "done";
}

bool holds(const Conjunction& c, const world::Predicates& predicates) {
  for (const Literal& l : c)
    if (predicates.value(l.call) == l.negated) return false;
  return true;
}

bool applicable(const Play& play, const world::Predicates& predicates) {
  for (const Conjunction& c : play.applicable)
    if (holds(c, predicates)) return true;
  return false;
}

namespace {

tactics::TacticSpec parse_fixed(const char* line) {
  return *parse_tactic_line(line).spec;
}

// The robot's role tactic already takes the action the chance calls for (a `shoot` role with a
// shot open, a `clear` role deep in our half). It keeps its own tactic then: a fresh copy would
// lose the role's hysteresis and its kick watch, and the play would never see the kick that
// completes its sequence (section 5.3: the active tactic's success steps the play).
bool already_taking(const tactics::Tactic& role_tactic, Opportunity action) {
  return role_tactic.name() == (action == Opportunity::kShoot ? "shoot" : "clear");
}

// A robot's radius as an obstacle to a shot (the 2004 rules' 180 mm robots).
constexpr double kShotObstacleRadiusM = 0.09;

// The opponent's open angle at our goal mouth past our robots: what `best_shot` maximises.
double open_shot_rad(const world::Opponent& o, const world::Belief& belief) {
  const double half_goal = 0.5 * belief.field.goal_width_m;
  const eval::Segment mouth{{-belief.field.half_length(), -half_goal},
                            {-belief.field.half_length(), half_goal}};
  std::vector<eval::Circle> ours;
  for (const world::OwnRobot& r : belief.own) ours.push_back({r.pos_m, kShotObstacleRadiusM});
  const std::optional<eval::AimResult> aim = eval::aim(o.pos_m, mouth, ours);
  return aim ? aim->width_rad : 0.0;
}

// What the criterion minimises, in metres (best_shot: its open angle at 1 m, so the switching
// hysteresis orole_switch_m reads as a distance for every criterion).
double criterion_distance(OpponentCriterion c, const world::Opponent& o,
                          const world::Belief& belief) {
  switch (c) {
    case OpponentCriterion::kClosestToBall:
      return (o.pos_m - belief.ball.pos_m).norm();
    case OpponentCriterion::kClosestToOurGoal:
      return (o.pos_m - belief.our_goal()).norm();
    case OpponentCriterion::kClosestToTheirGoal:
      return (o.pos_m - belief.their_goal()).norm();
    case OpponentCriterion::kBestShot:
      return -open_shot_rad(o, belief);
    case OpponentCriterion::kClosestToShot: {
      const eval::Segment shot{belief.ball.pos_m, belief.their_goal()};
      return (eval::closest_point(shot, o.pos_m) - o.pos_m).norm();
    }
    case OpponentCriterion::kMostUpfield:
      return o.pos_m.x;
    case OpponentCriterion::kMostDownfield:
      return -o.pos_m.x;
    case OpponentCriterion::kGoalie:
      // The one in their defense area; else the deepest toward their goal line.
      return (belief.field.in_defense_area(o.pos_m, 1) ? -10.0 : 0.0) - o.pos_m.x;
    case OpponentCriterion::kBestPass:
      return (o.pos_m - belief.ball.pos_m).norm();
  }
  return 0.0;
}

// CMDragons'02's criteria leave their goalie (the opponent in their defense area) to the others;
// its `best_pass` takes only an opponent with a shot of at least 0.2442 rad (14 degrees) open.
constexpr double kBestPassMinOpenRad = 0.2442;

bool may_fill(OpponentCriterion c, const world::Opponent& o, const world::Belief& belief) {
  const bool goalie = belief.field.in_defense_area(o.pos_m, 1);
  switch (c) {
    case OpponentCriterion::kClosestToBall:
    case OpponentCriterion::kClosestToOurGoal:
    case OpponentCriterion::kClosestToTheirGoal:
    case OpponentCriterion::kGoalie:
      return true;
    case OpponentCriterion::kBestPass:
      return !goalie && open_shot_rad(o, belief) >= kBestPassMinOpenRad;
    case OpponentCriterion::kBestShot:
    case OpponentCriterion::kClosestToShot:
    case OpponentCriterion::kMostUpfield:
    case OpponentCriterion::kMostDownfield:
      return !goalie;
  }
  return true;
}

// The robots take their places for a kickoff or a penalty: called and not yet ready, or
// expected while stopped. The referee judges them all placed at once (placement_assignment.h).
bool placing(const world::GameState& game) {
  using world::Restart;
  return game.run != world::RunState::kRestartReady &&
         (game.prepares(Restart::kKickoff) || game.prepares(Restart::kPenalty));
}

}  // namespace

PlayExecutor::PlayExecutor(const Play& play, const world::Belief& start,
                           const PlayExecutorConfig& config)
    : play_(play),
      config_(config),
      started_s_(start.time_s()),
      roles_(play.roles.size()),
      assignment_(play.roles.size()),
      opportunity_(config.opportunism) {
  int max_role = 0;
  for (const Role& r : play_.roles) max_role = std::max(max_role, r.number);
  bindings_.role_robot.resize(static_cast<std::size_t>(max_role) + 1);
  start_step(start);
}

void PlayExecutor::start_step(const world::Belief& belief) {
  for (std::size_t r = 0; r < play_.roles.size(); ++r) {
    const std::vector<tactics::TacticSpec>& seq = play_.roles[r].tactics;
    const std::size_t index = std::min(step_, seq.size() - 1);
    // A role whose sequence has ended keeps its last tactic running, with its state.
    if (roles_[r].tactic && step_ > 0 && index == std::min(step_ - 1, seq.size() - 1)) continue;
    const tactics::TacticSpec spec = tactics::bind_sides(seq[index], belief);
    roles_[r] = {tactics::make_tactic(spec, config_.tactics), to_string(seq[index])};
  }
}

void PlayExecutor::resume(std::size_t step, const std::vector<std::optional<int>>& roles,
                          double started_s, const world::Belief& belief) {
  std::size_t longest = 1;
  for (const Role& r : play_.roles) longest = std::max(longest, r.tactics.size());
  step_ = std::min(step, longest - 1);
  started_s_ = started_s;
  for (std::size_t r = 0; r < assignment_.size(); ++r)
    assignment_[r] = r < roles.size() ? roles[r] : std::nullopt;
  for (RoleRun& run : roles_) run.tactic.reset();
  start_step(belief);
}

std::optional<PlayEnd> PlayExecutor::check_done(const world::Predicates& predicates,
                                                const world::Belief& belief) {
  for (const DoneCondition& d : play_.done)
    if (holds(d.when, predicates)) return PlayEnd{d.result, EndCause::kDone};
  const double timeout = play_.timeout_s.value_or(config_.default_timeout_s);
  if (timeout > 0.0 && belief.time_s() - started_s_ >= timeout)  // TIMEOUT 0: none
    return PlayEnd{PlayResult::kAborted, EndCause::kTimeout};
  return std::nullopt;
}

void PlayExecutor::bind_opponents(const world::Belief& belief) {
  std::vector<bool> taken(belief.opponents.size(), false);
  const auto pick = [&](OpponentCriterion criterion,
                        std::optional<int> holder) -> std::optional<int> {
    std::optional<std::size_t> best;
    std::optional<std::size_t> held;
    for (std::size_t k = 0; k < belief.opponents.size(); ++k) {
      if (taken[k]) continue;
      if (!may_fill(criterion, belief.opponents[k], belief)) continue;
      if (holder && belief.opponents[k].track_id == *holder) held = k;
      if (!best || criterion_distance(criterion, belief.opponents[k], belief) <
                       criterion_distance(criterion, belief.opponents[*best], belief))
        best = k;
    }
    if (!best) return std::nullopt;
    if (held &&
        criterion_distance(criterion, belief.opponents[*held], belief) <=
            criterion_distance(criterion, belief.opponents[*best], belief) + config_.orole_switch_m)
      best = held;
    taken[*best] = true;
    return belief.opponents[*best].track_id;
  };
  if (play_.oroles.empty()) {
    // Without OROLE lines a `mark n` still has an opponent: n-th closest to the ball.
    std::vector<std::optional<int>> out;
    for (std::size_t n = 0; n < belief.opponents.size(); ++n) {
      const std::optional<int> holder = bindings_.opponent_of_role(static_cast<int>(n));
      out.push_back(pick(OpponentCriterion::kClosestToBall, holder));
    }
    bindings_.opponent_track = out;
    return;
  }
  int max_index = 0;
  for (const OpponentRole& o : play_.oroles) max_index = std::max(max_index, o.index);
  std::vector<std::optional<int>> out(static_cast<std::size_t>(max_index) + 1);
  for (const OpponentRole& o : play_.oroles)
    out[static_cast<std::size_t>(o.index)] = pick(o.criterion, bindings_.opponent_of_role(o.index));
  bindings_.opponent_track = out;
}

// The paper (section 5.3): the play completes when "the final active tactic in the play's
// sequence" completes, not the active role's own last one: a pass or a shoot at a deflector is
// followed by the receiver's receive_pass or receive_deflection in another role.
bool PlayExecutor::active_tactic_after(std::size_t step) const {
  for (const Role& role : play_.roles) {
    for (std::size_t s = step + 1; s < role.tactics.size(); ++s)
      if (tactics::make_tactic(role.tactics[s])->active()) return true;
  }
  return false;
}

// A role whose sequence has ended keeps its last tactic, but the step's active tactic is that
// of a role still in its sequence (the receiver's, once the pass is made), when there is one.
std::optional<std::size_t> PlayExecutor::active_role() const {
  std::optional<std::size_t> kept;
  for (std::size_t r = 0; r < roles_.size(); ++r) {
    if (!roles_[r].tactic || !roles_[r].tactic->active()) continue;
    if (step_ < play_.roles[r].tactics.size()) return r;
    if (!kept) kept = r;
  }
  return kept;
}

ExecutionFrame PlayExecutor::step(const world::Belief& belief, const world::Predicates& predicates,
                                  std::span<const int> robots, DecisionStreams& streams) {
  ExecutionFrame out;
  if (!ended_) ended_ = check_done(predicates, belief);
  bind_opponents(belief);

  // Role assignment, in priority order, by each role's tactic cost for each robot.
  std::vector<std::vector<double>> cost(roles_.size(), std::vector<double>(robots.size()));
  for (std::size_t r = 0; r < roles_.size(); ++r) {
    for (std::size_t k = 0; k < robots.size(); ++k) {
      const tactics::TacticContext ctx{belief, robots[k], bindings_, streams.tactic(robots[k])};
      cost[r][k] = roles_[r].tactic->estimated_time_s(ctx);
    }
  }
  assignment_ = !play_.fixed_roles && placing(belief.game)
                    ? assign_placement_roles(cost, robots, assignment_, config_.roles)
                    : assign_roles(cost, robots, assignment_, config_.roles, play_.fixed_roles);
  std::fill(bindings_.role_robot.begin(), bindings_.role_robot.end(), std::nullopt);
  for (std::size_t r = 0; r < roles_.size(); ++r)
    bindings_.role_robot[static_cast<std::size_t>(play_.roles[r].number)] = assignment_[r];

  // Opportunism: a robot with a chance takes it instead of its role's tactic.
  const std::optional<OpportunityChance> chance = opportunity_.update(belief, robots);
  if (chance != chance_ && (!chance || !chance_ || chance->robot_id != chance_->robot_id ||
                            chance->action != chance_->action)) {
    opportunist_ =
        chance ? tactics::make_tactic(
                     parse_fixed(chance->action == Opportunity::kShoot ? "shoot A" : "clear"),
                     config_.tactics)
               : nullptr;
  }
  chance_ = chance;

  std::optional<tactics::TacticStatus> active_status;
  const std::optional<std::size_t> active = active_role();
  for (std::size_t r = 0; r < roles_.size(); ++r) {
    if (!assignment_[r]) continue;
    const int robot = *assignment_[r];
    const tactics::TacticContext ctx{belief, robot, bindings_, streams.tactic(robot)};
    RobotTask task{robot, play_.roles[r].number, roles_[r].line, {}, false};
    if (chance_ && chance_->robot_id == robot && opportunist_ &&
        !already_taking(*roles_[r].tactic, chance_->action)) {
      // The robot still holds its role (it goes back to it when the chance is gone), but while
      // it takes the chance it plays none of the play's roles (play_executor.h: role 0).
      task.role = 0;
      task.output = opportunist_->run(ctx);
      task.tactic_line =
          std::string(opportunist_->name()) + (chance_->action == Opportunity::kShoot ? " A" : "");
      task.opportunistic = true;
    } else {
      task.output = roles_[r].tactic->run(ctx);
      if (active && *active == r) active_status = task.output.status;
    }
    out.tasks.push_back(std::move(task));
  }

  // Sequencing: every role steps together when the active tactic succeeds.
  if (!ended_ && active && active_status) {
    if (*active_status == tactics::TacticStatus::kFailed) {
      ended_ = PlayEnd{PlayResult::kAborted, EndCause::kActiveFailed};
    } else if (*active_status == tactics::TacticStatus::kSucceeded) {
      if (active_tactic_after(step_)) {
        ++step_;
        start_step(belief);
      } else {
        ended_ = PlayEnd{PlayResult::kCompleted, EndCause::kSequenceFinished};
      }
    }
  }
  out.ended = ended_;
  std::sort(out.tasks.begin(), out.tasks.end(),
            [](const RobotTask& a, const RobotTask& b) { return a.robot_id < b.robot_id; });
  return out;
}

}  // namespace stp::plays
