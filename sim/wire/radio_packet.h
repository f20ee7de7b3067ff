// One radio command to one robot, as the 2004 off-field computer sent it (paper, section
// 2.2.4): a velocity in the robot's own frame (x forward through the kicker), a kick speed,
// and the dribbler on or off. The robot keeps its last command until its watchdog expires.
#pragma once

namespace sim::wire {

struct RadioPacket {
  int robot_id = 0;
  double vx_mps = 0.0;          // forward, robot frame
  double vy_mps = 0.0;          // to the robot's left
  double omega_radps = 0.0;     // counter-clockwise
  double kick_speed_mps = 0.0;  // 0: no kick; otherwise kick when the ball is on the plate
  bool dribble = false;

  bool operator==(const RadioPacket&) const = default;
};

}  // namespace sim::wire
