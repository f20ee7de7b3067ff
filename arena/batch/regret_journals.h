// Several `arena regret` runs of one setup, played on different seeds (one after another, or on
// different machines), read back as the single run over all their seeds: the report of the
// combined journals is the report that one run with the union of the seeds writes, byte for
// byte (docs/regret.md, "More seeds later"). So a regret measurement can grow seed by seed
// without replaying what it already has, and its verdicts come from the one tested
// implementation (regret_verdicts.h).
//
// Each folder must hold a finished run of this setup: its journal's spec digest is checked
// against the setup rebuilt on the seeds that journal played, and every one of that spec's
// matches must be in it. A seed found in two folders must have the same result (log digest) in
// both; it counts once.
#pragma once

#include <filesystem>
#include <vector>

#include "arena/batch/regret.h"

namespace arena {

struct CombinedRegret {
  TournamentSpec spec;        // the setup on the union of the seeds, in ascending order
  std::vector<Json> entries;  // one per match of `spec`, in its match order, "index" renumbered
};

// `setup.seeds` is ignored: the seeds are those of the journals in `dirs`. Errors name the
// folder (and the match) and say what to do.
Result<CombinedRegret> combine_regret_journals(const RegretSetup& setup,
                                               const std::vector<std::filesystem::path>& dirs);

}  // namespace arena
