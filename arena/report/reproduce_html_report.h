// The page of `arena reproduce` (DIR/report.html): per claim of the paper's section 6, the paper's
// statement and numbers beside the arena's (success rate with its Wilson interval, the
// sequence's time, the verdict and its rule), Fig. 5-style frames of one successful run at the
// moments the paper's images show (field_svg.h), Table 11 in the paper's layout (skill, cause,
// transition, count, percent) beside the paper's, and the half-time Tables 9 and 10 of the short
// adaptation experiment beside the paper's.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "arena/batch/paper_claims.h"
#include "arena/batch/reproduction.h"

namespace arena {

struct ClaimFrames {
  std::vector<std::pair<std::string, std::string>> frames;  // caption and SVG
};

struct OpponentPlayTable {
  std::string opponent;
  std::vector<PaperPlayRow> rows;  // the arena's mean half-time weights, selections, shares
};

struct ReproductionPage {
  std::string command;
  std::vector<std::pair<std::string, std::string>> facts;
  std::vector<ClaimResult> claims;
  std::vector<ClaimFrames> frames;  // one per claim
  std::optional<Table11Result> table_11;
  std::string table_11_setup;  // which match
  std::vector<OpponentPlayTable> tables_9_10;
  std::string tables_9_10_setup;
  std::string tables_9_10_note;
};

std::string reproduction_html(const ReproductionPage& page);

}  // namespace arena
