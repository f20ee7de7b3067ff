// One team's execution per frame; see team.h.
#include "stp/team.h"

#include "stp/plays/language/tactic_line.h"
#include "stp/tactics/tactic_registry.h"

#include <algorithm>

namespace stp {

namespace {

sim::wire::CameraModel setup_guess(const CameraGuess& g) {
  return vision::initial_guess(g.height_m, g.focal_px);
}

world::WorldModelConfig world_config(const TeamConfig& c, sim::wire::TickRate rate) {
  world::WorldModelConfig w;
  w.robot_radius_m = c.tracking.body.robot_radius_m;
  w.ball_radius_m = c.tracking.body.ball_radius_m;
  w.goalie_id = c.goalie_id;
  w.rate = rate;
  return w;
}

// Table 1: a goalie runs `goalie` always; the others their pinned tactic; without a playbook
// the rest run `stop`; with one, they play its roles (nullopt).
std::optional<tactics::TacticSpec> tactic_for(const TeamConfig& config, int id) {
  if (config.goalie_id == id) return tactics::TacticSpec{"goalie", {}};
  for (const PinnedTactic& p : config.tactics)
    if (p.robot_id == id) return p.spec;
  if (config.playbook) return std::nullopt;
  return tactics::TacticSpec{"stop", {}};
}

}  // namespace

Team::Team(const TeamConfig& config, sim::wire::TeamColour colour,
           const sim::wire::FieldGeometry& field, sim::wire::TickRate rate,
           sim::wire::RandomStream decisions)
    : config_(config),
      colour_(colour),
      field_(field),
      decisions_(decisions),
      streams_(decisions, config.robots),
      frame_(world::TeamFrame::first_half(colour)),
      vision_(config.vision, colour, setup_guess(config.camera_guess)),
      tracker_(config.tracking, rate),
      rate_(rate),
      world_(colour, field, world_config(config, rate)),
      predicates_(config.predicates) {
  if (!config_.acts) return;
  for (int id = 0; id < config_.robots; ++id) {
    const std::optional<tactics::TacticSpec> spec = tactic_for(config_, id);
    // Each robot's planner draws from its own stream, so one robot's replanning never shifts
    // another's (DESIGN.md section 4).
    const sim::wire::RandomStream nav_stream = decisions_.child("errt/" + std::to_string(id));
    controls_.push_back(
        RobotControl{id, spec ? plays::to_string(*spec) : "",
                     spec ? tactics::make_tactic(*spec, config_.plays.executor.tactics) : nullptr,
                     skills::SkillMachine(config_.skills),
                     nav::Navigator(id, config_.navigation, nav_stream), "", -1});
  }
  if (config_.playbook) {
    engine_.emplace(*config_.playbook, config_.plays);
    plays::watch_predicates(*config_.playbook, predicates_);
  }
  roles_.role_robot.resize(static_cast<std::size_t>(config_.robots));
  for (int id = 0; id < config_.robots; ++id) roles_.role_robot[static_cast<std::size_t>(id)] = id;
}

void Team::calibrate(const sim::wire::CameraFrame& frame) {
  const vision::CalibrationResult r = vision::calibrate_camera(
      frame, field_, setup_guess(config_.camera_guess), config_.calibration);
  // A failed calibration keeps its best model only when it is usable at all: a team with a
  // poor camera model still plays, as a real team would, and the report says so.
  if (r.ok() || r.status == vision::CalibrationStatus::kNoConvergence) vision_.set_camera(r.model);
  report_.calibration = CalibrationReport{r.status, r.message, r.model, r.rms_px, r.samples};
}

void Team::on_commands_sent(const std::vector<sim::wire::RadioPacket>& packets,
                            sim::wire::Time sent) {
  for (const sim::wire::RadioPacket& p : packets) tracker_.record_command(p, sent);
}

// The RefBox stream carries no times; a command is dated by the last frame the team processed,
// which is when the team first acts on it.
void Team::on_referee(sim::wire::RefereeCommand command) {
  frame_.on_referee(command);
  world_.on_referee(command, last_think_.value_or(sim::wire::Time{}));
}

FrameResult Team::on_frame(const sim::wire::CameraFrame& frame, sim::wire::Time now,
                           const std::function<void()>& vision_done) {
  if (frame.setup) {
    calibrate(frame);
    return {};
  }
  FrameResult result;
  result.detections = vision_.process(frame);
  report_.vision = vision_.counts();
  if (vision_done) vision_done();
  result.packets = on_detections(result.detections, now);
  return result;
}

FrameResult Team::on_frame(const sim::wire::DetectionFrame& frame, sim::wire::Time now) {
  // No image, so no regions: the counts are those of the delivered detections.
  report_.vision = vision::VisionCounts{0, static_cast<int>(frame.balls.size()),
                                        static_cast<int>(frame.own.size()),
                                        static_cast<int>(frame.opponents.size())};
  return FrameResult{on_detections(frame, now), frame};
}

std::vector<sim::wire::RadioPacket> Team::on_detections(const sim::wire::DetectionFrame& frame,
                                                        sim::wire::Time now) {
  ++report_.frames;
  if (tracker_.update(frame) == tracking::UpdateStatus::kStale) ++report_.stale_frames;
  std::vector<sim::wire::RadioPacket> packets = think(now);
  // Tracking predicts the team's robots with the commands it sent (command_history.h).
  on_commands_sent(packets, now);
  return packets;
}

// Table 1 after perception: the world model, then for each robot its tactic, its skill state
// machine, navigation and motion control, and the radio packet. (Plays come with the play
// executor; until then tactics are pinned by the team config.)
std::vector<sim::wire::RadioPacket> Team::think(sim::wire::Time now) {
  if (!config_.acts) return {};
  const world::Belief& belief = perceive(now);
  bind_opponent_roles(belief);
  std::vector<plays::RobotTask> tasks;
  const std::vector<const plays::RobotTask*> task_of = play_tasks(belief, tasks);
  std::vector<sim::wire::RadioPacket> packets;
  report_.robots.clear();
  for (std::size_t i = 0; i < controls_.size(); ++i) {
    RobotControl& robot = controls_[i];
    RobotReport r;
    if (robot.tactic) {
      const tactics::TacticContext ctx{belief, robot.id, roles_, streams_.tactic(robot.id)};
      packets.push_back(control(robot, belief, robot.tactic->run(ctx), robot.tactic_line, -1, r));
    } else if (task_of[i] != nullptr) {
      const plays::RobotTask& t = *task_of[i];
      packets.push_back(control(robot, belief, t.output, t.tactic_line, t.role, r));
    } else {
      // A field robot the play has no role for (more robots than roles, or no play): it stands.
      packets.push_back(control(robot, belief, {}, "stop", -1, r));
    }
    report_.robots.push_back(std::move(r));
  }
  return packets;
}

const world::Belief& Team::perceive(sim::wire::Time now) {
  const double dt =
      last_think_ ? std::clamp(rate_.seconds(now - *last_think_), 1.0 / 240, 0.1) : 1.0 / 30;
  last_think_ = now;
  const sim::wire::Time ahead = now + rate_.ticks(config_.control_lookahead_s);
  const world::Belief& belief = world_.update(tracker_.belief(ahead), frame_, dt);
  predicates_.update(belief);
  return belief;
}

// The frames in order, each after the RefBox characters delivered before it, as on_frame()
// would take them, but without the tactics: no tactic runs and no random stream is drawn from.
// A character is dated by the frame before it, as on_referee() dates it.
void Team::warm_start(const WarmStart& warm) {
  std::size_t next = 0;
  const world::Belief* belief = nullptr;
  const auto referee_until = [&](std::optional<sim::wire::Time> until) {
    for (; next < warm.referee.size() && (!until || warm.referee[next].first <= *until); ++next) {
      if (belief == nullptr) last_think_ = warm.referee[next].first;
      on_referee(warm.referee[next].second);
    }
  };
  // The belief the running play bound its side-dependent coordinates with: that of its start.
  std::optional<world::Belief> at_play_start;
  for (const WarmFrame& f : warm.frames) {
    referee_until(f.delivered);
    if (tracker_.update(f.detections) == tracking::UpdateStatus::kStale) continue;
    on_commands_sent(f.packets, f.delivered);
    if (!config_.acts) continue;
    belief = &perceive(f.delivered);
    if (warm.play && !at_play_start && belief->time_s() >= warm.play->start_s - 1e-6)
      at_play_start = *belief;
  }
  referee_until(std::nullopt);
  if (engine_ && belief != nullptr)
    engine_->resume(warm.credits, warm.play, *belief, at_play_start ? *at_play_start : *belief);
}

// The play engine's tasks for this frame, by control index (nullptr: no task). The robots the
// play may use are the field robots tracking sees that are neither the goalie nor pinned.
std::vector<const plays::RobotTask*> Team::play_tasks(const world::Belief& belief,
                                                      std::vector<plays::RobotTask>& storage) {
  std::vector<const plays::RobotTask*> out(controls_.size(), nullptr);
  report_.play.reset();
  if (!engine_) return out;
  std::vector<int> free;
  for (const RobotControl& c : controls_)
    if (!c.tactic && belief.robot(c.id) != nullptr) free.push_back(c.id);
  plays::EngineFrame frame = engine_->step(belief, predicates_, free, streams_);
  storage = std::move(frame.tasks);
  for (const plays::RobotTask& t : storage) {
    for (std::size_t i = 0; i < controls_.size(); ++i)
      if (controls_[i].id == t.robot_id) out[i] = &t;
  }
  if (const plays::PlayExecutor* running = engine_->running()) {
    report_.play = PlayReport{running->play().name, running->step_index(), running->assignment(),
                              frame.started, frame.ended};
  } else if (frame.started || frame.ended) {
    report_.play = PlayReport{"", 0, {}, frame.started, frame.ended};
  }
  return out;
}

sim::wire::RadioPacket Team::control(RobotControl& robot, const world::Belief& belief,
                                     tactics::TacticOutput out, const std::string& line, int role,
                                     RobotReport& report) {
  // Table 1: a new tactic starts its skill state machine afresh, even the same machine.
  if (line != robot.last_line || role != robot.last_role) robot.machine.restart();
  robot.last_line = line;
  robot.last_role = role;
  // Halt: every robot stands still (SSL rules), whatever its tactic wants.
  if (belief.game.run == world::RunState::kHalted) out.request = skills::SkillRequest{};
  const nav::RobotCommand command = robot.machine.execute(out.request, belief, robot.id);
  const nav::NavigationResult nav = robot.navigator.drive(command, belief);
  report.id = robot.id;
  report.tactic = line;
  report.machine = skills::to_string(out.request.machine);
  report.skill = skills::to_string(robot.machine.skill());
  report.status = out.status;
  if (out.debug.aim_m) report.aim_m = frame_.to_world(*out.debug.aim_m);
  if (out.debug.target_m) report.target_m = frame_.to_world(*out.debug.target_m);
  report.note = out.debug.note;
  if (nav.plan) {
    for (const sim::wire::Vec2 p : nav.plan->path) report.path_m.push_back(frame_.to_world(p));
    report.plan_status = nav::to_string(nav.plan->status);
  }
  report.packet = nav.packet;
  return nav.packet;
}

// Without a play's OROLE lines, opponent role n is the n-th closest opponent to the ball
// (the paper's `closest_to_ball` criterion, Table 8), ties broken by track id.
void Team::bind_opponent_roles(const world::Belief& belief) {
  std::vector<std::pair<double, int>> order;
  for (const world::Opponent& o : belief.opponents)
    order.emplace_back((o.pos_m - belief.ball.pos_m).norm(), o.track_id);
  std::sort(order.begin(), order.end());
  roles_.opponent_track.clear();
  for (const auto& [d, track] : order) roles_.opponent_track.push_back(track);
}

}  // namespace stp
