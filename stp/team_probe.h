// The harness's read-only window into a team, beside its report (DESIGN.md section 3: what the
// arena reads of a team is for the log and the summary only). It gives what a frame line or a
// match summary needs beyond the last frame's report: the belief predicted to any instant (the
// log's frame lines are written at camera ticks, not when frames arrive), each robot's skill
// statistics (Table 11), and the play engine's history and weights (Tables 9 and 10). Nothing
// read here flows back into the team, so a match is the same whether it is read or not.
#pragma once

#include <vector>

#include "stp/team.h"

namespace stp {

class TeamProbe {
 public:
  explicit TeamProbe(const Team& team) : team_(&team) {}

  // The team's belief about the world at `now`, in the world frame.
  tracking::TrackedWorld belief(sim::wire::Time now) const { return team_->tracker_.belief(now); }
  // Each robot's skill transition statistics and loops so far (empty for a team that does not
  // act).
  std::vector<RobotSkillStats> skill_stats() const;
  // The play engine (history, weights, usage), for a team with a playbook.
  const plays::PlayEngine* plays() const { return team_->engine_ ? &*team_->engine_ : nullptr; }

 private:
  const Team* team_;
};

}  // namespace stp
