// The `velocity <vx> <vy> <vtheta>` tactic (paper, Table 2, non-active): send the robot a
// fixed velocity through the Velocity machine, straight to motion control's output. It is the
// tactic for tests, calibration and scripted motion, so it means exactly the velocity given:
// robot frame (forward, left, counter-clockwise; SkillParams' convention), and it does not
// apply the placement rules of the other tactics (a scripted velocity that breaks a rule is
// the script's choice).
#pragma once

#include <string_view>

#include "stp/tactics/tactic.h"
#include "stp/tactics/tactic_declaration.h"

namespace stp::tactics {

class Velocity : public Tactic {
 public:
  // The play language's signature and the factory (tactic_declaration.h).
  static TacticDeclaration declaration();
  Velocity(double vx_mps, double vy_mps, double omega_radps);
  std::string_view name() const override { return "velocity"; }
  bool active() const override { return false; }
  TacticOutput run(const TacticContext& ctx) override;
  // Any robot can start at once.
  double estimated_time_s(const TacticContext& ctx) const override;

 private:
  double vx_mps_;
  double vy_mps_;
  double omega_radps_;
};

}  // namespace stp::tactics
