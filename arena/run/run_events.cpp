// The events of a run for a scenario's expectations (run_events.h).
#include "arena/run/run_events.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "stp/team.h"
#include "stp/team_probe.h"

namespace arena {

namespace {

using sim::wire::TeamColour;
using sim::wire::Vec2;

constexpr std::array<const char*, 10> kNames = {"touch",    "kick",       "shot",   "goal",
                                                "gap_open", "skill",      "tactic", "play_start",
                                                "play_end", "role_switch"};

// A team has the ball: its robot nearest the ball within this of it (the game-quality
// possession distance: contact plus a robot radius of reach).
double possession_distance_m() {
  return GameQualityConfig{}.possession_distance_m;
}

double distance_to_segment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = ab.dot(ab);
  const double s = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + ab * s)).norm();
}

bool team_has_ball(const sim::WorldTruth& truth, TeamColour team) {
  double nearest = std::numeric_limits<double>::infinity();
  for (const sim::RobotTruth& r : truth.robots)
    if (r.team == team) nearest = std::min(nearest, (r.pos_m - truth.ball.pos_m).norm());
  return nearest <= possession_distance_m();
}

}  // namespace

const char* to_string(RunEventKind kind) {
  return kNames[static_cast<std::size_t>(kind)];
}

std::optional<RunEventKind> run_event_kind(std::string_view name) {
  for (std::size_t i = 0; i < kNames.size(); ++i)
    if (name == kNames[i]) return static_cast<RunEventKind>(i);
  return std::nullopt;
}

// Sampled every centimetre of the mouth: a gap is asked for in tenths of a metre.
double open_goal_width_m(const sim::WorldTruth& truth, const sim::WorldConfig& world, int goal_sign,
                         TeamColour blockers) {
  constexpr double kStepM = 0.01;
  const double half_mouth = world.field.goal_width_m / 2;
  const double line_x = goal_sign * world.field.half_length();
  const double clearance = world.robot.radius_m + world.ball.radius_m;
  const Vec2 ball = truth.ball.pos_m;
  const int samples = static_cast<int>(std::floor(2 * half_mouth / kStepM)) + 1;
  int run = 0, best = 0;
  for (int i = 0; i < samples; ++i) {
    const Vec2 target{line_x, -half_mouth + i * kStepM};
    const bool blocked = std::any_of(truth.robots.begin(), truth.robots.end(), [&](const auto& r) {
      return r.team == blockers && distance_to_segment(r.pos_m, ball, target) < clearance;
    });
    run = blocked ? 0 : run + 1;
    best = std::max(best, run);
  }
  return best > 0 ? (best - 1) * kStepM : 0.0;
}

RunEventRecorder::RunEventRecorder(const sim::WorldConfig& world, std::vector<double> gap_widths_m)
    : world_(world), gap_widths_m_(std::move(gap_widths_m)) {
  for (TeamState& t : teams_) t.gap_open.assign(gap_widths_m_.size(), false);
}

void RunEventRecorder::observe_quality(const GameQualityTracker& quality) {
  const std::vector<QualityEvent>& seen = quality.events();
  for (; quality_seen_ < seen.size(); ++quality_seen_) {
    const QualityEvent& q = seen[quality_seen_];
    RunEvent e;
    e.tick = q.tick;
    e.team = q.robot.team;
    if (q.robot.id >= 0) e.robot = q.robot.id;
    e.name = q.detail;
    switch (q.kind) {
      case QualityEventKind::kTouch:
        e.kind = RunEventKind::kTouch;
        break;
      case QualityEventKind::kKick: {
        e.kind = RunEventKind::kKick;
        const auto& tactics = teams_[sim::wire::index(e.team)].tactic;
        const auto it = tactics.find(q.robot.id);
        if (it != tactics.end()) e.name = it->second;
        break;
      }
      case QualityEventKind::kShot:
        e.kind = RunEventKind::kShot;
        break;
      case QualityEventKind::kGoal:
        e.kind = RunEventKind::kGoal;
        break;
    }
    events_.push_back(std::move(e));
  }
}

void RunEventRecorder::observe_truth(const sim::WorldTruth& truth,
                                     const std::array<int, 2>& defended_goal_sign) {
  if (gap_widths_m_.empty()) return;
  for (TeamColour team : sim::wire::kBothTeams) {
    TeamState& state = teams_[sim::wire::index(team)];
    const bool has_ball = team_has_ball(truth, team);
    const double width =
        has_ball ? open_goal_width_m(truth, world_, -defended_goal_sign[sim::wire::index(team)],
                                     sim::wire::opponent(team))
                 : 0.0;
    for (std::size_t i = 0; i < gap_widths_m_.size(); ++i) {
      const bool open = has_ball && width >= gap_widths_m_[i];
      if (open && !state.gap_open[i]) {
        RunEvent e;
        e.kind = RunEventKind::kGapOpen;
        e.tick = truth.now.tick;
        e.team = team;
        e.width_m = gap_widths_m_[i];
        events_.push_back(e);
      }
      state.gap_open[i] = open;
    }
  }
}

void RunEventRecorder::observe_team(TeamColour colour, const stp::Team& team, std::int64_t tick) {
  TeamState& state = teams_[sim::wire::index(colour)];
  const stp::TeamReport& report = team.report();
  auto add = [&](RunEventKind kind, std::optional<int> robot, std::string name) -> RunEvent& {
    RunEvent e;
    e.kind = kind;
    e.tick = tick;
    e.team = colour;
    e.robot = robot;
    e.name = std::move(name);
    events_.push_back(std::move(e));
    return events_.back();
  };
  for (const stp::RobotReport& r : report.robots) {
    std::string& tactic = state.tactic[r.id];
    if (tactic != r.tactic) add(RunEventKind::kTactic, r.id, r.tactic);
    tactic = r.tactic;
    std::string& skill = state.skill[r.id];
    if (skill != r.skill) add(RunEventKind::kSkill, r.id, r.skill);
    skill = r.skill;
  }
  if (!report.play) return;
  const stp::plays::PlayEngine* engine = stp::TeamProbe(team).plays();
  if (engine == nullptr) return;
  const std::vector<stp::plays::PlayRecord>& history = engine->history();
  if (report.play->ended && *report.play->ended < history.size()) {
    const stp::plays::PlayRecord& record = history[*report.play->ended];
    RunEvent& e = add(RunEventKind::kPlayEnd, std::nullopt, record.name);
    if (record.result) e.result = stp::plays::to_string(*record.result);
    state.play.reset();
  }
  if (report.play->started) {
    state.play = report.play->started;
    state.roles = report.play->roles;
    if (*report.play->started < history.size())
      add(RunEventKind::kPlayStart, std::nullopt, history[*report.play->started].name);
    return;
  }
  if (!state.play || report.play->name.empty()) return;
  const std::vector<std::optional<int>>& roles = report.play->roles;
  for (std::size_t i = 0; i < roles.size() && i < state.roles.size(); ++i) {
    if (roles[i] && state.roles[i] && *roles[i] != *state.roles[i]) {
      RunEvent& e = add(RunEventKind::kRoleSwitch, roles[i], "");
      e.role = static_cast<int>(i) + 1;
      e.previous = state.roles[i];
    }
  }
  state.roles = roles;
}

}  // namespace arena
