// One perceiving team's camera, frames in flight and scoring; see perceiving_team.h.
#include "arena/run/perceiving_team.h"

#include <string>
#include <utility>

namespace arena {

namespace {

sim::wire::RandomStream stream(std::uint64_t seed, sim::wire::TeamColour team, const char* name) {
  return sim::wire::RandomStream(seed, std::string(sim::wire::to_string(team)) + "/" + name);
}

stp::vision::VisionCounts counts_of(const sim::wire::DetectionFrame& d) {
  return {0, static_cast<int>(d.balls.size()), static_cast<int>(d.own.size()),
          static_cast<int>(d.opponents.size())};
}

}  // namespace

stp::TeamConfig team_config_for(const TeamSetup& setup, const sim::WorldConfig& world,
                                sim::wire::TeamColour team) {
  stp::TeamConfig config = setup.kind == TeamSetup::Kind::kStp ? setup.config : stp::TeamConfig{};
  config.vision.pattern = world.camera.patterns[sim::wire::index(team)];
  config.robots = world.robots_per_team;
  return config;
}

stp::TeamConfig idle_team_config(const sim::WorldConfig& world, sim::wire::TeamColour team) {
  return team_config_for(TeamSetup{TeamSetup::Kind::kIdle, {}, ""}, world, team);
}

PerceivingTeam::PerceivingTeam(sim::wire::TeamColour colour, const stp::TeamConfig& config,
                               const sim::WorldConfig& world, const PerceptionConfig& perception,
                               std::uint64_t seed)
    : colour_(colour),
      world_(world),
      perception_(perception),
      latency_ticks_(sim::wire::TickRate{world.physics.physics_hz}.ticks(world.camera.latency_s)),
      team_(config, colour, world.field, sim::wire::TickRate{world.physics.physics_hz},
            stream(seed, colour, "decisions")),
      scorer_(colour, perception.mode, world.robot.radius_m, world.field) {
  Stopwatch watch;
  if (perception.mode == PerceptionMode::kPixels) {
    camera_.emplace(world.camera, world.field, world.robot, world.ball, colour,
                    stream(seed, colour, "camera"));
  } else {
    detection_camera_.emplace(world.camera, perception.detection_noise, world.robot, world.ball,
                              colour, stream(seed, colour, "camera"));
  }
  timing_.setup_s += watch.lap_s();
}

void PerceivingTeam::set_up(sim::wire::Time now) {
  if (!camera_) return;  // the detections mode has no image to calibrate from
  Stopwatch watch;
  sim::wire::CameraFrame frame;
  camera_->render_empty_field(now, frame);
  team_.on_setup_frame(frame);
  spare_frames_.push_back(std::move(frame));
  timing_.setup_s += watch.lap_s();
}

sim::wire::CameraFrame PerceivingTeam::spare_frame() {
  if (spare_frames_.empty()) return {};
  sim::wire::CameraFrame frame = std::move(spare_frames_.back());
  spare_frames_.pop_back();
  return frame;
}

void PerceivingTeam::capture(const sim::WorldTruth& truth, std::int64_t sequence) {
  Stopwatch watch;
  InFlight next{truth.now + latency_ticks_, truth, {}, {}};
  bool taken = false;
  if (camera_) {
    next.frame = spare_frame();
    taken = camera_->capture(truth, sequence, next.frame);
    if (!taken) spare_frames_.push_back(std::move(next.frame));
  } else if (auto d = detection_camera_->capture(truth, sequence)) {
    next.detections = std::move(*d);
    taken = true;
  }
  if (taken) {
    in_flight_.push_back(std::move(next));
    ++timing_.captured;
  } else {
    ++timing_.dropped;
  }
  timing_.render_s += watch.lap_s();
}

std::vector<sim::wire::RadioPacket> PerceivingTeam::deliver_due(sim::wire::Time now) {
  std::vector<sim::wire::RadioPacket> packets;
  while (!in_flight_.empty() && in_flight_.front().due <= now) {
    std::vector<sim::wire::RadioPacket> sent = deliver(in_flight_.front(), now);
    packets.insert(packets.end(), sent.begin(), sent.end());
    if (camera_) spare_frames_.push_back(std::move(in_flight_.front().frame));
    in_flight_.pop_front();
  }
  return packets;
}

std::vector<sim::wire::RadioPacket> PerceivingTeam::deliver(InFlight& in_flight,
                                                            sim::wire::Time now) {
  Stopwatch watch;
  sim::wire::DetectionFrame detections;
  if (camera_) {
    detections = team_.see(in_flight.frame);
    counts_ = team_.report().vision;
    timing_.vision_s += watch.lap_s();
  } else {
    detections = std::move(in_flight.detections);
    counts_ = counts_of(detections);
  }
  scorer_.add_detections(detections, in_flight.truth);
  watch.lap_s();  // judging is the arena's cost, not the team's
  std::vector<sim::wire::RadioPacket> packets = team_.on_detections(detections, now);
  timing_.tracking_s += watch.lap_s();
  ++timing_.processed;
  return packets;
}

TeamBelief PerceivingTeam::observe(const sim::WorldTruth& truth, sim::wire::Time now) {
  Stopwatch watch;
  TeamBelief b{colour_, team_.belief(now), counts_, team_.report().robots, play_line()};
  timing_.tracking_s += watch.lap_s();
  scorer_.add_frame_line(truth, b.belief);
  return b;
}

// Each history record is told once as started, once as ended and once as late-credited; records
// only grow at the end and end in order, so counters suffice.
std::optional<PlayLine> PerceivingTeam::play_line() {
  const stp::plays::PlayEngine* engine = team_.plays();
  if (engine == nullptr) return std::nullopt;
  const std::vector<stp::plays::PlayRecord>& history = engine->history();
  PlayLine line;
  line.running = team_.report().play;
  if (line.running && line.running->name.empty()) line.running.reset();
  for (; plays_started_logged_ < history.size(); ++plays_started_logged_)
    line.started.push_back(history[plays_started_logged_]);
  for (; plays_ended_logged_ < history.size() && history[plays_ended_logged_].end_s;
       ++plays_ended_logged_)
    line.ended.push_back(history[plays_ended_logged_]);
  late_logged_.resize(history.size(), false);
  for (std::size_t i = 0; i < history.size(); ++i) {
    if (!history[i].late_result || late_logged_[i]) continue;
    late_logged_[i] = true;
    line.late_credits.push_back(history[i]);
  }
  if (!line.started.empty() || !line.ended.empty() || !line.late_credits.empty())
    line.weights = engine->weights();
  return line;
}

void PerceivingTeam::snapshot_half_time() {
  if (const stp::plays::PlayEngine* engine = team_.plays()) half_time_usage_ = engine->usage();
}

std::optional<TeamPlaySummary> PerceivingTeam::play_summary() const {
  const stp::plays::PlayEngine* engine = team_.plays();
  if (engine == nullptr) return std::nullopt;
  TeamPlaySummary s;
  s.team = colour_;
  s.rule = stp::plays::to_string(team_.config().plays.adaptation.rule);
  s.history = engine->history();
  s.half_time = half_time_usage_;
  s.end = engine->usage();
  s.diagnostics = engine->diagnostics();
  return s;
}

PerceptionReport PerceivingTeam::report() const {
  PerceptionReport r = scorer_.report();
  if (const auto& calibration = team_.report().calibration) {
    r.calibration = check_calibration(*calibration, world_.camera.models[sim::wire::index(colour_)],
                                      world_.field, world_.robot.height_m);
  } else {
    r.calibration = CalibrationCheck{};
    r.calibration.status = "not_run";
  }
  r.timing = timing_;
  return r;
}

}  // namespace arena
