// A team's camera and its delayed line to the team; see camera_link.h.
#include "sim/camera_link.h"

#include <utility>

#include "sim/world.h"

namespace sim {

CameraLink::CameraLink(CameraOutput output, const WorldConfig& world, const DetectionNoise& noise,
                       wire::TeamColour team, wire::RandomStream stream, CameraFaults faults)
    : output_(output),
      line_(wire::TickRate{world.physics.physics_hz}.ticks(world.camera.latency_s)),
      faults_(std::move(faults)),
      calibrated_(world.camera.models[wire::index(team)]) {
  if (output == CameraOutput::kPixels) {
    camera_.emplace(world.camera, world.field, world.robot, world.ball, team, stream);
  } else {
    detection_camera_.emplace(world.camera, noise, world.robot, world.ball, team, stream);
  }
}

std::optional<wire::CameraFrame> CameraLink::setup_frame(wire::Time now) {
  if (!camera_) return std::nullopt;
  wire::CameraFrame frame = spare_frame();
  camera_->render_empty_field(now, frame);
  frame.setup = true;
  return frame;
}

wire::CameraFrame CameraLink::spare_frame() {
  if (spare_frames_.empty()) return {};
  wire::CameraFrame frame = std::move(spare_frames_.back());
  spare_frames_.pop_back();
  return frame;
}

void CameraLink::recycle(wire::CameraFrame&& frame) {
  if (!camera_) return;
  frame.setup = false;
  spare_frames_.push_back(std::move(frame));
}

bool CameraLink::capture(const WorldTruth& truth, std::int64_t sequence) {
  if (const std::optional<wire::CameraModel> moved = faults_.bumped(truth.now)) {
    if (camera_) camera_->move_to(*moved);
    if (detection_camera_) detection_camera_->move_to(calibrated_, *moved);
  }
  if (faults_.lost(truth.now)) return false;
  CameraDelivery next{truth, {}, {}};
  if (camera_) {
    next.frame = spare_frame();
    if (!camera_->capture(truth, sequence, next.frame)) {
      recycle(std::move(next.frame));
      return false;
    }
  } else if (std::optional<wire::DetectionFrame> d = detection_camera_->capture(truth, sequence)) {
    next.detections = std::move(*d);
  } else {
    return false;
  }
  line_.send(std::move(next), truth.now);
  return true;
}

}  // namespace sim
