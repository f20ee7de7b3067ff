// The registry of tactics (paper, Table 2): every tactic's declaration (tactic_declaration.h),
// in the table's order, then the arena's additions. A plain constant table built once from the
// declarations that sit beside each tactic's class; nothing registers itself at run time.
#pragma once

#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "stp/tactics/tactic.h"
#include "stp/tactics/tactic_declaration.h"
#include "stp/tactics/tactic_spec.h"
#include "stp/tactics/tactic_tuning.h"

namespace stp::tactics {

std::span<const TacticDeclaration> tactic_registry();
// By name or alias (exact, lower case); nullptr for no tactic.
const TacticDeclaration* find_tactic(std::string_view name);
// The tactic names, in the registry's order.
std::vector<std::string_view> tactic_names();
// The spec's tactic; `stop`, the safe behaviour, for a spec that fits no declaration (the play
// language only makes specs that fit). Tuned tactics take their config from `tuning`.
std::unique_ptr<Tactic> make_tactic(const TacticSpec& spec, const TacticTuning& tuning = {});

}  // namespace stp::tactics
