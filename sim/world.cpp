// The tick of the world, phase by phase; see world.h and DESIGN.md section 3.
#include "sim/world.h"

#include <algorithm>
#include <numbers>
#include <string>

#include "sim/wire/angle.h"

namespace sim {

namespace {

bool robot_order(const Robot& a, const Robot& b) {
  return std::pair(wire::index(a.team()), a.id()) < std::pair(wire::index(b.team()), b.id());
}

// A ball whose centre ended a step inside a robot's hull (squeezed between the robot and a
// corner, through the seam of the hull's convex pieces, robot.cpp) is not pushed back out by
// Box2D: in seed-1 matches such a ball rode inside a robot for up to half of a match. It is
// put back just outside the hull's nearest face, moving with the robot.
void expel_ball(const Robot& robot, const RobotConfig& body, Ball& ball) {
  const RobotTruth r = robot.truth();
  const wire::Vec2 rel = (ball.truth().pos_m - r.pos_m).rotated(-r.theta_rad);
  const double dist = rel.norm();
  if (dist >= body.radius_m || rel.x >= body.front_distance_m) return;
  const double ball_r = ball.config().radius_m;
  const bool by_front = body.front_distance_m - rel.x < body.radius_m - dist &&
                        std::abs(rel.y) <= body.front_half_width_m();
  const wire::Vec2 out = by_front || dist < 1e-9
                             ? wire::Vec2{body.front_distance_m + ball_r, by_front ? rel.y : 0.0}
                             : rel * ((body.radius_m + ball_r) / dist);
  ball.place(r.pos_m + out.rotated(r.theta_rad), r.vel_mps);
}

}  // namespace

World::World(const WorldConfig& config, std::uint64_t match_seed)
    : config_(config),
      physics_(config.physics, config.field),
      ball_(physics_, config.ball),
      match_seed_(match_seed),
      radios_{Radio(config.radio, physics_.rate(), wire::RandomStream(match_seed, "yellow/radio")),
              Radio(config.radio, physics_.rate(), wire::RandomStream(match_seed, "blue/radio"))},
      referee_(config.referee, config.field, physics_.rate(), config.ball.radius_m),
      referee_link_(physics_.rate().ticks(config.referee.latency_s)) {
  // Faults (fault_config.h), each with its own stream: "faults/<kind>/<index in its list>".
  const wire::TickRate rate = physics_.rate();
  const FaultConfig& faults = config.faults;
  for (std::size_t i = 0; i < faults.radio_bursts.size(); ++i) {
    const RadioBurst& b = faults.radio_bursts[i];
    radios_[wire::index(b.team)].add_burst_channel(GilbertElliott(
        b, rate, wire::RandomStream(match_seed, "faults/radio_bursts/" + std::to_string(i))));
  }
  for (const RobotFault& f : faults.robots) robot_faults_.push_back({rate.ticks(f.t_s), f});
  std::stable_sort(
      robot_faults_.begin(), robot_faults_.end(),
      [](const TimedRobotFault& a, const TimedRobotFault& b) { return a.tick < b.tick; });
  for (std::size_t i = 0; i < faults.referee.size(); ++i) {
    const RefereeLinkFault& f = faults.referee[i];
    referee_faults_.push_back(
        {rate.ticks(f.start_s), rate.ticks(f.end_s), rate.ticks(f.delay_s), f,
         wire::RandomStream(match_seed, "faults/referee/" + std::to_string(i))});
  }
}

std::int64_t World::camera_period_ticks() const {
  return std::max<std::int64_t>(1, config_.physics.physics_hz / config_.camera.frame_hz);
}

Robot* World::find_robot(wire::TeamColour team, int id) {
  for (Robot& r : robots_) {
    if (r.team() == team && r.id() == id) return &r;
  }
  return nullptr;
}

const Robot* World::robot(wire::TeamColour team, int id) const {
  return const_cast<World*>(this)->find_robot(team, id);
}

void World::place_robot(wire::TeamColour team, int id, wire::Vec2 pos_m, double theta_rad) {
  if (Robot* r = find_robot(team, id)) {
    r->place(pos_m, theta_rad);
    return;
  }
  robots_.emplace_back(physics_, config_.robot, team, id, pos_m, theta_rad);
  std::sort(robots_.begin(), robots_.end(), robot_order);
}

void World::place_ball(wire::Vec2 pos_m, wire::Vec2 vel_mps) {
  ball_.place(pos_m, vel_mps);
}

void World::send_radio(wire::TeamColour team, const std::vector<wire::RadioPacket>& packets) {
  radios_[wire::index(team)].send(packets, now_);
}

void World::attach_camera(wire::TeamColour team, CameraOutput output, const DetectionNoise& noise) {
  const std::string stream = std::string(wire::to_string(team)) + "/camera";
  CameraFaults faults(config_.faults, team, config_.camera.models[wire::index(team)],
                      physics_.rate(), match_seed_);
  cameras_[wire::index(team)].emplace(output, config_, noise, team,
                                      wire::RandomStream(match_seed_, stream), std::move(faults));
}

CameraLink* World::camera(wire::TeamColour team) {
  std::optional<CameraLink>& c = cameras_[wire::index(team)];
  return c ? &*c : nullptr;
}

void World::inject_referee(wire::RefereeCommand command) {
  apply(referee_.inject(command, now_));
}

void World::start_match() {
  apply(referee_.start_match(now_));
}

void World::start_running() {
  referee_.start_running(now_);
}

void World::restore(const WorldState& state) {
  now_ = state.now;
  for (const RobotState& r : state.robots) {
    place_robot(r.truth.team, r.truth.id, r.truth.pos_m, r.truth.theta_rad);
    Robot* robot = find_robot(r.truth.team, r.truth.id);
    robot->resume(r.truth);
    if (r.has_command) robot->receive(r.command, now_);
  }
  ball_.resume(state.ball.truth.pos_m, state.ball.truth.vel_mps, state.ball.phase,
               state.ball.slide_start_speed_mps);
  referee_.restore(state.referee);
  for (const auto& [issued, command] : state.referee_in_flight) referee_link_.send(command, issued);
}

TickEvents World::step() {
  apply_robot_faults();             // robot faults whose time has come
  deliver_radio();                  // packets whose latency has passed reach their robots
  drive_robots();                   // on-board servos set force and torque (watchdog)
  const bool held = handle_ball();  // kickers and dribblers act on the ball
  ball_.before_step();
  physics_.step();                          // Box2D: contacts, bounces, integration
  ball_.after_step(physics_.dt_s(), held);  // two-phase carpet friction
  for (const Robot& r : robots_) expel_ball(r, config_.robot, ball_);
  now_ = now_ + 1;
  collect_touches();         // who touched the ball during this tick
  run_referee();             // goals, fouls, restarts, time; may place the ball
  return deliver_referee();  // RefBox characters whose latency has passed
}

void World::apply_robot_faults() {
  for (; next_robot_fault_ < robot_faults_.size() &&
         robot_faults_[next_robot_fault_].tick <= now_.tick;
       ++next_robot_fault_) {
    const RobotFault& f = robot_faults_[next_robot_fault_].fault;
    if (Robot* r = find_robot(f.team, f.id)) r->fail(f);
  }
}

// The RefBox line, through its faults: in a fault's window each character is lost, or sent
// twice, or late, by that fault's draws (lost first, then repeated), in fault order.
void World::send_referee(wire::RefereeCommand command) {
  int copies = 1;
  std::int64_t extra_ticks = 0;
  for (RefereeLinkWindow& w : referee_faults_) {
    if (now_.tick < w.start_tick || now_.tick >= w.end_tick) continue;
    const bool lost = w.stream.bernoulli(w.fault.loss_rate);
    const bool repeated = w.stream.bernoulli(w.fault.repeat_rate);
    if (lost) copies = 0;
    if (repeated && copies > 0) copies = 2;
    extra_ticks += w.delay_ticks;
  }
  for (int i = 0; i < copies; ++i) {
    if (extra_ticks == 0) {
      referee_link_.send(command, now_);
    } else {
      referee_link_.send_late(command, now_, extra_ticks);
    }
  }
}

void World::deliver_radio() {
  for (wire::TeamColour team : wire::kBothTeams) {
    for (const wire::RadioPacket& p : radios_[wire::index(team)].deliver(now_)) {
      if (Robot* r = find_robot(team, p.robot_id)) r->receive(p, now_);
    }
  }
}

void World::drive_robots() {
  for (Robot& r : robots_) r.drive(now_, physics_.dt_s());
}

bool World::handle_ball() {
  handling_touches_.clear();
  bool held = false;
  for (Robot& r : robots_) {
    const BallHandling h = r.handle_ball(ball_, now_, physics_.dt_s());
    if (h.kicked || h.dribbling) handling_touches_.push_back({r.team(), r.id()});
    held = held || h.dribbling;
  }
  return held;
}

// Box2D contacts of the ball with robots, plus the kicks and dribbles of this tick, each
// robot once, in robot order.
void World::collect_touches() {
  touches_ = handling_touches_;
  for (b2ContactEdge* e = ball_.body().GetContactList(); e != nullptr; e = e->next) {
    if (!e->contact->IsTouching()) continue;
    const b2Body* other = e->other;
    for (const Robot& r : robots_) {
      if (r.body() == other) touches_.push_back({r.team(), r.id()});
    }
  }
  std::sort(touches_.begin(), touches_.end(), [](const BallTouch& a, const BallTouch& b) {
    return std::pair(wire::index(a.team), a.id) < std::pair(wire::index(b.team), b.id);
  });
  touches_.erase(std::unique(touches_.begin(), touches_.end()), touches_.end());
}

void World::run_referee() {
  fill_truth(referee_view_);
  apply(referee_.update(referee_view_));
}

void World::apply(const RefereeOutput& out) {
  for (wire::RefereeCommand c : out.commands) send_referee(c);
  if (out.place_ball_m) ball_.place(*out.place_ball_m, {});
  if (out.mirror_robots) {
    // A point reflection keeps every distance, so nothing that was clear overlaps after it.
    for (Robot& r : robots_) {
      const RobotTruth t = r.truth();
      r.place(-t.pos_m, wire::wrap_angle(t.theta_rad + std::numbers::pi));
    }
    ball_.place(-ball_.truth().pos_m, {});
  }
}

TickEvents World::deliver_referee() {
  return TickEvents{referee_link_.take_all_arrived(now_)};
}

WorldTruth World::truth() const {
  WorldTruth t;
  fill_truth(t);
  return t;
}

void World::fill_truth(WorldTruth& out) const {
  out.now = now_;
  out.ball = ball_.truth();
  out.robots.clear();
  for (const Robot& r : robots_) out.robots.push_back(r.truth());
  out.touches = touches_;
}

}  // namespace sim
