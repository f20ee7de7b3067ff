// A team camera's blackouts, drop bursts and bumps; see camera_faults.h.
#include "sim/camera_faults.h"

#include <algorithm>
#include <string>

namespace sim {

CameraFaults::CameraFaults(const FaultConfig& faults, wire::TeamColour team,
                           const wire::CameraModel& model, wire::TickRate rate,
                           std::uint64_t match_seed)
    : model_(model) {
  for (const CameraBlackout& b : faults.camera_blackouts) {
    if (b.team == team) windows_.push_back({rate.ticks(b.start_s), rate.ticks(b.end_s), 1.0, {}});
  }
  for (std::size_t i = 0; i < faults.frame_drops.size(); ++i) {
    const FrameDropBurst& b = faults.frame_drops[i];
    if (b.team != team) continue;
    windows_.push_back({rate.ticks(b.start_s), rate.ticks(b.end_s), b.drop_rate,
                        wire::RandomStream(match_seed, "faults/frame_drops/" + std::to_string(i))});
  }
  for (const CameraBump& b : faults.camera_bumps) {
    if (b.team == team) bumps_.push_back({rate.ticks(b.t_s), b});
  }
  std::stable_sort(bumps_.begin(), bumps_.end(),
                   [](const Bump& a, const Bump& b) { return a.tick < b.tick; });
}

bool CameraFaults::lost(wire::Time capture) {
  bool lost = false;
  for (Window& w : windows_) {
    if (capture.tick < w.start_tick || capture.tick >= w.end_tick) continue;
    // Every burst draws for every frame of its window, so that one burst's draws do not depend
    // on another's.
    const bool drop = w.stream ? w.stream->bernoulli(w.drop_rate) : true;
    lost = lost || drop;
  }
  return lost;
}

std::optional<wire::CameraModel> CameraFaults::bumped(wire::Time now) {
  bool moved = false;
  for (; next_bump_ < bumps_.size() && bumps_[next_bump_].tick <= now.tick; ++next_bump_) {
    model_ = bumped_model(model_, bumps_[next_bump_].shift);
    moved = true;
  }
  if (!moved) return std::nullopt;
  return model_;
}

wire::CameraModel bumped_model(wire::CameraModel model, const CameraBump& bump) {
  model.position_m.x += bump.dx_m;
  model.position_m.y += bump.dy_m;
  model.position_m.z += bump.dz_m;
  model.rx_rad += bump.drx_rad;
  model.ry_rad += bump.dry_rad;
  model.rz_rad += bump.drz_rad;
  return model;
}

}  // namespace sim
