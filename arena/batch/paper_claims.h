// The claims of the paper's results section (section 6: Fig. 5 to 8, Table 11, Tables 9 and 10)
// that `arena reproduce` checks, each with the paper's own statement and numbers, the paper
// scenario that sets up its situation (scenarios/paper/) and the criterion of that scenario's
// "expect" section that says what counts as reproduced, with the target rate over seeds
// (the targets are those of the reproduction's specification: a figure is one logged instance
// in the paper, so the arena asks for it in most seeds, not in all).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace arena {

struct FigureClaim {
  std::string id;         // "fig5"
  std::string title;      // "Fig. 5: a deflection goal"
  std::string statement;  // the paper's words
  std::string paper_numbers;
  std::string scenario;   // relative to the source root
  std::string criterion;  // the name of the scenario's expect criterion
  double target_rate = 0.0;
  // What the paper's images (a), (b), ... show: one label per step of the criterion's sequence,
  // the moment of that step's event (the frames drawn of one successful run).
  std::vector<std::string> moments;
};

std::vector<FigureClaim> figure_claims();

// One row of the paper's Table 11 (the RoboDragons game), in its names and order.
struct PaperTransition {
  std::string skill;
  std::string cause;
  std::string transition;
  std::int64_t count = 0;
  double percent = 0.0;
};
std::vector<PaperTransition> paper_table_11();

// One row of the paper's Table 9 (ToinAlbatross) or 10 (Field Rangers).
struct PaperPlayRow {
  std::string play;
  double weight = 0.0;
  double selections = 0.0;  // the arena's: a mean over runs
  double selection_percent = 0.0;
};
std::vector<PaperPlayRow> paper_table_9();
std::vector<PaperPlayRow> paper_table_10();

}  // namespace arena
