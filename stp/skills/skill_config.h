// The numbers the skills reason with (paper, section 4.2: "each skill typically requires a large
// number of parameters to define its behavior and transition properties"), in one aggregate so
// a team config can tune them (paper, section 6.1: "use of configuration files to specify
// parameters for tactics and skills"). Units are in the names; each group says where its
// defaults come from. The team may not include sim/, so the robot's hardware is restated here
// from sim/robot.h (RobotConfig) and sim/ball.h (BallConfig); the robot and ball radii come from
// the belief (world_model.h), which the team config sets.
#pragma once

namespace stp::skills {

struct SkillConfig {
  // --- Hardware (sim/robot.h RobotConfig; the paper, sections 2.1 and 2.2.4) ---
  // The kicker fires when the ball is within 6 mm of the plate: Kick closes that gap itself
  // (kick_push_m). Speed and acceleration limits (2 m/s, 3 m/s^2) are the navigator's
  // (nav::MotionLimits); skills only lower them (nav::RobotCommand caps).
  double front_distance_m = 0.075;     // centre to the flat front (kicker plate, dribbler bar)
  double front_half_width_m = 0.0497;  // half the chord of the front: sqrt(0.09^2 - 0.075^2)
  double dribbler_reach_m = 0.012;     // the bar grips a ball this close
  double kick_speed_max_mps = 4.0;     // kicks are 3.5-4 m/s (section 2.2.4)
  double kick_recharge_s = 0.5;        // capacitor recharge between kicks
  // The dribbler holds the 46 g ball with at most 0.25 N (about 5.4 m/s^2): carrying the ball,
  // the robot keeps to 1 m/s and turns slowly (centripetal and tangential accelerations of the
  // ball, 0.1 m ahead of the centre, stay well inside the grip).
  double dribble_max_speed_mps = 1.0;
  double dribble_max_omega_radps = 2.5;

  // --- Sensors (ball_sensors.h); margins cover ~3 mm tracking noise at 30 Hz ---
  double on_front_enter_gap_m = 0.02;  // ball surface to the front plane: the ball is on the front
  double on_front_exit_gap_m = 0.04;   // ... and stays on it until it is this far (hysteresis)
  double on_front_side_margin_m = 0.005;  // beyond the front's half width
  double on_dribbler_noise_m = 0.008;     // added to the dribbler's reach for the estimate's noise
  double ball_visible_age_s = 0.1;        // seen within this: visible (3 frames at 30 Hz)
  double ball_lost_s = 0.5;               // unseen, not on the dribbler, this long: lost
  double opponent_on_ball_gap_m = 0.04;   // opponent surface to ball surface: it holds the ball
  double opponent_off_ball_gap_m = 0.08;  // ... until the gap exceeds this (hysteresis)
  double kick_seen_speed_mps = 1.0;       // a ball leaving the front this fast after a kick command
  double stuck_speed_mps = 0.05;          // slower than this, and turning slower than
  double stuck_omega_radps = 0.3;         // this, the robot is not moving
  double stuck_s = 0.5;                   // not moving this long: stuck
  // The ball is still while it stays within ball_still_m of one point (the referee's stuck rule
  // uses 3 cm; 2 cm is above the ~3 mm tracking noise and below it).
  double ball_still_m = 0.02;
  // Pinned: the ball at our robot, held from the other side by a wall (its surface within
  // pinned_wall_gap_m of one) or an opponent (on the ball, opponent_on_ball_gap_m), or crowded
  // (below), and still for pinned_s. The referee frees a ball stuck for 3 s; 0.6 s of pushing
  // without result leaves time for a spin (spin_timeout_s) and a second try before that.
  double pinned_wall_gap_m = 0.03;
  double pinned_s = 0.6;
  // ... or crowded: an opponent's centre within this of the ball's, the referee's "stuck
  // between robots" (sim/referee.h, stuck_robot_distance_m): a ball we hold still there,
  // pressed against a body that does not touch the ball, is stopped all the same. Teammates do
  // not count (a ball beside a teammate may be his, being received or held).
  double pinned_crowd_m = 0.2;
  double clear_tolerance_rad = 0.6;  // KickAnywhere and the goalie: "roughly toward target"
  // The goalie clears along the line from our goal through the ball, aiming this far past it.
  double goalie_clear_distance_m = 1.0;

  // --- GotoBall: behind the ball, then drive through it (good SSL practice) ---
  double approach_gap_m = 0.1;         // staging point this far behind the touching position
  double approach_cone_rad = 0.35;     // inside this cone behind the ball: final approach
  double approach_heading_rad = 0.35;  // ... and facing the push direction within this
  double final_approach_m = 0.35;      // ... and this close (centre to ball centre)
  double approach_speed_mps = 0.8;     // final approach speed
  double approach_funnel_gain = 3.0;   // aim this many times the side offset further back
  double touch_push_m = 0.015;         // aim this far into the ball so the front meets it
  double ball_avoid_margin_m = 0.03;   // clearance kept from the ball while getting behind it
  double dribble_on_m = 0.3;           // dribbler on within this of the ball
  double intercept_speed_mps = 1.5;    // a moving ball is met where it will be after dist / this
  double intercept_max_s = 0.6;        // ... looking no further ahead than this
  // The staging point must leave this between the robot's centre and a wall (the navigator
  // keeps the centre 0.1 m off the walls); otherwise the ball is approached facing the wall.
  double wall_clearance_m = 0.11;
  // A blocked approach (ball_approach.h: a robot on its staging or touching point, the defense
  // area's keep-out, a wall) is turned in steps of approach_turn_step_rad, up to
  // approach_turn_max_rad either way, to the nearest open one. Open means: both points
  // approach_robot_margin_m clear of every other robot's body, the staging point
  // approach_wall_margin_m inside the navigator's wall bounds (robot radius off the walls),
  // and for a field robot both points outside the defense areas grown by the robot's radius
  // and approach_area_margin_m, the navigator's defense_margin_m (stp/nav/navigator.h).
  // 15 degree steps up to square to the line: an opponent standing right behind the ball blocks
  // every approach within 78 degrees of it. A ball at a wall is still approached facing into it
  // (square to the wall, the touching point would be inside the wall).
  double approach_turn_step_rad = 0.2618;
  double approach_turn_max_rad = 1.5708;
  double approach_robot_margin_m = 0.02;
  double approach_wall_margin_m = 0.01;
  double approach_area_margin_m = 0.05;
  // Back from StealBall or PullOffWall, GotoBall waits this long before handing over to it
  // again: the opponent-on-ball and on-front predicates flicker on a ball at their thresholds
  // (a dribbled ball bounces on the bar), and ten frames tell a ball that left from noise.
  double reentry_hold_s = 0.35;
  double drive_enter_side_m = 0.03;  // the ball within this of the front's centre: drive it
  double drive_exit_side_m = 0.045;  // DriveToGoal gives up beyond this (hysteresis)

  // --- StealBall ---
  double steal_engage_m = 0.45;  // GotoBall steals within this (centre to ball)
  double steal_release_m = 0.6;  // StealBall gives up beyond this
  double steal_speed_mps = 1.0;
  double steal_through_m = 0.06;  // drive this far past the ball's centre
  // Within this of the ball (centre to centre; a robot length and a half of room to turn in),
  // unless coming at the opponent's front or sending the ball at our goal (the push within
  // acos(steal_front_cos) of the line back into its dribbler, or of the line to our goal),
  // StealBall drives straight into the ball from where it is.
  double steal_direct_m = 0.35;
  double steal_front_cos = 0.5;
  // A steal that has not got the ball after this goes back to GotoBall to approach anew (an
  // opponent shielding the ball keeps turning it away; the referee's stuck rule fires at 3 s).
  double steal_timeout_s = 2.0;

  // --- DriveToGoal and DribbleToPosition ---
  double pivot_rad = 0.35;        // aim error above this: turn about the ball before driving
  double drive_carrot_m = 0.4;    // drive toward a point at most this far ahead of the ball
  double dribble_arrive_m = 0.1;  // DribbleToPosition turns to the final heading within this

  // --- BumpToGoal ---
  double bump_enter_m = 0.5;        // the shot target within this of the ball: bump it
  double bump_exit_m = 0.8;         // ... until it is this far
  double bump_cone_rad = 0.3;       // behind the ball within this to start bumping
  double bump_exit_cone_rad = 0.6;  // ... and within this to go on
  double bump_reach_m = 0.1;        // start bumping with the front this close to the ball
  double bump_lose_m = 0.25;        // the front this far from the ball: it got away
  double bump_speed_mps = 1.5;
  double bump_through_m = 0.3;

  // --- Kick ---
  double aim_exit_factor = 2.0;  // Kick gives up when the aim error exceeds this x tolerance
  double kick_timeout_s = 0.5;   // no kick within this: back to driving
  double kick_retry_s = 0.3;     // after a kick timeout, drive this long before trying again
  double kick_push_m = 0.02;     // close the last gap to the plate
  double kick_approach_speed_mps = 0.5;

  // --- SpinAtBall ---
  // The ball's contacts are frictionless (sim/ball.h), so the robot's round side slides past a
  // ball without moving it: only the edge of the flat front, swept round, pushes the ball
  // sideways. The robot therefore presses toward the ball while it spins, so that the front's
  // edge meets the ball as it comes round (the front lies 15 mm inside the body's circle).
  double spin_wall_m = 0.2;        // robot centre this close to a wall, stuck: spin
  double spin_near_ball_m = 0.05;  // ... with the ball's surface this close to the robot's
  double spin_omega_radps = 8.0;   // a turn in 0.8 s: the front's edge meets the ball within it
  double spin_press_mps = 0.4;     // toward the ball while spinning
  double spin_moved_m = 0.05;      // the ball moved this far: free
  double spin_timeout_s = 1.0;     // more than a full turn at spin_omega_radps
  // After a spin that did not free the ball, GotoBall first backs off this far from the ball (a
  // pinned ball is let go, an opponent pressing on it moves it), for at most spin_backoff_s.
  double spin_backoff_m = 0.12;
  double spin_backoff_s = 0.5;

  // --- PullOffWall ---
  double pull_clear_margin_m = 0.03;  // behind the ball reachable with this to spare: done
  double pull_speed_mps = 0.5;
  double pull_step_m = 0.15;
  double pull_timeout_s = 2.0;

  // --- ReceiveBall ---
  double receive_moving_mps = 0.3;  // faster than this toward the robot: meet it on its line
  double receive_coming_mps = 0.5;  // GotoBall hands back to ReceiveBall above this
  double receive_near_m = 0.6;
  double receive_far_m = 0.9;   // GotoBall (Receive) gives the ball up beyond this
  double receive_move_m = 0.5;  // within this of the meeting point: straight there
  // One-touch aim: the front faces normalise(out + w * in), `out` toward the deflection target,
  // `in` toward the incoming ball. The simulated kicker sets the ball's velocity to the plate's
  // plus the kick along the heading, discarding the incoming ball's motion (sim/robot.cpp,
  // try_kick), so w = 0 (face the target) is exact there; w = 1 is the bisector, the usual
  // approximation for a kicker that adds to a reflected ball.
  double one_touch_incoming_weight = 0.0;
  // The front turns at most this far from the incoming ball: beyond it the ball would meet the
  // robot's round side rather than the plate (a 0.1 m plate on a 0.18 m body).
  double one_touch_max_rad = 1.0;
  // Settling: in the last receive_cushion_s before the ball arrives the robot gives way along
  // its path by receive_cushion_m, so the ball meets a front moving with it and does not bounce
  // off (restitution 0.6, sim/ball.h) out of the dribbler's reach.
  double receive_cushion_s = 0.3;
  double receive_cushion_m = 0.15;

  // --- Position and Block while robots take their places (skill_context.h) ---
  // Below every placement margin the rules keep (position.h: 2 cm beyond the 500 mm circle, 5 cm
  // behind the penalty line, the robot's radius inside its half), above belief noise (1-2 mm).
  double placement_hold_m = 0.02;

  // --- Block and Goalie ---
  double block_move_m = 0.3;             // within this of the point: straight there
  double block_robot_margin_m = 0.01;    // ... unless a robot is within two radii plus this
  double goalie_clear_enter_mps = 0.25;  // the ball slower than this in our defense area: clear
  double goalie_clear_exit_mps = 0.6;    // faster than this: block again
  // "In our defense area" for clearing reaches this far beyond its line: the field robots keep
  // off a ball within the navigator's goalie_ball_margin_m (0.10) of the area, the band they
  // cannot play from outside the area's keep-out, so the goalie must take such a ball or nobody
  // does (a ball 2 cm out lay untouched for 500 s of a match; balls 6-11 cm beside the area at
  // the end wall lay until the referee freed them).
  double goalie_clear_enter_margin_m = 0.10;
  double goalie_area_margin_m = 0.13;  // the ball this far out of the area: block again
  // The goalie does not clear a ball whose approach would push it at our goal (ball_approach.h
  // pushes_at_our_goal): the mouth's half width plus this (a ball pushed just outside a post
  // glances in), and holds its block point clear of a slow ball by ball_avoid_margin_m.
  double goalie_mouth_margin_m = 0.05;

  // --- The machine (skill_machine.h) ---
  int max_transitions_per_frame = 3;  // chained transitions within a frame (no endless loops)

  bool operator==(const SkillConfig&) const = default;
};

}  // namespace stp::skills
