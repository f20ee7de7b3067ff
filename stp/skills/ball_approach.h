// From where a robot takes the ball (good SSL practice; the paper's GotoBall, Fig. 8): along
// the line from the target through the ball, from behind, so that the robot's front meets the
// ball already facing where it should go. For a moving ball the line is drawn through where the
// ball will be when the robot gets there. When the staging point behind the ball would be
// against a wall (the ball lies at a wall and must go along or away from it), the ball is
// instead approached facing the wall, to be pulled off it (PullOffWall). When an approach to a
// ball at a wall or by a defense area is blocked (a robot of either team on the staging or touching
// point, a field robot's keep-out round a defense area, a wall), it is turned to the nearest open
// one, up to 90 degrees either way (SkillConfig::approach_turn_max_rad): the ball is then met from
// the side, and pulled, driven or turned from there, instead of waited for behind the robot in the
// way.
//
//        target            line target -> ball; the robot stages at `behind`, then drives in
//          *  <-------- o ball <--- touch <----- behind      (dir points from ball to target)
//
// GotoBall, BumpToGoal and PullOffWall share this geometry so their transitions agree.
#pragma once

#include "sim/wire/vec2.h"
#include "stp/skills/skill_context.h"

namespace stp::skills {

struct BallApproach {
  Vec2 ball_m;                // the ball where the robot will meet it
  Vec2 dir;                   // unit: the push direction, the robot's heading at contact
  Vec2 behind_m;              // staging point: touch point plus approach_gap_m further back
  Vec2 touch_m;               // the robot's centre when its front touches the ball
  bool against_wall = false;  // the line's staging point is unreachable: dir faces the wall
  // The staging point on the target line (whether or not it is used) to its nearest wall.
  double line_behind_wall_m = 0.0;
  // The robot relative to the approach: along dir (negative behind the ball), across it
  // (positive to the left of dir), and the angle off the line behind (0: right behind).
  double along_m = 0.0;
  double side_m = 0.0;
  double cone_angle_rad = 0.0;
};

BallApproach ball_approach(const SkillContext& ctx);

// The approach pushes the ball toward our goal line (dir has a component toward -x, the team
// frame's own end) with the ball in front of the goal mouth (within goalie_mouth_margin_m
// beyond either post): a ball on our goal line can be touched only facing our goal, since the
// robot's centre cannot stand behind the line, and a clearing goalie that did so pushed it in
// (22 of 34 goalie own goals in five seed-1 matches).
bool pushes_at_our_goal(const SkillContext& ctx, const BallApproach& a);

}  // namespace stp::skills
