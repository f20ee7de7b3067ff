// One team's execution per frame; see team.h.
#include "stp/team.h"

namespace stp {

namespace {

sim::wire::CameraModel setup_guess(const CameraGuess& g) {
  return vision::initial_guess(g.height_m, g.focal_px);
}

}  // namespace

Team::Team(const TeamConfig& config, sim::wire::TeamColour colour,
           const sim::wire::FieldGeometry& field, sim::wire::TickRate rate,
           sim::wire::RandomStream decisions)
    : config_(config),
      colour_(colour),
      field_(field),
      decisions_(decisions),
      frame_(TeamFrame::first_half(colour)),
      vision_(config.vision, colour, setup_guess(config.camera_guess)),
      tracker_(config.tracking, rate) {}

const CalibrationReport& Team::on_setup_frame(const sim::wire::CameraFrame& frame) {
  const vision::CalibrationResult r = vision::calibrate_camera(
      frame, field_, setup_guess(config_.camera_guess), config_.calibration);
  // A failed calibration keeps its best model only when it is usable at all: a team with a
  // poor camera model still plays, as a real team would, and the report says so.
  if (r.ok() || r.status == vision::CalibrationStatus::kNoConvergence) vision_.set_camera(r.model);
  report_.calibration = CalibrationReport{r.status, r.message, r.model, r.rms_px, r.samples};
  return *report_.calibration;
}

void Team::on_commands_sent(const std::vector<sim::wire::RadioPacket>& packets,
                            sim::wire::Time sent) {
  for (const sim::wire::RadioPacket& p : packets) tracker_.record_command(p, sent);
}

void Team::on_referee(sim::wire::RefereeCommand command) {
  frame_.on_referee(command);
}

std::vector<sim::wire::RadioPacket> Team::on_frame(const sim::wire::CameraFrame& frame,
                                                   sim::wire::Time now) {
  return on_detections(see(frame), now);
}

sim::wire::DetectionFrame Team::see(const sim::wire::CameraFrame& frame) {
  sim::wire::DetectionFrame detections = vision_.process(frame);
  report_.vision = vision_.counts();
  return detections;
}

std::vector<sim::wire::RadioPacket> Team::on_detections(const sim::wire::DetectionFrame& frame,
                                                        sim::wire::Time now) {
  ++report_.frames;
  if (tracker_.update(frame) == tracking::UpdateStatus::kStale) ++report_.stale_frames;
  return think(now);
}

// The decision layers (world model, plays, tactics, skills, navigation) come in later issues;
// until then a team perceives and sends nothing, so its robots stay stopped by their
// watchdogs.
std::vector<sim::wire::RadioPacket> Team::think(sim::wire::Time /*now*/) {
  return {};
}

}  // namespace stp
