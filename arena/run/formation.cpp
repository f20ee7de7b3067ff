// The opening formation (formation.h).
#include "arena/run/formation.h"

#include <array>
#include <cmath>

namespace arena {

namespace {

using sim::wire::TeamColour;
using sim::wire::Vec2;

// Field robots' slots in the team's own frame, as fractions of (half length, half width): two
// forwards wide of the circle, two defenders in front of the defense area, then more lines back
// for teams larger than five.
Vec2 field_slot(int k) {
  static constexpr std::array<Vec2, 4> kSlots{
      {{-0.35, 0.45}, {-0.35, -0.45}, {-0.65, 0.2}, {-0.65, -0.2}}};
  const Vec2 base = kSlots[static_cast<std::size_t>(k % 4)];
  const double back = 0.1 * (k / 4);  // a sixth robot and more stand a little further back
  return {base.x - back, base.y * (1.0 - 0.5 * back)};
}

void add_team(const sim::WorldConfig& config, TeamColour colour, std::vector<RobotStart>& out) {
  const double sign = colour == TeamColour::kYellow ? 1.0 : -1.0;  // yellow defends -x at first
  const int goalie = colour == TeamColour::kYellow ? config.referee.goalie_id_yellow
                                                   : config.referee.goalie_id_blue;
  const double hl = config.field.half_length();
  const double hw = config.field.half_width();
  const double robot_r = config.robot.radius_m;
  int k = 0;
  for (int id = 0; id < config.robots_per_team; ++id) {
    RobotStart r;
    r.team = colour;
    r.id = id;
    if (id == goalie) {
      r.pos_m = {sign * -(hl - robot_r - 0.02), 0.0};
    } else {
      const Vec2 slot = field_slot(k++);
      r.pos_m = {sign * slot.x * hl, slot.y * hw};
    }
    r.theta_rad = colour == TeamColour::kYellow ? 0.0 : std::acos(-1.0);  // facing the opponents
    out.push_back(r);
  }
}

}  // namespace

std::vector<RobotStart> kickoff_formation(const sim::WorldConfig& config) {
  std::vector<RobotStart> robots;
  add_team(config, TeamColour::kYellow, robots);
  add_team(config, TeamColour::kBlue, robots);
  return robots;
}

}  // namespace arena
