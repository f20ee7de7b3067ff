// Which of the team's own robots still answer their commands. A robot whose radio, motors or
// firmware have failed keeps being seen and keeps being tracked, and the play engine would keep
// giving it a role that no robot then plays. So each frame the commands sent to each robot over
// the last window_s are compared with what tracking saw it do over the same time: when the
// commands would have moved it by 1.5 x min_drive_m or more (with nothing, a wall, a robot or
// room for a ball, within clear_m of it on that side) or turned it by 2 x min_turn_rad or more,
// and it stayed frozen (within 5 mm and 0.05 rad, responsiveness.cpp), it is unresponsive. The
// window (well beyond the 65 ms latency of the loop) starts afresh when a robot is carried (half
// time, a placement). The team then takes it out of role assignment (paper, section 5.3: roles
// go to the robots available) and sends it a probe instead, a slow turn in place at probe_radps
// that cannot hurt anyone, until over a whole window it has turned by at least answer_fraction of
// the probe and not by spin_error_rad more; then it is responsive again.
//
// A spinning robot (one that turns by spin_error_rad more than told) is not taken out: on 60 s
// matches healthy robots lagging fast-swinging turn commands (the servo's bounded acceleration,
// the latency) looked the same. The paper does not cover failed robots: this is what a strong
// SSL team does. Pure data in, judgement out; no randomness. Not applied by the team yet: on the
// default tournament it still took healthy robots out (stp/team.cpp).
#pragma once

#include <deque>
#include <vector>

#include "sim/wire/radio_packet.h"
#include "stp/world/belief.h"

namespace stp::world {

struct ResponsivenessConfig {
  double window_s = 0.4;
  double min_drive_m = 0.04;
  double min_turn_rad = 0.2;
  double answer_fraction = 0.25;
  double spin_error_rad = 1.0;
  double clear_m = 0.06;  // room for a ball between the robot and what stops it
  double probe_radps = 1.0;
  bool operator==(const ResponsivenessConfig&) const = default;
};

class Responsiveness {
 public:
  explicit Responsiveness(const ResponsivenessConfig& config = {}) : config_(config) {}

  // One frame: `sent` holds the packets sent to the robots on the previous frame.
  void update(const Belief& belief, const std::vector<sim::wire::RadioPacket>& sent);
  bool responsive(int id) const;
  // The packet for an unresponsive robot: the probe.
  sim::wire::RadioPacket probe(int id) const;

 private:
  struct Sample {
    double dt_s = 0.0;
    Vec2 pos_m;
    double theta_rad = 0.0;
    Vec2 told_m;            // the displacement the command in force asked for over dt_s
    double told_rad = 0.0;  // and the turn
  };
  struct RobotState {
    int id = 0;
    std::deque<Sample> window;
    bool unresponsive = false;
  };
  RobotState& state(int id);
  bool blocked(const Belief& belief, const OwnRobot& robot, Vec2 direction) const;
  void judge(RobotState& s, const Belief& belief, const OwnRobot& robot);

  ResponsivenessConfig config_;
  std::vector<RobotState> robots_;  // by first appearance
};

}  // namespace stp::world
