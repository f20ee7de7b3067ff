// The SSL geometry packet; see ssl_geometry.h.
#include "arena/ssl/ssl_geometry.h"

#include <cmath>
#include <numbers>
#include <string>

namespace arena::ssl {

namespace {

float mm(double m) {
  return static_cast<float>(m * 1000.0);
}

int whole_mm(double m) {
  return static_cast<int>(std::lround(m * 1000.0));
}

void add_line(SSL_GeometryFieldSize& field, const char* name, SSL_FieldShapeType type,
              sim::wire::Vec2 p1, sim::wire::Vec2 p2, double thickness_m) {
  SSL_FieldLineSegment* line = field.add_field_lines();
  line->set_name(name);
  line->mutable_p1()->set_x(mm(p1.x));
  line->mutable_p1()->set_y(mm(p1.y));
  line->mutable_p2()->set_x(mm(p2.x));
  line->mutable_p2()->set_y(mm(p2.y));
  line->set_thickness(mm(thickness_m));
  line->set_type(type);
}

}  // namespace

// Shepperd's method: the largest of the four diagonal combinations keeps the division stable.
Quaternion quaternion_of(const sim::wire::Mat3& r) {
  const auto& m = r.m;
  const double trace = m[0][0] + m[1][1] + m[2][2];
  Quaternion q;
  if (trace > 0) {
    const double s = 2.0 * std::sqrt(1.0 + trace);
    q = {(m[2][1] - m[1][2]) / s, (m[0][2] - m[2][0]) / s, (m[1][0] - m[0][1]) / s, s / 4};
  } else if (m[0][0] > m[1][1] && m[0][0] > m[2][2]) {
    const double s = 2.0 * std::sqrt(1.0 + m[0][0] - m[1][1] - m[2][2]);
    q = {s / 4, (m[0][1] + m[1][0]) / s, (m[0][2] + m[2][0]) / s, (m[2][1] - m[1][2]) / s};
  } else if (m[1][1] > m[2][2]) {
    const double s = 2.0 * std::sqrt(1.0 + m[1][1] - m[0][0] - m[2][2]);
    q = {(m[0][1] + m[1][0]) / s, s / 4, (m[1][2] + m[2][1]) / s, (m[0][2] - m[2][0]) / s};
  } else {
    const double s = 2.0 * std::sqrt(1.0 + m[2][2] - m[0][0] - m[1][1]);
    q = {(m[0][2] + m[2][0]) / s, (m[1][2] + m[2][1]) / s, s / 4, (m[1][0] - m[0][1]) / s};
  }
  return q;
}

// Minimises sum (r_d (1 + d r_d^2) - r_u)^2 over distorted radii from the centre to the image's
// farthest corner, r_u being our model's undistorted radius for r_d: d = sum r_d^3 (r_u - r_d) /
// sum r_d^6.
double ssl_distortion(const sim::wire::CameraModel& model) {
  const double corner_px = std::hypot(std::max(model.cx_px, model.width_px - model.cx_px),
                                      std::max(model.cy_px, model.height_px - model.cy_px));
  const double max_rd = corner_px / model.focal_px;
  constexpr int kSamples = 200;
  double num = 0.0, den = 0.0;
  for (int i = 1; i <= kSamples; ++i) {
    const double rd = max_rd * i / kSamples;
    const auto u = model.undistort(rd, 0.0);
    if (!u) continue;
    num += rd * rd * rd * (u->x - rd);
    den += std::pow(rd, 6);
  }
  return den > 0 ? num / den : 0.0;
}

SSL_GeometryCameraCalibration to_ssl(const sim::wire::CameraModel& model, unsigned camera_id) {
  const sim::wire::Mat3 rotation = model.rotation();
  const Quaternion q = quaternion_of(rotation);
  const sim::wire::Vec3 t = rotation * (model.position_m * -1.0);
  SSL_GeometryCameraCalibration c;
  c.set_camera_id(camera_id);
  c.set_focal_length(static_cast<float>(model.focal_px));
  c.set_principal_point_x(static_cast<float>(model.cx_px));
  c.set_principal_point_y(static_cast<float>(model.cy_px));
  c.set_distortion(static_cast<float>(ssl_distortion(model)));
  c.set_q0(static_cast<float>(q.x));
  c.set_q1(static_cast<float>(q.y));
  c.set_q2(static_cast<float>(q.z));
  c.set_q3(static_cast<float>(q.w));
  c.set_tx(mm(t.x));
  c.set_ty(mm(t.y));
  c.set_tz(mm(t.z));
  c.set_derived_camera_world_tx(mm(model.position_m.x));
  c.set_derived_camera_world_ty(mm(model.position_m.y));
  c.set_derived_camera_world_tz(mm(model.position_m.z));
  c.set_pixel_image_width(static_cast<unsigned>(model.width_px));
  c.set_pixel_image_height(static_cast<unsigned>(model.height_px));
  return c;
}

void fill_field(const sim::WorldConfig& config, SSL_GeometryData& geometry) {
  const sim::wire::FieldGeometry& f = config.field;
  SSL_GeometryFieldSize& field = *geometry.mutable_field();
  field.set_field_length(whole_mm(f.length_m));
  field.set_field_width(whole_mm(f.width_m));
  field.set_goal_width(whole_mm(f.goal_width_m));
  field.set_goal_depth(whole_mm(f.goal_depth_m));
  field.set_boundary_width(0);  // 2004: the walls stand on the field's outer lines
  field.set_penalty_area_depth(whole_mm(f.defense_area_depth_m));
  field.set_penalty_area_width(whole_mm(f.defense_area_width_m));
  field.set_center_circle_radius(whole_mm(f.centre_circle_radius_m));
  field.set_line_thickness(whole_mm(f.line_width_m));
  field.set_goal_center_to_penalty_mark(whole_mm(f.penalty_mark_distance_m));
  field.set_goal_height(whole_mm(f.goal_height_m));
  field.set_ball_radius(mm(config.ball.radius_m));
  field.set_max_robot_radius(mm(config.robot.radius_m));

  const double hl = f.half_length(), hw = f.half_width(), lw = f.line_width_m;
  const double depth = f.defense_area_depth_m, half_area = f.defense_area_width_m / 2;
  add_line(field, "TopTouchLine", TopTouchLine, {-hl, hw}, {hl, hw}, lw);
  add_line(field, "BottomTouchLine", BottomTouchLine, {-hl, -hw}, {hl, -hw}, lw);
  add_line(field, "LeftGoalLine", LeftGoalLine, {-hl, -hw}, {-hl, hw}, lw);
  add_line(field, "RightGoalLine", RightGoalLine, {hl, -hw}, {hl, hw}, lw);
  add_line(field, "HalfwayLine", HalfwayLine, {0, -hw}, {0, hw}, lw);
  add_line(field, "CenterLine", CenterLine, {-hl, 0}, {hl, 0}, lw);
  add_line(field, "LeftPenaltyStretch", LeftPenaltyStretch, {-hl + depth, -half_area},
           {-hl + depth, half_area}, lw);
  add_line(field, "RightPenaltyStretch", RightPenaltyStretch, {hl - depth, -half_area},
           {hl - depth, half_area}, lw);
  add_line(field, "LeftFieldLeftPenaltyStretch", LeftFieldLeftPenaltyStretch, {-hl, half_area},
           {-hl + depth, half_area}, lw);
  add_line(field, "LeftFieldRightPenaltyStretch", LeftFieldRightPenaltyStretch, {-hl, -half_area},
           {-hl + depth, -half_area}, lw);
  add_line(field, "RightFieldLeftPenaltyStretch", RightFieldLeftPenaltyStretch, {hl, -half_area},
           {hl - depth, -half_area}, lw);
  add_line(field, "RightFieldRightPenaltyStretch", RightFieldRightPenaltyStretch, {hl, half_area},
           {hl - depth, half_area}, lw);
  SSL_FieldCircularArc* circle = field.add_field_arcs();
  circle->set_name("CenterCircle");
  circle->mutable_center()->set_x(0);
  circle->mutable_center()->set_y(0);
  circle->set_radius(mm(f.centre_circle_radius_m));
  circle->set_a1(0);
  circle->set_a2(static_cast<float>(2 * std::numbers::pi));
  circle->set_thickness(mm(lw));
  circle->set_type(CenterCircle);

  SSL_BallModelStraightTwoPhase& ball = *geometry.mutable_models()->mutable_straight_two_phase();
  ball.set_acc_slide(-config.ball.slide_decel_mps2);
  ball.set_acc_roll(-config.ball.roll_decel_mps2);
  ball.set_k_switch(config.ball.roll_ratio);
}

}  // namespace arena::ssl
