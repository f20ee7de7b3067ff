// On-line detection of skill loops (paper, section 6.2: "we also monitor for the presence of one
// node, and two node loops, on-line. Thus, we can quickly determine when skills transitions
// oscillate, or a skill fails to transition to another skill as appropriate"). Fed every
// transition of one robot's machine in order, with the robot's frame count:
//   - one-node loop at A: A is re-entered quickly (from itself: a machine restarted at the skill
//     it was in; or at most reenter_frames frames after it was left: A -> B -> A bounced back)
//     repeatedly: a second quick re-entry within one_node_window_frames of the first. A single
//     bounce is normal (GotoBall -> Kick -> GotoBall takes two frames when the kick fires);
//   - two-node loop {A, B}: the last three transitions were A -> B, B -> A, A -> B, spanning at
//     most two_node_window_frames frames (an oscillation).
// Each loop (kind and skills) is reported once, with how often it was detected and when first
// and last; reports keep the order of first detection. A loop is data for the log, never an
// error: the chain bound of the machine (skill_machine.h) keeps any loop from hanging a frame.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "sim/wire/time.h"
#include "stp/skills/skill.h"

namespace stp::skills {

enum class LoopKind { kOneNode, kTwoNode };

const char* to_string(LoopKind k);

struct LoopDetectorConfig {
  int reenter_frames = 2;           // left and entered again within this: a quick re-entry
  int one_node_window_frames = 30;  // two quick re-entries within this (1 s at 30 Hz): one-node
  int two_node_window_frames = 10;  // A -> B -> A -> B within this (1/3 s at 30 Hz): two-node
  bool operator==(const LoopDetectorConfig&) const = default;
};

struct LoopReport {
  LoopKind kind = LoopKind::kOneNode;
  Skill a = Skill::kStop;  // the skill (one-node), or the first of the pair in enum order
  Skill b = Skill::kStop;  // == a for a one-node loop
  std::int64_t count = 0;  // detections
  sim::wire::Time first_detected;
  sim::wire::Time last_detected;
  bool operator==(const LoopReport&) const = default;
};

class LoopDetector {
 public:
  explicit LoopDetector(const LoopDetectorConfig& config = {}) : config_(config) {}

  void on_transition(Skill from, Skill to, std::int64_t frame, sim::wire::Time time);
  const std::vector<LoopReport>& reports() const { return reports_; }
  // All detections of all loops.
  std::int64_t detections() const;
  const LoopDetectorConfig& config() const { return config_; }

 private:
  struct Step {
    Skill from;
    Skill to;
    std::int64_t frame;
  };
  void detect(LoopKind kind, Skill a, Skill b, sim::wire::Time time);

  LoopDetectorConfig config_;
  std::array<std::optional<std::int64_t>, kSkillCount> last_left_{};
  std::array<std::optional<std::int64_t>, kSkillCount> last_quick_reentry_{};
  std::array<std::optional<Step>, 3> recent_{};  // the last three transitions, oldest first
  std::vector<LoopReport> reports_;
};

}  // namespace stp::skills
