// Skill command to radio packet; see navigator.h.
#include "stp/nav/navigator.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "stp/world/defense_area.h"

namespace stp::nav {

namespace {

// A forbidden zone the robot is already inside is left out of its obstacles: the planner could
// not start from inside it, and the command's target (outside it) leads the robot out.
void add_circle_unless_inside(ObstacleSet& set, const Circle& c, Vec2 robot) {
  if ((robot - c.centre_m).norm() < c.radius_m) return;
  set.circles.push_back(c);
}

bool inside(const Box& b, Vec2 p) {
  return p.x > b.min_m.x && p.x < b.max_m.x && p.y > b.min_m.y && p.y < b.max_m.y;
}

// A forbidden area `core` grown into `b` by the robot's reach. A robot outside `b` has it as an
// obstacle. A robot inside `b` but not in `core` (it was pushed, or the area grew with a ball on
// its dribbler) keeps it too, with the side it is nearest moved to just beyond it: it may slide
// along or leave, but not go deeper, where dropping the box would let it drive in. A robot in
// `core` itself is let out: the box is left out.
void add_keep_out_box(ObstacleSet& set, Box b, const Box& core, Vec2 robot) {
  if (inside(core, robot)) return;
  if (inside(b, robot)) {
    constexpr double kClear = 1e-3;
    const double to_side[4] = {robot.x - b.min_m.x, b.max_m.x - robot.x, robot.y - b.min_m.y,
                               b.max_m.y - robot.y};
    const int nearest = static_cast<int>(std::min_element(to_side, to_side + 4) - to_side);
    if (nearest == 0) b.min_m.x = robot.x + kClear;
    if (nearest == 1) b.max_m.x = robot.x - kClear;
    if (nearest == 2) b.min_m.y = robot.y + kClear;
    if (nearest == 3) b.max_m.y = robot.y - kClear;
  }
  set.boxes.push_back(b);
}

// The motion target for a way-point: the goal itself, or a point past an intermediate way-point
// along the path so that the robot drives through it instead of braking for it.
Vec2 motion_target(const PlanResult& plan, double lookahead_m) {
  const Vec2 wp = plan.next_waypoint_m;
  if (plan.path.size() < 3) return wp;
  double remaining = 0.0;
  for (std::size_t i = 1; i + 1 < plan.path.size(); ++i)
    remaining += (plan.path[i + 1] - plan.path[i]).norm();
  const Vec2 d = plan.path[1] - plan.path[0];
  const double len = d.norm();
  if (len <= 1e-9) return wp;
  return wp + d * (std::min(lookahead_m, remaining) / len);
}

}  // namespace

namespace {

// v_mps with its component along the unit n (toward a forbidden zone `d` away, or `depth` inside
// it) limited: see guard_box.
Vec2 guard_toward(Vec2 v_mps, Vec2 n, double d, double depth, double accel_mps2, double dt_s,
                  double escape_gain_per_s, double escape_max_mps) {
  // The fastest approach from which braking at accel_mps2 after one period still stops in d.
  const double a = accel_mps2;
  // Inside, the robot was pushed in (an opponent, the ball on its dribbler): it backs out.
  const double allowed =
      d > 0.0 ? std::max(0.0, -a * dt_s + std::sqrt(a * a * dt_s * dt_s + 2.0 * a * d))
              : -std::min(escape_max_mps, escape_gain_per_s * depth);
  const double toward = v_mps.dot(n);
  if (toward <= allowed) return v_mps;
  return v_mps - n * (toward - allowed);
}

}  // namespace

Vec2 guard_box(Vec2 p, Vec2 v_mps, const Box& box, double accel_mps2, double dt_s,
               double escape_gain_per_s, double escape_max_mps) {
  const Vec2 q{std::clamp(p.x, box.min_m.x, box.max_m.x),
               std::clamp(p.y, box.min_m.y, box.max_m.y)};
  Vec2 n;  // unit, pointing into the box
  double d = 0.0;
  double depth = 0.0;
  if ((q - p).norm() > 1e-9) {
    d = (q - p).norm();
    n = (q - p) / d;
  } else {
    // Inside (or on the boundary): the nearest face is the way out; deeper is forbidden. The box
    // is a defense area at one end of the field: its face beyond the goal line (the one farther
    // from the centre line) is no way out, only the way into the goal's back.
    double to_face[4] = {p.x - box.min_m.x, box.max_m.x - p.x, p.y - box.min_m.y,
                         box.max_m.y - p.y};
    to_face[box.min_m.x + box.max_m.x < 0.0 ? 0 : 1] = std::numeric_limits<double>::infinity();
    const int k = static_cast<int>(std::min_element(to_face, to_face + 4) - to_face);
    const Vec2 inward[4] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    n = inward[k];
    depth = to_face[k];
  }
  return guard_toward(v_mps, n, d, depth, accel_mps2, dt_s, escape_gain_per_s, escape_max_mps);
}

Vec2 guard_circle(Vec2 p, Vec2 v_mps, Vec2 centre_m, double radius_m, double accel_mps2,
                  double dt_s, double escape_gain_per_s, double escape_max_mps) {
  const Vec2 to_centre = centre_m - p;
  const double dist = to_centre.norm();
  // On the centre itself any way is out: the one it is driving, else +x (toward their goal).
  const double speed = v_mps.norm();
  const Vec2 out = speed > 1e-9 ? v_mps / speed : Vec2{1.0, 0.0};
  const Vec2 n = dist > 1e-9 ? to_centre / dist : -out;  // n points in
  return guard_toward(v_mps, n, std::max(0.0, dist - radius_m), std::max(0.0, radius_m - dist),
                      accel_mps2, dt_s, escape_gain_per_s, escape_max_mps);
}

bool keep_off_goalies_ball(const world::Belief& belief, const RobotCommand& command,
                           const NavigatorConfig& config) {
  return belief.ball.valid && command.avoid_our_defense_area &&
         world::in_defense_area(belief.field, belief.ball.pos_m, -1, config.goalie_ball_margin_m);
}

ObstacleSet obstacles_for(const world::Belief& belief, int robot_id, const RobotCommand& command,
                          const NavigatorConfig& config) {
  const double r = belief.robot_radius_m;
  ObstacleSet set;
  set.bounds = field_bounds(belief.field, r, config.wall_margin_m);
  const world::OwnRobot* self = belief.robot(robot_id);
  const Vec2 at = self != nullptr ? self->pos_m : Vec2{};
  for (const world::OwnRobot& o : belief.own) {
    if (o.id == robot_id) continue;
    set.circles.push_back(inflated_circle(o.pos_m, r, r, config.robot_margin_m));
  }
  for (const world::Opponent& o : belief.opponents)
    set.circles.push_back(inflated_circle(o.pos_m, r, r, config.robot_margin_m));
  if (belief.ball.valid) {
    const bool goalies_ball = keep_off_goalies_ball(belief, command, config);
    if (command.avoid_ball || goalies_ball) {
      const double margin = std::max(command.avoid_ball ? command.ball_margin_m : 0.0,
                                     goalies_ball ? config.goalie_ball_margin_m : 0.0);
      add_circle_unless_inside(
          set, inflated_circle(belief.ball.pos_m, belief.ball_radius_m, r, margin), at);
    }
    if (command.ball_keep_out_m > 0.0)
      add_circle_unless_inside(set, {belief.ball.pos_m, command.ball_keep_out_m}, at);
  }
  // With the ball on its dribbler the robot reaches further: the ball's centre must stay out of
  // the area too (the referee judges where the ball is).
  const double reach = command.dribble ? r + belief.ball_radius_m : r;
  for (const int sign : {-1, +1}) {
    if (!(sign < 0 ? command.avoid_our_defense_area : command.avoid_their_defense_area)) continue;
    add_keep_out_box(set, defense_area(belief.field, sign, reach, config.defense_margin_m),
                     defense_area(belief.field, sign, 0.0, 0.0), at);
  }
  return set;
}

Navigator::Navigator(int robot_id, const NavigatorConfig& config, sim::wire::RandomStream stream)
    : robot_id_(robot_id), config_(config), planner_(config.errt, stream) {}

NavigationResult Navigator::drive(const RobotCommand& command, const world::Belief& belief) {
  NavigationResult out;
  out.packet.robot_id = robot_id_;
  const world::OwnRobot* self = belief.robot(robot_id_);
  if (self == nullptr || command.mode == CommandMode::kStop) return out;
  out.packet.kick_speed_mps = command.kick_speed_mps;
  out.packet.dribble = command.dribble;
  if (command.mode == CommandMode::kVelocity) {
    out.packet.vx_mps = command.vx_mps;
    out.packet.vy_mps = command.vy_mps;
    out.packet.omega_radps = command.omega_radps;
    guard_our_defense_area(command, belief, *self, out.packet);
    return out;
  }
  const Vec2 goal = held_target(command);
  Vec2 target = goal;
  // A direct move (a skill's last approach) is planned too when it could touch the goalie's
  // ball: the plan keeps off it.
  const bool planned =
      command.mode == CommandMode::kNavigate ||
      (command.mode == CommandMode::kMove && keep_off_goalies_ball(belief, command, config_));
  ObstacleSet obstacles;
  if (planned) {
    obstacles = obstacles_for(belief, robot_id_, command, config_);
    out.plan = planner_.plan(self->pos_m, goal, obstacles);
    target = motion_target(*out.plan, config_.waypoint_lookahead_m);
  }
  // Buried with no free point near (pressed into a corner by a robot, inside the margins of
  // the ball and a wall), the robot still drives at its goal, sliding along what holds it
  // (slide_velocity): standing still there left a ball at the wall until the referee freed it.
  const bool buried = out.plan && out.plan->status == PlanStatus::kStartBlocked;
  if (buried) target = goal;
  MotionLimits limits = config_.limits;
  if (command.max_speed_mps > 0.0)
    limits.max_speed_mps = std::min(limits.max_speed_mps, command.max_speed_mps);
  if (command.max_omega_radps > 0.0)
    limits.max_omega_radps = std::min(limits.max_omega_radps, command.max_omega_radps);
  const MotionState state{self->pos_m, self->vel_mps, self->theta_rad, self->omega_radps};
  out.motion = motion_command(state, {target, command.theta_rad}, limits, belief.dt_s);
  if (buried) slide(obstacles, self->pos_m, out.motion);
  out.packet.vx_mps = out.motion.vx_mps;
  out.packet.vy_mps = out.motion.vy_mps;
  out.packet.omega_radps = out.motion.omega_radps;
  guard_our_defense_area(command, belief, *self, out.packet);
  return out;
}

// The motion's world velocity slid along the obstacles holding the robot, and its robot-frame
// velocity turned as motion control turned it (motion_control.h: the heading expected half-way
// through the period).
void Navigator::slide(const ObstacleSet& obstacles, Vec2 at_m, MotionCommand& motion) {
  const Vec2 robot{motion.vx_mps, motion.vy_mps};
  const Vec2 world = motion.world_vel_mps;
  const double turn = std::atan2(robot.cross(world), robot.dot(world));
  motion.world_vel_mps = slide_velocity(obstacles, at_m, world);
  const Vec2 slid = motion.world_vel_mps.rotated(-turn);
  motion.vx_mps = slid.x;
  motion.vy_mps = slid.y;
}

Vec2 Navigator::held_target(const RobotCommand& command) {
  if (command.hold_target_m <= 0.0) {
    held_.reset();
    return command.target_m;
  }
  if (!held_ || (command.target_m - *held_).norm() > command.hold_target_m)
    held_ = command.target_m;
  return *held_;
}

// The packet's robot-frame velocity in the world frame with the heading expected half-way
// through the period (as motion control turns it, motion_control.h), guarded, and back.
void Navigator::guard_our_defense_area(const RobotCommand& command, const world::Belief& belief,
                                       const world::OwnRobot& self,
                                       sim::wire::RadioPacket& packet) const {
  if (!command.avoid_our_defense_area) return;
  const double reach =
      command.dribble ? belief.robot_radius_m + belief.ball_radius_m : belief.robot_radius_m;
  const Box box = defense_area(belief.field, -1, reach, config_.defense_guard_margin_m);
  const double heading = self.theta_rad + 0.5 * packet.omega_radps * belief.dt_s;
  const Vec2 world = Vec2{packet.vx_mps, packet.vy_mps}.rotated(heading);
  const double accel = config_.defense_guard_accel_share * config_.limits.max_accel_mps2;
  Vec2 guarded = world;
  // The goalie's ball: the planned paths keep off it, but a robot already within the margin (the
  // ball rolled at it, or came into the goalie's band beside it) has it left out of its
  // obstacles. Here it backs away instead, whatever its skill: seen in a match, a field robot
  // 1 cm from a ball just inside the area turned on the spot as the goalie came to clear it,
  // touched it, and gave a penalty.
  if (keep_off_goalies_ball(belief, command, config_)) {
    const double keep_m =
        belief.robot_radius_m + belief.ball_radius_m + config_.goalie_ball_margin_m;
    guarded =
        guard_circle(self.pos_m, guarded, belief.ball.pos_m, keep_m, accel, belief.dt_s,
                     config_.defense_guard_escape_gain_per_s, config_.defense_guard_escape_max_mps);
    // Holding it, the robot lets go: an opponent pushing robot and ball toward the area would
    // otherwise carry both over the line faster than the robot can back out (seen against
    // press: dribbling off the end wall beside the area, shoved across its corner).
    if ((self.pos_m - belief.ball.pos_m).norm() < keep_m) packet.dribble = false;
  }
  guarded =
      guard_box(self.pos_m, guarded, box, accel, belief.dt_s,
                config_.defense_guard_escape_gain_per_s, config_.defense_guard_escape_max_mps);
  // In our goal (it followed the ball in, or was pushed) the only way out is the mouth: out
  // through the box's nearest side face it would drive into the goal's side wall. Seen in a
  // match: a field robot escaping through the face behind the goal line sat in the goal for
  // the last 425 s, touching every ball that came in (four penalties).
  if (self.pos_m.x < -belief.field.half_length())
    guarded = {std::max(world.x, config_.defense_guard_escape_max_mps), world.y};
  if ((guarded - world).squared_norm() <= 0.0) return;
  const Vec2 robot = guarded.rotated(-heading);
  packet.vx_mps = robot.x;
  packet.vy_mps = robot.y;
}

}  // namespace stp::nav
