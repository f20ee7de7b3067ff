// Range checks of the tracker's tunables; see tracking_config.h.
#include "stp/tracking/tracking_config.h"

#include <cmath>
#include <initializer_list>
#include <utility>

namespace stp::tracking {

namespace {

using Field = std::pair<const char*, double>;

// The first field that is not a finite number greater than zero (or >= 0 when `may_be_zero`).
std::optional<std::string> first_bad(std::initializer_list<Field> fields, bool may_be_zero) {
  for (const auto& [name, value] : fields) {
    const bool ok = std::isfinite(value) && (may_be_zero ? value >= 0.0 : value > 0.0);
    if (!ok) return std::string(name) + (may_be_zero ? " must be >= 0" : " must be > 0");
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> TrackerConfig::validate() const {
  const BallFilterConfig& b = ball;
  const OwnRobotFilterConfig& o = own;
  const OpponentTrackerConfig& p = opponents;
  if (auto bad = first_bad({{"body.robot_radius_m", body.robot_radius_m},
                            {"body.front_distance_m", body.front_distance_m},
                            {"body.ball_radius_m", body.ball_radius_m},
                            {"ball.measurement_std_m", b.measurement_std_m},
                            {"ball.slide_decel_mps2", b.slide_decel_mps2},
                            {"ball.roll_decel_mps2", b.roll_decel_mps2},
                            {"ball.roll_ratio", b.roll_ratio},
                            {"ball.gate_chi2", b.gate_chi2},
                            {"ball.max_speed_mps", b.max_speed_mps},
                            {"ball.max_kick_speed_mps", b.max_kick_speed_mps},
                            {"ball.kick_cone_rad", b.kick_cone_rad},
                            {"ball.reset_velocity_window_s", b.reset_velocity_window_s},
                            {"ball.reset_velocity_std_mps", b.reset_velocity_std_mps},
                            {"ball.initial_velocity_std_mps", b.initial_velocity_std_mps},
                            {"ball.lost_s", b.lost_s},
                            {"ball.dribbler_position_std_m", b.dribbler_position_std_m},
                            {"ball.dribbler_velocity_std_mps", b.dribbler_velocity_std_mps},
                            {"own.position_std_m", o.position_std_m},
                            {"own.theta_std_rad", o.theta_std_rad},
                            {"own.gate_chi2", o.gate_chi2},
                            {"own.lost_s", o.lost_s},
                            {"own.initial_velocity_std_mps", o.initial_velocity_std_mps},
                            {"own.initial_omega_std_radps", o.initial_omega_std_radps},
                            {"own.max_speed_mps", o.max_speed_mps},
                            {"own.max_accel_mps2", o.max_accel_mps2},
                            {"own.max_omega_radps", o.max_omega_radps},
                            {"own.max_alpha_radps2", o.max_alpha_radps2},
                            {"own.command_timeout_s", o.command_timeout_s},
                            {"own.model_check_horizon_s", o.model_check_horizon_s},
                            {"own.model_error_weight", o.model_error_weight},
                            {"own.model_error_floor_m", o.model_error_floor_m},
                            {"own.model_turn_error_floor_rad", o.model_turn_error_floor_rad},
                            {"own.disturbed_ratio", o.disturbed_ratio},
                            {"own.push_max_m", o.push_max_m},
                            {"opponents.position_std_m", p.position_std_m},
                            {"opponents.initial_velocity_std_mps", p.initial_velocity_std_mps},
                            {"opponents.gate_base_m", p.gate_base_m},
                            {"opponents.gate_max_m", p.gate_max_m},
                            {"opponents.delete_after_s", p.delete_after_s}},
                           false)) {
    return bad;
  }
  if (auto bad = first_bad({{"ball.rolling_noise_m2ps3", b.rolling_noise_m2ps3},
                            {"ball.sliding_noise_m2ps3", b.sliding_noise_m2ps3},
                            {"ball.near_robot_noise_m2ps3", b.near_robot_noise_m2ps3},
                            {"ball.switch_speed_std_mps", b.switch_speed_std_mps},
                            {"ball.occluded_std_m", b.occluded_std_m},
                            {"ball.wall_restitution", b.wall_restitution},
                            {"ball.wall_bounce_speed_std_mps", b.wall_bounce_speed_std_mps},
                            {"ball.near_robot_distance_m", b.near_robot_distance_m},
                            {"ball.reset_margin_m", b.reset_margin_m},
                            {"ball.slide_refine_s", b.slide_refine_s},
                            {"ball.kick_from_rest_speed_mps", b.kick_from_rest_speed_mps},
                            {"ball.contact_speed_change_mps", b.contact_speed_change_mps},
                            {"ball.dribbler_capture_m", b.dribbler_capture_m},
                            {"ball.dribbler_leaving_speed_mps", b.dribbler_leaving_speed_mps},
                            {"own.free_accel_noise_m2ps3", o.free_accel_noise_m2ps3},
                            {"own.free_alpha_noise_rad2ps3", o.free_alpha_noise_rad2ps3},
                            {"own.commanded_accel_noise_m2ps3", o.commanded_accel_noise_m2ps3},
                            {"own.commanded_alpha_noise_rad2ps3", o.commanded_alpha_noise_rad2ps3},
                            {"own.radio_latency_s", o.radio_latency_s},
                            {"own.wall_friction", o.wall_friction},
                            {"opponents.accel_noise_m2ps3", p.accel_noise_m2ps3},
                            {"opponents.gate_growth_mps", p.gate_growth_mps}},
                           true)) {
    return bad;
  }
  if (b.roll_ratio >= 1.0) return std::string("ball.roll_ratio must be < 1");
  if (b.wall_restitution > 1.0) return std::string("ball.wall_restitution must be <= 1");
  if (o.outliers_to_reset < 1) return std::string("own.outliers_to_reset must be >= 1");
  if (o.model_error_weight > 1.0) return std::string("own.model_error_weight must be <= 1");
  if (p.confirm_frames < 1) return std::string("opponents.confirm_frames must be >= 1");
  if (p.gate_max_m < p.gate_base_m) {
    return std::string("opponents.gate_max_m must be >= opponents.gate_base_m");
  }
  return std::nullopt;
}

}  // namespace stp::tracking
