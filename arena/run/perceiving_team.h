// One perceiving team in a run: a
// stp::Team with its own camera,
// the frames in flight between capture and delivery, and the scorer that judges its belief.
// The scenario run (scenario_run.h) calls it in a fixed order, on one thread:
//
//   set_up(now)            game setup, before tick 0: the team's camera renders the empty
//                          field and the team calibrates from it (pixels mode only)
//   capture(truth, k)      at every camera tick t = k * period: the camera takes frame k from
//                          the truth at t (or drops it) and queues it for delivery at
//                          t + the vision latency (camera.latency_s in ticks)
//   deliver_due(now)       every tick: each queued frame whose time has come, oldest first, is
//                          given to the team (on_frame; on_detections in the detections mode);
//                          the team's radio packets are returned, to be sent now
//   observe(truth, now)    at every frame line: the team's belief at now, scored against the
//                          truth, and (an acting team) what each of its robots did in the
//                          last frame it processed, for the log
//   on_commands_sent(p)    the scripted packets sent to the team's robots this tick
//   on_referee(c)          each RefBox character a tick delivered
//
// Random streams (DESIGN.md section 4): the camera draws from "<colour>/camera" (noise, jitter,
// drops; in the detections mode the detection noise and drops), the team's decisions from
// "<colour>/decisions". Wall time is measured here (PerceptionTiming), never fed back.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <vector>

#include "arena/io/perception_config.h"
#include "arena/io/team_setup.h"
#include "arena/log/match_log.h"
#include "arena/run/perception_report.h"
#include "arena/run/profile.h"
#include "sim/camera.h"
#include "sim/detection_camera.h"
#include "sim/truth.h"
#include "sim/world.h"
#include "stp/team.h"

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
                 const sim::WorldConfig& world, const PerceptionConfig& perception,
                 std::uint64_t seed);

  sim::wire::TeamColour colour() const { return colour_; }
  void set_up(sim::wire::Time now);
  void capture(const sim::WorldTruth& truth, std::int64_t sequence);
  std::vector<sim::wire::RadioPacket> deliver_due(sim::wire::Time now);
  TeamBelief observe(const sim::WorldTruth& truth, sim::wire::Time now);
  void on_referee(sim::wire::RefereeCommand command) { team_.on_referee(command); }
  // Scripted packets sent now to the team's robots.
  void on_commands_sent(const std::vector<sim::wire::RadioPacket>& packets, sim::wire::Time now) {
    team_.on_commands_sent(packets, now);
  }

  const stp::Team& team() const { return team_; }
  // Keeps the play usage now as the half-time Tables 9 and 10 (a team with a playbook).
  void snapshot_half_time();
  // The team's plays over the run so far, for a team with a playbook.
  std::optional<TeamPlaySummary> play_summary() const;
  // The team's pixel camera (nothing in the detections mode).
  sim::Camera* camera() { return camera_ ? &*camera_ : nullptr; }
  // The report so far, with the calibration check and the timing filled in.
  PerceptionReport report() const;
  const PerceptionTiming& timing() const { return timing_; }

 private:
  struct InFlight {
    sim::wire::Time due;
    sim::WorldTruth truth;  // at capture, to judge the detections' ids
    sim::wire::CameraFrame frame;
    sim::wire::DetectionFrame detections;  // the detections mode
  };
  std::vector<sim::wire::RadioPacket> deliver(InFlight& in_flight, sim::wire::Time now);
  std::optional<PlayLine> play_line();
  sim::wire::CameraFrame spare_frame();

  sim::wire::TeamColour colour_;
  sim::WorldConfig world_;
  PerceptionConfig perception_;
  std::int64_t latency_ticks_;
  stp::Team team_;
  std::optional<sim::Camera> camera_;                     // pixels mode
  std::optional<sim::DetectionCamera> detection_camera_;  // detections mode
  std::deque<InFlight> in_flight_;                        // by due time (captures are in order)
  std::vector<sim::wire::CameraFrame> spare_frames_;      // buffers reused between frames
  stp::vision::VisionCounts counts_;
  PerceptionScorer scorer_;
  PerceptionTiming timing_;
  // What the play lines have told of the engine's history so far.
  std::size_t plays_started_logged_ = 0;
  std::size_t plays_ended_logged_ = 0;
  std::vector<bool> late_logged_;  // by history index
  std::optional<std::vector<stp::plays::PlayUsage>> half_time_usage_;
};

}  // namespace arena
