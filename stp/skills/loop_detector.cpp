// One- and two-node loop detection; see loop_detector.h.
#include "stp/skills/loop_detector.h"

#include <algorithm>

namespace stp::skills {

const char* to_string(LoopKind k) {
  switch (k) {
    case LoopKind::kOneNode:
      return "one_node";
    case LoopKind::kTwoNode:
      return "two_node";
  }
  return "one_node";
}

void LoopDetector::on_transition(Skill from, Skill to, std::int64_t frame, sim::wire::Time time) {
  const auto index = [](Skill s) { return static_cast<std::size_t>(s); };
  const std::optional<std::int64_t> left = last_left_[index(to)];
  if (from == to || (left && frame - *left <= config_.reenter_frames)) {
    std::optional<std::int64_t>& quick = last_quick_reentry_[index(to)];
    if (quick && frame - *quick <= config_.one_node_window_frames)
      detect(LoopKind::kOneNode, to, to, time);
    quick = frame;
  }
  last_left_[index(from)] = frame;

  recent_[0] = recent_[1];
  recent_[1] = recent_[2];
  recent_[2] = Step{from, to, frame};
  const std::optional<Step>& s0 = recent_[0];
  const std::optional<Step>& s1 = recent_[1];
  if (s0 && s1 && from != to && s0->from == from && s0->to == to && s1->from == to &&
      s1->to == from && frame - s0->frame <= config_.two_node_window_frames)
    detect(LoopKind::kTwoNode, std::min(from, to), std::max(from, to), time);
}

void LoopDetector::detect(LoopKind kind, Skill a, Skill b, sim::wire::Time time) {
  for (LoopReport& r : reports_) {
    if (r.kind == kind && r.a == a && r.b == b) {
      ++r.count;
      r.last_detected = time;
      return;
    }
  }
  reports_.push_back(LoopReport{kind, a, b, 1, time, time});
}

std::int64_t LoopDetector::detections() const {
  std::int64_t n = 0;
  for (const LoopReport& r : reports_) n += r.count;
  return n;
}

}  // namespace stp::skills
