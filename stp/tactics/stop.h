// The `stop` tactic (paper, Table 2, non-active): stand still (the Stop machine). It is also
// what the team gives a robot that has nothing else to do, so it keeps the placement rules
// (position.h): a robot standing in our defense area, or within the keep-out circle of the
// ball during a stoppage, first walks to the nearest legal point and stops there.
#pragma once

#include <string_view>

#include "stp/tactics/position.h"
#include "stp/tactics/tactic.h"
#include "stp/tactics/tactic_declaration.h"

namespace stp::tactics {

class Stop : public Tactic {
 public:
  // The play language's signature and the factory (tactic_declaration.h).
  static TacticDeclaration declaration();
  explicit Stop(PlacementRules rules = {});
  std::string_view name() const override { return "stop"; }
  bool active() const override { return false; }
  TacticOutput run(const TacticContext& ctx) override;
  double estimated_time_s(const TacticContext& ctx) const override;

 private:
  PlacementRules rules_;
};

}  // namespace stp::tactics
