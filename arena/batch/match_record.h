// One finished tournament match as its journal line: who played with which
// colour and seed, the score and outcome, each team's plays (results, selections, final weights;
// with spec.journal_records every play record with the weights after it), its skill transitions
// (Table 11 summed over its robots, "transitions": [[skill, cause, transition, count], ...]),
// perception error and game-quality figures ("quality", as in summary.json: game_quality.h), the
// log digest, and, under
// their own key "wall", the wall-clock figures (the only values that differ between identical
// runs, so that journals compare byte for byte without them).
#pragma once

#include <optional>
#include <string>

#include "arena/batch/standings.h"
#include "arena/batch/tournament_spec.h"
#include "arena/io/json_reader.h"
#include "arena/run/match_summary.h"

namespace arena {

// Nothing in a line depends on paths or folders, so shards run anywhere merge into the bytes of a
// single run; the command that replays a line is built from the spec (replay_command).
Json match_entry(const TournamentSpec& spec, const MatchJob& job, const MatchSummary& summary);
// A match that could not be played (an internal error): recorded with its "error", so that a
// resumed run does not retry it forever and nothing is silently missing.
Json failed_match_entry(const TournamentSpec& spec, const MatchJob& job, const std::string& error);

// The first key of a journal line that says who played (index, key, pairing, yellow, blue, seed)
// and differs from the spec's match `job`, or none: a line edited by hand is caught on resume,
// merge's standings and the report before it is counted (verify replays the rest of the line).
std::optional<std::string> identity_mismatch(const TournamentSpec& spec, const MatchJob& job,
                                             const Json& entry);

// The outcome of a journal line for the standings; nothing for a failed match.
std::optional<MatchOutcome> outcome_of(const Json& entry);

}  // namespace arena
