// SSL vision detection frames from a match log: one per camera frame of a team, either what
// that team's camera saw through its vision (the detections the log carries for it) or the
// ground truth of the frame line at the capture tick. Positions in millimetres, headings in
// radians, in the world frame (SSL vision's frame: origin at the centre, x along the field, y to
// its left); pixel positions are the object's centre projected through the camera model the
// geometry packet carries, at ball-centre or robot-top height.
//
// A team's own robots are its colour's robots with their ids and headings; its opponents are
// the other colour's, without id or heading (a 2004 team's vision cannot tell them apart).
#pragma once

#include "arena/log/log_stream.h"
#include "ssl_vision_detection.pb.h"

namespace arena::ssl {

// What the frame came from and when: the camera's id and model, its capture and send times.
struct CameraShot {
  unsigned camera_id = 0;
  const sim::wire::CameraModel* model = nullptr;
  const sim::wire::Mat3* rotation = nullptr;  // model->rotation(), computed once
  std::uint32_t frame_number = 0;
  double t_capture_s = 0.0;
  double t_sent_s = 0.0;
};

// A team's logged detections of one frame.
void fill_vision(const sim::wire::DetectionFrame& detections, sim::wire::TeamColour team,
                 const sim::WorldConfig& config, const CameraShot& shot, SSL_DetectionFrame& out);

// The truth of a frame line: the ball and every robot, confidence 1.
void fill_truth(const LogFrameLine& line, const sim::WorldConfig& config, const CameraShot& shot,
                SSL_DetectionFrame& out);

}  // namespace arena::ssl
