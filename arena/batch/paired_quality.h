// The game-quality figures of an A/B comparison, paired (game_quality_totals.h has the figures,
// docs/log-format.md their definitions): so a playbook change is judged on how it plays, not
// only on its goal difference. A's and B's matches pair on the same opponent, seed and colour
// (ab.h). Per opponent and over all of them, each figure gives:
//  - counts per 20 min and the possession share: A's and B's means, the paired mean difference
//    B - A with its 95 % bootstrap interval and Wilcoxon's signed-rank p (compare_paired,
//    statistics.h), n = pairs;
//  - proportions (pass completion, restarts ready, ...): A's and B's pooled proportions over the
//    paired matches and the difference B - A with Newcombe's 95 % interval, n = trials on each
//    side (each pass or restart an independent trial, the approximation the totals make too).
// Each figure is its own test at 5 %, not corrected over the 23 figures: they describe the
// change. The A/B verdict, and its gate, stay on the goal difference with Holm over the
// opponents.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "arena/batch/game_quality_totals.h"
#include "arena/batch/statistics.h"
#include "arena/io/json_reader.h"

namespace arena {

struct PairedQualityFigure {
  std::string figure;
  QualityFigureKind kind = QualityFigureKind::kPer20Min;
  bool target = false;
  PairedComparison paired;  // kPer20Min and kShare: a = A, b = B
  // kProportion: the pooled proportions and Newcombe's interval of B - A.
  std::int64_t a_successes = 0, a_trials = 0, b_successes = 0, b_trials = 0;
  std::optional<Interval> difference_ci;
};

struct PairedQuality {
  std::string opponent;  // "overall" for all of them
  int pairs = 0;         // pairs of matches that both have figures
  std::vector<PairedQualityFigure> figures;
};

// Per opponent (in `opponents`' order), then "overall". Lines of teams other than "A" and "B"
// against an opponent are ignored; the bootstrap draws from streams named by `digest`, the
// opponent and the figure.
std::vector<PairedQuality> paired_quality(const std::vector<Json>& entries,
                                          const std::vector<std::string>& opponents,
                                          const std::string& digest);

// "B - A" of a figure as text: "-1.25 [-2.50, 0.10] p=0.0810" or "+12.0% [3.1%, 20.2%]".
std::string paired_difference_text(const PairedQualityFigure& f);
// A's and B's value as text: means, or "45.0% (45/100)".
std::string paired_side_text(const PairedQualityFigure& f, bool b);
// Whether the figure's interval excludes 0 (its test at 5 %).
bool paired_difference_clear(const PairedQualityFigure& f);

Json to_json(const std::vector<PairedQuality>& quality);
// The target figures and the goals, shots and possession, per opponent, as text.
std::string paired_quality_text(const std::vector<PairedQuality>& quality);

}  // namespace arena
