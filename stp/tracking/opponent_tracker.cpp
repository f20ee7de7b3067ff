// Opponent association and track life; see opponent_tracker.h.
#include "stp/tracking/opponent_tracker.h"

#include <algorithm>

#include "stp/tracking/assignment.h"

namespace stp::tracking {

namespace {

using sim::wire::Time;
using sim::wire::Vec2;

// The cost of a forbidden pair: large but finite, so the Hungarian method stays exact.
constexpr double kForbidden = 1e9;

}  // namespace

OpponentTracker::OpponentTracker(const OpponentTrackerConfig& config, sim::wire::TickRate rate)
    : config_(config), rate_(rate) {}

double OpponentTracker::gate_m(const Track& track, Time t) const {
  const double unseen_s = rate_.seconds(t - track.last_seen);
  return std::min(config_.gate_max_m, config_.gate_base_m + config_.gate_growth_mps * unseen_s);
}

// Square problem over T tracks and D detections (T + D rows and columns):
//   [ pair costs (T x D)        | miss: gate^2 on the diagonal (T x T) ]
//   [ new: 0 on diagonal (D x D) | 0 (D x T)                           ]
void OpponentTracker::associate(Time t, std::span<const Vec2> detections,
                                std::array<int, kMaxOpponentTracks>& detection_of_track,
                                std::array<bool, kMaxOpponentTracks>& detection_used) const {
  std::array<int, kMaxOpponentTracks> track_index{};
  int n_tracks = 0;
  for (int i = 0; i < kMaxOpponentTracks; ++i) {
    if (tracks_[static_cast<std::size_t>(i)].active) track_index[n_tracks++] = i;
  }
  const int n_dets = static_cast<int>(detections.size());
  AssignmentProblem problem;
  problem.size = n_tracks + n_dets;
  for (auto& row : problem.cost) row.fill(kForbidden);
  for (int r = 0; r < n_tracks; ++r) {
    const Track& track = tracks_[static_cast<std::size_t>(track_index[r])];
    const double gate = gate_m(track, t);
    for (int d = 0; d < n_dets; ++d) {
      const double d2 =
          (detections[static_cast<std::size_t>(d)] - track.filter.pos_m()).squared_norm();
      if (d2 < gate * gate) problem.cost[r][d] = d2;
    }
    problem.cost[r][n_dets + r] = gate * gate;
  }
  for (int d = 0; d < n_dets; ++d) {
    problem.cost[n_tracks + d][d] = 0.0;
    for (int r = 0; r < n_tracks; ++r) problem.cost[n_tracks + d][n_dets + r] = 0.0;
  }
  const auto col_of_row = solve_assignment(problem);
  for (int r = 0; r < n_tracks; ++r) {
    const int col = col_of_row[static_cast<std::size_t>(r)];
    if (col >= 0 && col < n_dets && problem.cost[r][col] < kForbidden) {
      detection_of_track[static_cast<std::size_t>(track_index[r])] = col;
      detection_used[static_cast<std::size_t>(col)] = true;
    }
  }
}

void OpponentTracker::start_track(Time t, Vec2 pos_m, TrackingDiagnostics& diagnostics) {
  for (Track& track : tracks_) {
    if (track.active) continue;
    track = Track{};
    track.active = true;
    track.hits = 1;
    track.seen = true;
    track.last_seen = t;
    track.filter = OpponentFilter(config_, t, pos_m);
    if (config_.confirm_frames <= 1) {
      track.confirmed = true;
      track.id = next_id_++;
      ++diagnostics.opponent_tracks_created;
    }
    return;
  }
  ++diagnostics.overflow_detections;  // every slot holds a track
}

void OpponentTracker::update(Time t, std::span<const Vec2> detections,
                             TrackingDiagnostics& diagnostics) {
  if (detections.size() > static_cast<std::size_t>(kMaxOpponentTracks)) {
    diagnostics.overflow_detections +=
        static_cast<std::int64_t>(detections.size()) - kMaxOpponentTracks;
    detections = detections.first(kMaxOpponentTracks);
  }
  for (Track& track : tracks_) {
    if (track.active) track.filter.predict(t, config_, rate_);
  }
  std::array<int, kMaxOpponentTracks> detection_of_track;
  detection_of_track.fill(-1);
  std::array<bool, kMaxOpponentTracks> detection_used{};
  associate(t, detections, detection_of_track, detection_used);

  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    Track& track = tracks_[i];
    if (!track.active) continue;
    const int d = detection_of_track[i];
    if (d < 0) {
      track.hits = 0;
      track.seen = false;
      // A tentative track must be seen in consecutive frames; a confirmed one may coast.
      const bool expired = rate_.seconds(t - track.last_seen) > config_.delete_after_s;
      if (!track.confirmed || expired) {
        if (track.confirmed) ++diagnostics.opponent_tracks_deleted;
        track.active = false;
      }
      continue;
    }
    track.filter.correct(detections[static_cast<std::size_t>(d)], config_);
    track.seen = true;
    track.last_seen = t;
    ++track.hits;
    if (!track.confirmed && track.hits >= config_.confirm_frames) {
      track.confirmed = true;
      track.id = next_id_++;
      ++diagnostics.opponent_tracks_created;
    }
  }
  for (std::size_t d = 0; d < detections.size(); ++d) {
    if (!detection_used[d]) start_track(t, detections[d], diagnostics);
  }
}

OpponentBeliefs OpponentTracker::beliefs(Time now) const {
  OpponentBeliefs out;
  for (const Track& track : tracks_) {
    if (!track.active || !track.confirmed) continue;
    OpponentFilter f = track.filter;
    f.predict(now, config_, rate_);
    out.items[static_cast<std::size_t>(out.count++)] = {
        track.id,      f.pos_m(),  f.vel_mps(),
        f.pos_std_m(), track.seen, rate_.seconds(std::max<std::int64_t>(0, now - track.last_seen))};
  }
  std::sort(
      out.items.begin(), out.items.begin() + out.count,
      [](const OpponentBelief& a, const OpponentBelief& b) { return a.track_id < b.track_id; });
  return out;
}

}  // namespace stp::tracking
