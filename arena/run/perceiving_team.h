// One perceiving team in a run: a stp::Team with the scorer that judges its perception. Its camera
// and the frames in flight are the world's (sim/camera_link.h); the scenario run (scenario_run.h)
// hands them over, calling it in a fixed order, on one thread:
//
//   set_up(camera, now)        game setup, before tick 0: the camera's empty-field frame goes to
//                              the team, which calibrates from it (pixels mode only)
//   capture(camera, truth, k)  at every camera tick t = k * period: the camera takes frame k
//                              from the truth at t (or drops it), due at t + the vision latency
//   deliver_due(camera, now)   every tick: each frame that has arrived, oldest first, goes to
//                              the team (Team::on_frame), its detections are judged against the
//                              truth at capture, and the team's radio packets are returned, to
//                              be sent now
//   observe(truth, now)        at every frame line: the team's belief at now, scored against
//                              the truth, and (an acting team) what each of its robots did in
//                              the last frame it processed, for the log
//   on_commands_sent(p)        the scripted packets sent to the team's robots this tick
//   on_referee(c)              each RefBox character a tick delivered
//
// Random streams (DESIGN.md section 4): the camera draws from "<colour>/camera" (sim::World), the
// team's decisions from "<colour>/decisions". Wall time is measured here (PerceptionTiming),
// never fed back.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "arena/io/perception_config.h"
#include "arena/io/team_setup.h"
#include "arena/log/match_log.h"
#include "arena/log/play_log.h"
#include "arena/run/perception_report.h"
#include "arena/run/profile.h"
#include "sim/camera_link.h"
#include "sim/truth.h"
#include "sim/world.h"
#include "stp/team.h"
#include "stp/team_probe.h"

namespace arena {

// The config a team set up as `setup` plays with: the setup's team config (an idle team's is
// stp::TeamConfig's defaults), with the team's own hardware from the match config: its marker
// pattern set (a team knows its own robots' markers) and its number of robots.
stp::TeamConfig team_config_for(const TeamSetup& setup, const sim::WorldConfig& world,
                                sim::wire::TeamColour team);
// The same for an idle team.
stp::TeamConfig idle_team_config(const sim::WorldConfig& world, sim::wire::TeamColour team);

class PerceivingTeam {
 public:
  // `config` is what the team plays with (team_config_for); an acting team (config.acts)
  // returns radio packets from deliver_due and reports its robots in observe().
  PerceivingTeam(sim::wire::TeamColour colour, const stp::TeamConfig& config,
                 const sim::WorldConfig& world, PerceptionMode mode, std::uint64_t seed);

  sim::wire::TeamColour colour() const { return colour_; }
  void set_up(sim::CameraLink& camera, sim::wire::Time now);
  void capture(sim::CameraLink& camera, const sim::WorldTruth& truth, std::int64_t sequence);
  std::vector<sim::wire::RadioPacket> deliver_due(sim::CameraLink& camera, sim::wire::Time now);
  TeamBelief observe(const sim::WorldTruth& truth, sim::wire::Time now);
  void on_referee(sim::wire::RefereeCommand command) { team_.on_referee(command); }
  // After set_up, before the first frame: the team starts warm (stp/warm_start.h).
  void warm_start(const stp::WarmStart& warm) { team_.warm_start(warm); }
  // Scripted packets sent now to the team's robots.
  void on_commands_sent(const std::vector<sim::wire::RadioPacket>& packets, sim::wire::Time now) {
    team_.on_commands_sent(packets, now);
  }

  const stp::Team& team() const { return team_; }
  // The camera model the team estimated at setup (pixels mode, once set up).
  std::optional<sim::wire::CameraModel> calibration() const;
  // Keeps the play usage now as the half-time Tables 9 and 10 (a team with a playbook).
  void snapshot_half_time();
  // The team's plays over the run so far, for a team with a playbook.
  std::optional<TeamPlaySummary> play_summary() const;
  // Each robot's skill statistics (empty for a team that does not act).
  std::vector<stp::RobotSkillStats> skill_stats() const {
    return stp::TeamProbe(team_).skill_stats();
  }
  // The report so far, with the calibration check and the timing filled in.
  PerceptionReport report() const;
  const PerceptionTiming& timing() const { return timing_; }

 private:
  std::vector<sim::wire::RadioPacket> deliver(const sim::CameraDelivery& delivery,
                                              sim::wire::Time now);

  sim::wire::TeamColour colour_;
  PerceptionMode mode_;
  sim::WorldConfig world_;
  std::string rule_;  // the adaptation rule, for the play summary
  stp::Team team_;
  std::vector<sim::wire::DetectionFrame> delivered_;  // since the last observe(), for the log
  PerceptionScorer scorer_;
  PerceptionTiming timing_;
  PlayLogCursor plays_logged_;
};

}  // namespace arena
