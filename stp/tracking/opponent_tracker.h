// The opponents' tracks (paper, section 2.2.1: opponents are seen by their centre marker only,
// so their detections have no id). Each frame, the tracks are predicted to its capture time and
// the detections are assigned to them optimally (assignment.h) on squared distance within a
// gate that widens while a track goes unseen; a detection left over starts a tentative track,
// reported once it has been seen in confirm_frames consecutive frames and then given the next
// track id (ids are never reused, so a track id names one robot for as long as it is tracked).
// A tentative track that misses a frame is dropped; a confirmed one after delete_after_s unseen.
//
//   leaving both a track and a detection unmatched costs the track's gate^2, so a pair closer
//   than the gate is always preferred; a pair outside the gate is forbidden.
#pragma once

#include <array>
#include <span>

#include "sim/wire/time.h"
#include "sim/wire/vec2.h"
#include "stp/tracking/opponent_filter.h"
#include "stp/tracking/robots_view.h"
#include "stp/tracking/tracked_world.h"
#include "stp/tracking/tracking_config.h"

namespace stp::tracking {

struct OpponentBeliefs {
  std::array<OpponentBelief, kMaxOpponentTracks> items{};
  int count = 0;
  std::span<const OpponentBelief> view() const {
    return {items.data(), static_cast<std::size_t>(count)};
  }
};

class OpponentTracker {
 public:
  OpponentTracker(const OpponentTrackerConfig& config, sim::wire::TickRate rate);

  // One frame captured at t with its (finite) opponent detections, at most
  // kMaxOpponentTracks of them (the tracker counts and drops the rest).
  void update(sim::wire::Time t, std::span<const sim::wire::Vec2> detections,
              TrackingDiagnostics& diagnostics);
  // Confirmed tracks predicted to `now`, by track id; the tracks are not changed.
  OpponentBeliefs beliefs(sim::wire::Time now) const;

 private:
  struct Track {
    bool active = false;
    bool confirmed = false;
    int id = -1;   // given on confirmation
    int hits = 0;  // consecutive frames with a detection
    bool seen = false;
    sim::wire::Time last_seen;
    OpponentFilter filter;
  };

  double gate_m(const Track& track, sim::wire::Time t) const;
  void associate(sim::wire::Time t, std::span<const sim::wire::Vec2> detections,
                 std::array<int, kMaxOpponentTracks>& detection_of_track,
                 std::array<bool, kMaxOpponentTracks>& detection_used) const;
  void start_track(sim::wire::Time t, sim::wire::Vec2 pos_m, TrackingDiagnostics& diagnostics);

  OpponentTrackerConfig config_;
  sim::wire::TickRate rate_;
  std::array<Track, kMaxOpponentTracks> tracks_{};
  int next_id_ = 0;
};

}  // namespace stp::tracking
