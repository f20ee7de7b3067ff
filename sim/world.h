// The world of one match: Box2D field, robots, ball, each team's radio and the automatic
// referee, advanced one physics tick at a time in a fixed order of phases (DESIGN.md
// section 3). The arena owns the World and is the only one to see its ground truth.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "sim/ball.h"
#include "sim/camera_config.h"
#include "sim/camera_link.h"
#include "sim/delay_line.h"
#include "sim/fault_config.h"
#include "sim/physics.h"
#include "sim/radio.h"
#include "sim/referee.h"
#include "sim/robot.h"
#include "sim/truth.h"
#include "sim/wire/field_geometry.h"
#include "sim/wire/radio_packet.h"
#include "sim/wire/referee_command.h"
#include "sim/wire/team_colour.h"
#include "sim/wire/time.h"
#include "sim/world_state.h"

namespace sim {

struct WorldConfig {
  wire::FieldGeometry field;
  PhysicsConfig physics;
  CameraConfig camera;
  RobotConfig robot;
  BallConfig ball;
  RadioConfig radio;
  RefereeConfig referee;
  int robots_per_team = 5;  // the paper's five: a goalie and four roles (section 5.2.3)
  FaultConfig faults;       // none by default (fault_config.h)
  bool operator==(const WorldConfig&) const = default;
};

// What reached the teams during a tick.
struct TickEvents {
  std::vector<wire::RefereeCommand> referee;  // RefBox characters delivered now, to both teams
};

class World {
 public:
  World(const WorldConfig& config, std::uint64_t match_seed);
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const WorldConfig& config() const { return config_; }
  wire::TickRate rate() const { return physics_.rate(); }
  wire::Time now() const { return now_; }
  // Ticks between two camera frames (and two log frame lines).
  std::int64_t camera_period_ticks() const;

  // Puts a robot on the field (or moves it if it is there already), at rest.
  void place_robot(wire::TeamColour team, int id, wire::Vec2 pos_m, double theta_rad);
  // Puts the ball on the field; with a velocity it starts sliding, as if just kicked.
  void place_ball(wire::Vec2 pos_m, wire::Vec2 vel_mps);
  // A team's radio packets sent now; they reach the robots after the radio latency.
  void send_radio(wire::TeamColour team, const std::vector<wire::RadioPacket>& packets);
  // Game setup: gives a team its overhead camera, whose frames reach it after the vision
  // latency (camera_link.h). Its noise draws from the stream "<colour>/camera" of the match seed.
  void attach_camera(wire::TeamColour team, CameraOutput output, const DetectionNoise& noise);
  // A team's camera, or nothing before attach_camera.
  CameraLink* camera(wire::TeamColour team);
  // A scripted RefBox command, issued now and delivered after the referee latency.
  void inject_referee(wire::RefereeCommand command);
  // The first-half kickoff procedure of a match.
  void start_match();
  // The game running as after a force start, with no command sent (the scenario default).
  void start_running();

  // Instead of placements and a start: the world as at a moment of a match (world_state.h).
  // Its clock goes to state.now; robots not in the state are not on the field. Call before
  // any tick and before attach_camera.
  void restore(const WorldState& state);

  // One physics tick: now() advances by one.
  TickEvents step();

  WorldTruth truth() const;
  // Fills `out` in place, reusing its storage (the per-tick path of the referee).
  void fill_truth(WorldTruth& out) const;
  const Referee& referee() const { return referee_; }
  const Radio& radio(wire::TeamColour team) const { return radios_[wire::index(team)]; }
  const Ball& ball() const { return ball_; }
  const Robot* robot(wire::TeamColour team, int id) const;

 private:
  Robot* find_robot(wire::TeamColour team, int id);
  void apply_robot_faults();
  void send_referee(wire::RefereeCommand command);
  void deliver_radio();
  void drive_robots();
  bool handle_ball();
  void collect_touches();
  void run_referee();
  void apply(const RefereeOutput& out);
  TickEvents deliver_referee();

  WorldConfig config_;
  Physics physics_;
  Ball ball_;
  std::vector<Robot> robots_;  // yellow first, then blue, each by id
  std::uint64_t match_seed_;
  std::array<Radio, 2> radios_;
  std::array<std::optional<CameraLink>, 2> cameras_;
  Referee referee_;
  DelayLine<wire::RefereeCommand> referee_link_;  // the RefBox's serial line to the teams
  struct TimedRobotFault {
    std::int64_t tick = 0;
    RobotFault fault;
  };
  std::vector<TimedRobotFault> robot_faults_;  // by time; those before next_robot_fault_ applied
  std::size_t next_robot_fault_ = 0;
  struct RefereeLinkWindow {
    std::int64_t start_tick = 0, end_tick = 0, delay_ticks = 0;
    RefereeLinkFault fault;
    wire::RandomStream stream;
  };
  std::vector<RefereeLinkWindow> referee_faults_;
  std::vector<BallTouch> touches_;
  std::vector<BallTouch> handling_touches_;
  WorldTruth referee_view_;  // reused every tick to avoid an allocation
  wire::Time now_{0};
};

}  // namespace sim
