// A tournament spec: which teams meet, on which seeds, with which match
// config, read from JSON as strictly as every other input, and the deterministic list of
// matches it stands for.
//
//   {"name": "opponents",
//    "teams": ["../playbooks/teams/cmdragons.json", "../playbooks/teams/wall.json"],
//    "pairings": "round_robin",            or [["cmdragons", "wall"], ...] by team name
//    "seeds": {"from": 1, "to": 20},       or [1, 2, 7]
//    "match": {"half_s": 60, "perception": "detections", "radio": {"loss_rate": 0.05}}}
//
// Team config paths are relative to the spec's folder; a team's name is its file's stem, and
// names must differ. "match" is a scenario's "config" object (world config overrides and
// "perception", docs/scenario-format.md) with one more key, "half_s", the length of each half
// (default 600, the 2004 rules). Every pairing is played on every seed with both colour
// assignments, the first-named team yellow first.
//
// The match list is ordered pairing by pairing, seed by seed, then colours, and numbered from 0:
// this index is what the journal orders by and what shards split on (match k goes to shard
// k mod N + 1), so it depends on nothing but the spec. The spec digest is the SHA-256 of the
// resolved spec in canonical form: team names, each team config as it will play (its playbook's
// plays printed back from their parse, with their weights, so that editing a play file changes
// the digest), the resolved match config, pairings and seeds.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "arena/io/json_reader.h"
#include "arena/run/match.h"

namespace arena {

struct SpecTeam {
  std::string name;
  std::filesystem::path path;  // as given, resolved against the spec's folder
  MatchTeam as_yellow;         // loaded once per colour: the goalie is checked against each
  MatchTeam as_blue;
};

struct TournamentSpec {
  std::string name;
  std::vector<SpecTeam> teams;
  std::vector<std::pair<std::size_t, std::size_t>> pairings;  // indices into teams
  std::vector<std::uint64_t> seeds;
  MatchConfig match;  // half_s applied
  Json match_json;    // the spec's "match" object as written (for the replay config)
  // Journal lines carry every play record (play, result) and the half-time usage of each team:
  // what `arena regret` needs; off for tournaments, whose lines stay small.
  bool journal_records = false;
  std::string digest;
};

struct MatchJob {
  std::int64_t index = 0;
  std::size_t pairing = 0;  // index into spec.pairings
  std::size_t yellow = 0;   // indices into spec.teams
  std::size_t blue = 0;
  std::uint64_t seed = 0;
  std::string key;  // "<yellow>|<blue>|seed=<seed>": unique per match
};

// Reads and validates a spec; errors name the file and key.
Result<TournamentSpec> load_tournament_spec(const std::filesystem::path& path);
// The same from text; `file` names it in messages and `base` is the folder paths are relative to.
Result<TournamentSpec> parse_tournament_spec(std::string_view text, std::string_view file,
                                             const std::filesystem::path& base);

// A team for a spec built in code (arena ab, arena regret): its config loaded for both colours,
// under `name`.
Result<SpecTeam> load_spec_team(std::string name, const std::filesystem::path& path,
                                const MatchConfig& match);
// The spec's "seeds" (required) and "match" (optional) keys, for other specs written the same
// way (a sweep spec, sweep_spec.h); `as_written` gets the "match" object as written. Throw
// InputError naming the key.
std::vector<std::uint64_t> read_spec_seeds(JsonReader& root);
MatchConfig read_spec_match(JsonReader& root, Json& as_written);
// Sets the digest of a spec built in code from its canonical form.
void seal(TournamentSpec& spec);
// Seeds from the command line: "7", "1-20" (inclusive) or "1,2,9"; errors name --seeds.
Result<std::vector<std::uint64_t>> parse_seed_list(std::string_view text);

// Every match of the spec, by index.
std::vector<MatchJob> match_jobs(const TournamentSpec& spec);

// "K/N" with 1 <= K <= N.
struct Shard {
  int k = 1;
  int n = 1;
  bool operator==(const Shard&) const = default;
};
Result<Shard> parse_shard(std::string_view text);
std::string to_string(const Shard& shard);
// The jobs of one shard: those whose index mod N is K - 1.
std::vector<MatchJob> shard_jobs(const std::vector<MatchJob>& jobs, const Shard& shard);

// The spec's canonical form, whose SHA-256 is its digest.
Json canonical_json(const TournamentSpec& spec);

}  // namespace arena
