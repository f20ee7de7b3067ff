// One perceiving team and the scoring of its perception; see perceiving_team.h.
#include "arena/run/perceiving_team.h"

#include <string>
#include <utility>

namespace arena {

namespace {

sim::wire::RandomStream stream(std::uint64_t seed, sim::wire::TeamColour team, const char* name) {
  return sim::wire::RandomStream(seed, std::string(sim::wire::to_string(team)) + "/" + name);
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
                               const sim::WorldConfig& world, PerceptionMode mode,
                               std::uint64_t seed)
    : colour_(colour),
      mode_(mode),
      world_(world),
      rule_(stp::plays::to_string(config.plays.adaptation.rule)),
      team_(config, colour, world.field, sim::wire::TickRate{world.physics.physics_hz},
            stream(seed, colour, "decisions")),
      scorer_(colour, mode, world.robot.radius_m, world.field) {}

void PerceivingTeam::set_up(sim::CameraLink& camera, sim::wire::Time now) {
  Stopwatch watch;
  if (std::optional<sim::wire::CameraFrame> frame = camera.setup_frame(now)) {
    team_.on_frame(*frame, now);
    camera.recycle(std::move(*frame));
  }
  timing_.setup_s += watch.lap_s();
}

void PerceivingTeam::capture(sim::CameraLink& camera, const sim::WorldTruth& truth,
                             std::int64_t sequence) {
  Stopwatch watch;
  if (camera.capture(truth, sequence)) {
    ++timing_.captured;
  } else {
    ++timing_.dropped;
  }
  timing_.render_s += watch.lap_s();
}

std::vector<sim::wire::RadioPacket> PerceivingTeam::deliver_due(sim::CameraLink& camera,
                                                                sim::wire::Time now) {
  std::vector<sim::wire::RadioPacket> packets;
  while (std::optional<sim::CameraDelivery> d = camera.take_arrived(now)) {
    std::vector<sim::wire::RadioPacket> sent = deliver(*d, now);
    packets.insert(packets.end(), sent.begin(), sent.end());
    camera.recycle(std::move(d->frame));
  }
  return packets;
}

std::vector<sim::wire::RadioPacket> PerceivingTeam::deliver(const sim::CameraDelivery& delivery,
                                                            sim::wire::Time now) {
  Stopwatch watch;
  stp::FrameResult result;
  if (mode_ == PerceptionMode::kPixels) {
    // The team's vision and its thinking are timed apart (nothing flows back from the lap).
    result = team_.on_frame(delivery.frame, now, [&] { timing_.vision_s += watch.lap_s(); });
  } else {
    result = team_.on_frame(delivery.detections, now);
  }
  timing_.tracking_s += watch.lap_s();
  scorer_.add_detections(result.detections, delivery.truth);
  delivered_.push_back(std::move(result.detections));
  ++timing_.processed;
  return std::move(result.packets);
}

TeamBelief PerceivingTeam::observe(const sim::WorldTruth& truth, sim::wire::Time now) {
  Stopwatch watch;
  const stp::TeamProbe probe(team_);
  std::optional<PlayLine> plays;
  if (const stp::plays::PlayEngine* engine = probe.plays())
    plays = plays_logged_.next(*engine, team_.report().play);
  TeamBelief b{
      colour_, probe.belief(now), team_.report().vision, team_.report().robots, std::move(plays),
      {}};
  b.detections.swap(delivered_);
  timing_.tracking_s += watch.lap_s();
  scorer_.add_frame_line(truth, b.belief);
  return b;
}

void PerceivingTeam::snapshot_half_time() {
  if (const stp::plays::PlayEngine* engine = stp::TeamProbe(team_).plays())
    plays_logged_.snapshot_half_time(*engine);
}

std::optional<TeamPlaySummary> PerceivingTeam::play_summary() const {
  const stp::plays::PlayEngine* engine = stp::TeamProbe(team_).plays();
  if (engine == nullptr) return std::nullopt;
  return plays_logged_.summary(*engine, colour_, rule_);
}

std::optional<sim::wire::CameraModel> PerceivingTeam::calibration() const {
  if (!team_.report().calibration) return std::nullopt;
  return team_.report().calibration->model;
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
