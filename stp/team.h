// One STP team as the arena sees it (DESIGN.md section 3): RefBox characters and camera frames
// in, radio packets out, and a report for the log. This is Table 1 of the paper, one execution
// per delivered camera frame: camera calibration at game setup, then on every frame vision,
// tracking, the world model and predicates, the play, and each robot's tactic, skill state
// machine, navigation and motion control. A team that only perceives sends no commands (the
// "idle" team of scenarios).
//
// The team never sees ground truth: it gets the pixels of its own camera (or, in the reduced
// perception mode, that camera's detections) and its own RefBox stream.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/wire/camera_frame.h"
#include "sim/wire/detection_frame.h"
#include "sim/wire/field_geometry.h"
#include "sim/wire/radio_packet.h"
#include "sim/wire/random_stream.h"
#include "sim/wire/referee_command.h"
#include "sim/wire/team_colour.h"
#include "sim/wire/time.h"
#include "stp/nav/navigator.h"
#include "stp/plays/play_engine.h"
#include "stp/plays/playbook.h"
#include "stp/skills/skill_machine.h"
#include "stp/skills/transition_stats.h"
#include "stp/tactics/tactic_spec.h"
#include "stp/tracking/tracked_world.h"
#include "stp/tracking/tracker.h"
#include "stp/tracking/tracking_config.h"
#include "stp/vision/calibration.h"
#include "stp/vision/vision.h"
#include "stp/warm_start.h"
#include "stp/world/predicates.h"
#include "stp/world/team_frame.h"
#include "stp/world/world_model.h"

namespace stp {

// What a team's operator types in at setup: where the camera roughly is.
struct CameraGuess {
  double height_m = 3.5;
  double focal_px = 580.0;
  bool operator==(const CameraGuess&) const = default;
};

// A tactic pinned to one robot by the team config: it runs without a play.
struct PinnedTactic {
  int robot_id = 0;
  tactics::TacticSpec spec;
  bool operator==(const PinnedTactic&) const = default;
};

struct TeamConfig {
  vision::VisionConfig vision;
  vision::CalibrationConfig calibration;
  CameraGuess camera_guess;
  tracking::TrackerConfig tracking;
  // The goalie runs `goalie` always (Table 1); nullopt: no goalie.
  std::optional<int> goalie_id = 0;
  // Robots pinned here run their tactic always; the others (not the goalie) play the
  // playbook's roles, or run `stop` when there is no playbook.
  std::vector<PinnedTactic> tactics;
  std::optional<plays::Playbook> playbook;
  // plays.executor.tactics also tunes the pinned tactics and the goalie's (tactic_tuning.h).
  plays::PlayEngineConfig plays;
  world::PredicatesConfig predicates;
  // false: the team perceives but sends nothing (the "idle" team of scenarios).
  bool acts = false;
  nav::NavigatorConfig navigation;
  skills::SkillConfig skills;
  // The team's robots are ids 0 .. robots - 1 (DESIGN.md section 7: five).
  int robots = 5;
  // Control acts on the belief predicted this far past the present: the radio latency, after
  // which a packet sent now takes effect (DESIGN.md section 3; paper, section 2.1).
  double control_lookahead_s = 0.015;
};

// The team's own summary of its calibration, for the match summary.
struct CalibrationReport {
  vision::CalibrationStatus status = vision::CalibrationStatus::kBadFrame;
  std::string message;
  sim::wire::CameraModel model;
  double rms_px = 0.0;
  int samples = 0;
};

// What one robot did in the last frame, for the log and the overlay (world frame).
struct RobotReport {
  int id = 0;
  std::string tactic;  // the tactic line, canonical
  std::string machine;
  std::string skill;
  tactics::TacticStatus status = tactics::TacticStatus::kInProgress;
  std::optional<sim::wire::Vec2> aim_m;
  std::optional<sim::wire::Vec2> target_m;
  std::string note;
  std::vector<sim::wire::Vec2> path_m;  // the planned path from the robot, when navigating
  std::string plan_status;              // nav::to_string(PlanStatus), when navigating
  sim::wire::RadioPacket packet;        // what was sent
};

// One robot's skill statistics over the match so far (Table 11 and the loop monitor, section
// 6.2 of the paper).
struct RobotSkillStats {
  int id = 0;
  skills::TransitionStats transitions;
  std::vector<skills::LoopReport> loops;
};

// The play of the last frame, for the log.
struct PlayReport {
  std::string name;
  std::size_t step = 0;                   // the sequence step all roles are at
  std::vector<std::optional<int>> roles;  // robot per role, in priority order
  std::optional<std::size_t> started;     // index into history: a play started this frame
  std::optional<std::size_t> ended;       // index into history: a play ended this frame
};

struct TeamReport {
  std::optional<PlayReport> play;   // a team with a playbook, when a play runs
  std::vector<RobotReport> robots;  // of the last frame, by id; empty for a team that does not act
  std::optional<CalibrationReport> calibration;  // after on_setup_frame
  vision::VisionCounts vision;                   // of the last frame
  std::int64_t frames = 0;                       // frames processed
  std::int64_t stale_frames = 0;                 // frames older than one already used
};

// What one execution of Table 1 hands back: the radio packets to send now, and the detections the
// team's vision made of the frame (in the reduced perception mode, the delivered detections), which
// the arena judges against the truth.
struct FrameResult {
  std::vector<sim::wire::RadioPacket> packets;
  sim::wire::DetectionFrame detections;
};

// DESIGN.md section 3's surface: built from a team config, fed RefBox characters and camera
// frames, read through its report. TeamProbe (team_probe.h) is the harness's read-only window
// for what a log line or a match summary needs beyond the last frame's report.
class Team {
 public:
  Team(const TeamConfig& config, sim::wire::TeamColour colour,
       const sim::wire::FieldGeometry& field, sim::wire::TickRate rate,
       sim::wire::RandomStream decisions);

  void on_referee(sim::wire::RefereeCommand command);
  // One execution of Table 1 on a delivered frame: vision, tracking, the world model, the play,
  // each robot's tactic, skill and navigation; returns the packets and the frame's detections.
  // A `setup` frame (the empty field at game setup) calibrates the camera instead: the vision
  // uses the calibrated model from then on (the setup guess until then), and nothing is sent.
  // `vision_done`, when given, is called between the vision and the rest, so that the arena can
  // time the two apart; nothing flows back from it.
  FrameResult on_frame(const sim::wire::CameraFrame& frame, sim::wire::Time now,
                       const std::function<void()>& vision_done = {});
  // The same in the reduced perception mode: the camera delivers detections, and the team's
  // vision is skipped.
  FrameResult on_frame(const sim::wire::DetectionFrame& frame, sim::wire::Time now);
  // Radio packets that a scenario's script sent to the team's robots at `sent`, standing in for
  // the team's own control: tracking predicts those robots with them, as with the team's own
  // commands. Only scripted scenarios call it; a match never does.
  void on_commands_sent(const std::vector<sim::wire::RadioPacket>& packets, sim::wire::Time sent);
  // Instead of starting from nothing: takes in what the team took in and did before a moment
  // of a match (warm_start.h), through its own modules, sending nothing. Its tracker, game
  // state, world model and predicates are then as after those frames; with a play, the play
  // engine resumes it at its step with its roles (its tactics start afresh), and the
  // adaptation rule has had the same updates. Call once, after any setup frame and before the
  // first frame of the run.
  void warm_start(const WarmStart& warm);
  // The last frame's calibration, vision counts, play and robots, for the log only.
  const TeamReport& report() const { return report_; }

 private:
  friend class TeamProbe;

  // Everything one robot's control keeps between frames (Table 1, per robot). A pinned robot
  // (and the goalie) owns its tactic; a robot playing a role runs the play's tactic, and has
  // tactic == nullptr.
  struct RobotControl {
    int id = 0;
    std::string tactic_line;
    std::unique_ptr<tactics::Tactic> tactic;
    skills::SkillMachine machine;
    nav::Navigator navigator;
    std::string last_line;  // the tactic of the previous frame: a change restarts the SSM
    int last_role = -1;
  };

  void calibrate(const sim::wire::CameraFrame& frame);
  std::vector<sim::wire::RadioPacket> on_detections(const sim::wire::DetectionFrame& frame,
                                                    sim::wire::Time now);
  std::vector<sim::wire::RadioPacket> think(sim::wire::Time now);
  // The world model and predicates of the frame at `now` (the first steps of think()).
  const world::Belief& perceive(sim::wire::Time now);
  sim::wire::RadioPacket control(RobotControl& robot, const world::Belief& belief,
                                 tactics::TacticOutput out, const std::string& line, int role,
                                 RobotReport& report);
  std::vector<const plays::RobotTask*> play_tasks(const world::Belief& belief,
                                                  std::vector<plays::RobotTask>& storage);
  void bind_opponent_roles(const world::Belief& belief);

  TeamConfig config_;
  sim::wire::TeamColour colour_;
  sim::wire::FieldGeometry field_;
  sim::wire::RandomStream decisions_;  // the parent of every stream below (ERRT's too)
  plays::DecisionStreams streams_;     // play selection and each robot's tactic
  world::TeamFrame frame_;
  vision::Vision vision_;
  tracking::Tracker tracker_;
  sim::wire::TickRate rate_;
  world::WorldModel world_;
  std::vector<RobotControl> controls_;
  world::Predicates predicates_;
  std::optional<plays::PlayEngine> engine_;
  tactics::RoleBindings roles_;
  std::optional<sim::wire::Time> last_think_;
  TeamReport report_;
};

}  // namespace stp
