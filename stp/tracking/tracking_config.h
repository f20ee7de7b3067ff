// Tunables of the tracker (paper, section 2.2.1: "a set of independent Extended Kalman-Bucy
// Filters for each object"). One plain struct per filter, every field with its unit and the
// reason for its default; the tracker takes a TrackerConfig by const reference and never
// changes it. Process noise is given as the spectral density q of a white acceleration
// (m^2/s^3, or rad^2/s^3 for turning): over dt it adds q dt^3/3 to a position variance,
// q dt^2/2 to the position-velocity covariance and q dt to a velocity variance.
#pragma once

#include <optional>
#include <string>

namespace stp::tracking {

// What the team knows of its robots and of the ball (sim defaults, DESIGN.md section 7).
struct BodyGeometry {
  double robot_radius_m = 0.09;     // 180 mm diameter (paper, Fig. 3)
  double front_distance_m = 0.075;  // centre to the flat front with kicker and dribbler
  double ball_radius_m = 0.0215;    // SSL rules
  // From a robot's centre to the centre of a ball held on its dribbler bar.
  double dribbler_offset_m() const { return front_distance_m + ball_radius_m; }
  bool operator==(const BodyGeometry&) const = default;
};

struct BallFilterConfig {
  // Vision of a 21.5 mm ball at 3.5 m: centroids are good to 1.5-3 mm.
  double measurement_std_m = 0.0025;
  // The two-phase carpet model of the simulator's ball (TIGERs and ER-Force measurements).
  double slide_decel_mps2 = 3.6;
  double roll_decel_mps2 = 0.35;
  double roll_ratio = 5.0 / 7.0;  // sliding turns into rolling at this fraction of its start speed
  // Rolling on open carpet the model is exact but for tiny effects, so the noise is small: a
  // larger one would make the stop point jitter (its error is speed * velocity error / decel).
  // Anything bigger (a bounce, a wrong phase) is caught by the gate and a reset.
  double rolling_noise_m2ps3 = 2e-5;
  // While sliding, the moment of the switch to rolling depends on the estimated speed at the
  // kick; refined from the first updates (BallFilter), it is good to a few milliseconds, and a
  // small noise lets the sliding frames inform the rolling speed (5/7 of the start speed).
  double sliding_noise_m2ps3 = 0.005;
  // Speed uncertainty added along the motion when the estimate switches to rolling.
  double switch_speed_std_mps = 0.05;
  // Near a robot the ball is pushed and dribbled (up to the robots' 3 m/s^2); kicks and hard
  // deflections, too fast for any noise level, are caught by the gate and reset.
  double near_robot_noise_m2ps3 = 2.0;
  // Centre to centre: robot radius + ball radius + 50 mm of margin.
  double near_robot_distance_m = 0.16;
  // A ball partly hidden under a robot's edge is reported with its visible fraction as its
  // confidence (stp/vision/ball_finder.h), and its centroid is off the centre toward the
  // visible side: the measurement's standard deviation grows by this times the hidden fraction
  // (slivers of a quarter of the ball are 10 to 14 mm off in whole matches).
  double occluded_std_m = 0.015;
  // Squared Mahalanobis distance of an acceptable measurement (2 dof: p = 0.9997).
  double gate_chi2 = 16.0;
  // Physics bounds every ball on this field: the kicker gives at most 4 m/s (paper, section
  // 2.2.4) and a robot drives at most 2 m/s, so no ball moves faster than max_speed_mps, and a
  // ball leaving a dribbler moves at most max_kick_speed_mps faster than the robot that held
  // it (with margins for a frame's noise, 0.1 m/s). A sighting that implies more is not a kick
  // but a ball put elsewhere (the referee places it at every restart) or an earlier estimate
  // that was wrong: the filter starts again there, at rest.
  double max_speed_mps = 6.5;
  double max_kick_speed_mps = 4.5;
  // The kicker fires along the robot's front: a ball leaving a dribbler faster than a release
  // (kick_from_rest_speed_mps) moves away from the front within this angle of it, or it was
  // not on that dribbler.
  double kick_cone_rad = 0.7;
  // A far measurement away from robots is trusted only when a second one, in the next frame,
  // agrees with it (two far sightings at most max_speed_mps apart, plus the margin).
  double reset_margin_m = 0.05;
  // After a reset the velocity is the difference of two measurements at most this far apart.
  double reset_velocity_window_s = 0.15;
  double reset_velocity_std_mps = 1.0;
  // A newly seen ball starts at rest with this uncertainty (wide enough to gate a 4 m/s ball).
  double initial_velocity_std_mps = 2.0;
  // The speed at the start of sliding is re-estimated from the updates during this time after
  // a kick or contact (the kick itself falls between two frames); a 4 m/s kick slides 0.32 s.
  double slide_refine_s = 0.35;
  // A ball slower than this before a kick is taken to have left from where it was last seen.
  double kick_from_rest_speed_mps = 0.5;
  // A near-robot update that changes the speed by more than this is a contact: sliding restarts.
  double contact_speed_change_mps = 0.5;
  // Unseen for longer, the next sighting anywhere resets the filter at once.
  double lost_s = 0.3;
  // Paper, section 6.3: a ball last seen within this distance of a robot's dribbler point and
  // then not seen is on that robot's dribbler, unless it was leaving the robot faster than
  // dribbler_leaving_speed_mps.
  double dribbler_capture_m = 0.12;
  double dribbler_leaving_speed_mps = 0.5;
  // Walls (stp/tracking/ball_walls.h): the ball's restitution against them (ER-Force
  // measurements, as the simulator's), and the speed uncertainty a bounce adds.
  double wall_restitution = 0.6;
  double wall_bounce_speed_std_mps = 0.1;
  // Uncertainty of a ball believed on a dribbler.
  double dribbler_position_std_m = 0.02;
  double dribbler_velocity_std_mps = 0.3;
  bool operator==(const BallFilterConfig&) const = default;
};

struct OwnRobotFilterConfig {
  double position_std_m = 0.0025;  // centre marker centroid
  double theta_std_rad = 0.015;    // orientation from the pattern fit
  // Without a known command, a robot may accelerate at its limit of 3 m/s^2 at any time.
  double free_accel_noise_m2ps3 = 0.3;
  double free_alpha_noise_rad2ps3 = 2.0;
  // With its command known, the servo model predicts the robot well; pushes and lost packets
  // remain.
  double commanded_accel_noise_m2ps3 = 0.02;
  double commanded_alpha_noise_rad2ps3 = 0.2;
  double gate_chi2 = 25.0;    // 3 dof (x, y, theta)
  int outliers_to_reset = 2;  // one wrong identification is ignored; a placed robot resets
  double lost_s = 1.0;        // unseen for longer: dropped from the belief
  double initial_velocity_std_mps = 1.0;
  double initial_omega_std_radps = 3.0;
  // The robot's servo (sim RobotConfig): it moves its velocity toward the command at a bounded
  // acceleration; the team knows its own hardware.
  double max_speed_mps = 2.0;
  double max_accel_mps2 = 3.0;
  double max_omega_radps = 10.0;
  double max_alpha_radps2 = 40.0;
  double radio_latency_s = 0.015;  // a command sent at t acts from t + latency (DESIGN.md 7)
  double command_timeout_s = 0.1;  // the robot's watchdog: an older command stops the robot
  // Contact (own_robot_filter.h). The robot's contacts with the walls: Coulomb friction as the
  // simulator mixes it, sqrt(0.3 robot x 0.2 painted wood); a real team measures its own.
  double wall_friction = 0.245;
  // How far back (at least) a frame's posterior is predicted to the new frame to judge the
  // motion models: about the latency plus a frame, the horizon the belief is predicted over.
  double model_check_horizon_s = 0.09;
  // The models' squared errors are smoothed over frames with this weight of the newest.
  double model_error_weight = 0.6;
  // The commanded model is given up when its smoothed error exceeds both this floor and
  // disturbed_ratio times the free model's, and taken back when it falls under either; the
  // translation's floor is 1.6 position sigmas, the rotation's 1.7 heading sigmas.
  double model_error_floor_m = 0.004;
  double model_turn_error_floor_rad = 0.025;
  double disturbed_ratio = 2.0;
  // A measurement this far from the prediction is a wrong identification or a robot moved by
  // hand (the gate), not a push: two robot radii.
  double push_max_m = 0.18;
  bool operator==(const OwnRobotFilterConfig&) const = default;
};

struct OpponentTrackerConfig {
  double position_std_m = 0.0025;
  double accel_noise_m2ps3 = 0.3;  // as an own robot without commands
  double initial_velocity_std_mps = 1.0;
  // A detection joins a track within base + growth * (time unseen), at most max. Robots are
  // 180 mm wide, so two robots' centres are never closer than the base radius allows to confuse.
  double gate_base_m = 0.15;
  double gate_growth_mps = 1.0;
  double gate_max_m = 0.5;
  int confirm_frames = 2;       // a track is reported once seen in this many consecutive frames
  double delete_after_s = 0.5;  // a confirmed track unseen for longer is deleted
  bool operator==(const OpponentTrackerConfig&) const = default;
};

struct TrackerConfig {
  BodyGeometry body;
  BallFilterConfig ball;
  OwnRobotFilterConfig own;
  OpponentTrackerConfig opponents;
  bool operator==(const TrackerConfig&) const = default;

  // The first field that is out of range ("ball.gate_chi2 must be > 0"), or nothing.
  std::optional<std::string> validate() const;
};

}  // namespace stp::tracking
