// A parameter sweep's spec (`arena sweep SPEC.json`, docs/sweep.md): which team config is tuned,
// which of its parameters (team_parameters.h) over which values, against whom, on which seeds
// and with which match config. Read as strictly as a tournament spec (tournament_spec.h), whose
// "seeds" and "match" keys it shares:
//
//   {"name": "speed",
//    "team": "../playbooks/teams/cmdragons.json",
//    "opponents": ["../playbooks/teams/wall.json"],
//    "seeds": {"from": 1, "to": 10},
//    "match": {"half_s": 60, "perception": "detections"},
//    "design": {"kind": "grid"},               or random / latin_hypercube with "samples", "seed"
//    "parameters": {"navigation.max_speed_mps": {"values": [1.6, 1.8]},
//                   "tactics.shoot.threshold": {"from": 0.3, "to": 0.7, "steps": 3}}}
//
// Paths are relative to the spec's folder. A grid axis gives "values" or "from", "to" and
// "steps" (evenly spaced, both ends included); a random or Latin-hypercube axis gives "from" and
// "to". Every value must be in its parameter's range, and every candidate must keep the
// hysteresis pairs in order. Errors name the file and the key.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "arena/batch/sweep_design.h"
#include "arena/io/json_reader.h"
#include "arena/run/match.h"

namespace arena {

inline constexpr int kMaxSweepCandidates = 1000;

struct SweepSpec {
  std::string name;
  std::filesystem::path team;  // resolved against the spec's folder
  std::vector<std::filesystem::path> opponents;
  std::vector<std::uint64_t> seeds;
  MatchConfig match;
  Json match_json = Json::object();
  SweepDesign design;
  std::vector<SweepAxis> axes;  // in the spec's order
  Json written;                 // the spec file's JSON
  std::string file;             // the spec file as named, for messages
};

Result<SweepSpec> load_sweep_spec(const std::filesystem::path& path);
Result<SweepSpec> parse_sweep_spec(std::string_view text, std::string_view file,
                                   const std::filesystem::path& base);

}  // namespace arena
