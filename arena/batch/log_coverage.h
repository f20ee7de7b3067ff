// Playbook coverage over the game states seen in match logs (the companion of
// playbook_coverage.h's grid): each frame line of each log is a game state for each side, built
// from the logged truth in that side's team frame, with its game state folded from the RefBox
// characters the side was delivered and its predicates updated frame by frame (hysteresis and
// all), as a team playing the playbook would see the match if its perception were perfect. Each
// frame counts for one camera period; frames in a break (halted, half time, a timeout) are left
// out, because no play runs then.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "arena/batch/playbook_coverage.h"
#include "arena/io/json_reader.h"
#include "stp/plays/playbook.h"

namespace arena {

struct LogCoverage {
  std::vector<std::string> plays;
  int many = 0;
  std::int64_t logs = 0;
  std::int64_t frames = 0;   // side-frames counted (two per frame line)
  double seconds = 0.0;      // the time they cover
  std::int64_t holes = 0;    // side-frames where no play applies
  std::int64_t crowded = 0;  // where more than `many` apply
  std::vector<std::int64_t> frames_per_play;
  // Per referee situation and ball owner (RefereeSituation * kBallOwners + BallOwner): frames
  // and holes.
  std::vector<std::int64_t> situation_frames, situation_holes;
};

// Every log.jsonl (or log.jsonl.zst) under each folder (or each file given); a log that cannot be
// read is an error naming the file and the line.
Result<LogCoverage> log_coverage(const stp::plays::Playbook& playbook,
                                 const std::vector<std::filesystem::path>& logs,
                                 const CoverageConfig& config = {});
Json to_json(const LogCoverage& coverage);

}  // namespace arena
