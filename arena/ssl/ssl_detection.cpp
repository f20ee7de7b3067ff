// SSL detection frames from logged detections or truth; see ssl_detection.h.
#include "arena/ssl/ssl_detection.h"

namespace arena::ssl {

namespace {

using sim::wire::TeamColour;

float mm(double m) {
  return static_cast<float>(m * 1000.0);
}

// Where the model sees a point at height z_m, or (0, 0) when the camera cannot see it.
sim::wire::PixelPoint pixel(const CameraShot& shot, sim::wire::Vec2 p, double z_m) {
  return shot.model->project({p.x, p.y, z_m}, *shot.rotation).value_or(sim::wire::PixelPoint{});
}

void start(const CameraShot& shot, SSL_DetectionFrame& out) {
  out.Clear();
  out.set_frame_number(shot.frame_number);
  out.set_t_capture(shot.t_capture_s);
  out.set_t_sent(shot.t_sent_s);
  out.set_camera_id(shot.camera_id);
}

void add_ball(const CameraShot& shot, sim::wire::Vec2 pos_m, double confidence, double radius_m,
              SSL_DetectionFrame& out) {
  SSL_DetectionBall* ball = out.add_balls();
  const sim::wire::PixelPoint px = pixel(shot, pos_m, radius_m);
  ball->set_confidence(static_cast<float>(confidence));
  ball->set_x(mm(pos_m.x));
  ball->set_y(mm(pos_m.y));
  ball->set_pixel_x(static_cast<float>(px.u));
  ball->set_pixel_y(static_cast<float>(px.v));
}

SSL_DetectionRobot* add_robot(const CameraShot& shot, TeamColour colour, sim::wire::Vec2 pos_m,
                              double confidence, double height_m, SSL_DetectionFrame& out) {
  SSL_DetectionRobot* robot =
      colour == TeamColour::kYellow ? out.add_robots_yellow() : out.add_robots_blue();
  const sim::wire::PixelPoint px = pixel(shot, pos_m, height_m);
  robot->set_confidence(static_cast<float>(confidence));
  robot->set_x(mm(pos_m.x));
  robot->set_y(mm(pos_m.y));
  robot->set_pixel_x(static_cast<float>(px.u));
  robot->set_pixel_y(static_cast<float>(px.v));
  robot->set_height(mm(height_m));
  return robot;
}

}  // namespace

void fill_vision(const sim::wire::DetectionFrame& d, TeamColour team,
                 const sim::WorldConfig& config, const CameraShot& shot, SSL_DetectionFrame& out) {
  start(shot, out);
  for (const sim::wire::BallDetection& b : d.balls)
    add_ball(shot, b.pos_m, b.confidence, config.ball.radius_m, out);
  for (const sim::wire::RobotDetection& r : d.own) {
    SSL_DetectionRobot* robot =
        add_robot(shot, team, r.pos_m, r.confidence, config.robot.height_m, out);
    if (r.id) robot->set_robot_id(static_cast<unsigned>(*r.id));
    if (r.theta_rad) robot->set_orientation(static_cast<float>(*r.theta_rad));
  }
  for (const sim::wire::RobotDetection& r : d.opponents) {
    add_robot(shot, sim::wire::opponent(team), r.pos_m, r.confidence, config.robot.height_m, out);
  }
}

void fill_truth(const LogFrameLine& line, const sim::WorldConfig& config, const CameraShot& shot,
                SSL_DetectionFrame& out) {
  start(shot, out);
  add_ball(shot, line.ball_m, 1.0, config.ball.radius_m, out);
  for (const LoggedRobot& r : line.robots) {
    SSL_DetectionRobot* robot = add_robot(shot, r.team, r.pos_m, 1.0, config.robot.height_m, out);
    robot->set_robot_id(static_cast<unsigned>(r.id));
    robot->set_orientation(static_cast<float>(r.theta_rad));
  }
}

}  // namespace arena::ssl
