// The batch commands of the `arena` program:
//
//   arena tournament [SPEC.json] [--out DIR] [--jobs N] [--shard K/N] [--resume]
//                    [--logs none|all|failures]
//   arena merge DIR... --out DIR [--junit F]
//   arena verify DIR [--sample N] [--junit F]
//   arena regret --team T.json --opponent O1.json[,O2.json] --seeds RANGE [--rules r1,r2]
//                [--out DIR] [--jobs N] [--half-s S] [--config M.json] [--resume]
//   arena regret --team T.json --opponent ... [--rules ...] [--half-s S] [--config M.json]
//                --report DIR1,DIR2 [--out DIR]
//   arena ab --a A.json --b B.json --opponents O1.json[,O2.json...] --seeds RANGE [--out DIR]
//            [--jobs N] [--half-s S] [--config M.json] [--resume] [--gate]
//
// Every batch command takes --junit FILE: a JUnit XML summary (junit.h) for CI systems, a case
// per match (tournament, merge), per re-played match (verify, failed on a digest mismatch), per
// verdict (ab), or per opponent and rule besides the matches (regret). `ab` (ab.h) writes
// DIR/ab.json besides the tournament files and prints the comparison; with --gate it exits 3 when,
// after Holm's correction over the opponents, B is significantly worse than A against one of them.
// `regret` (regret.h) writes DIR/regret.json and prints the rates and every verdict with its test.
// With --report it plays nothing: it reads finished runs of the same setup on different seeds
// (regret_journals.h) and writes the report the one run over all their seeds would write.
//
// `tournament` plays a spec (the built-in default without one) into DIR (default
// runs/tournaments/<spec name>), printing progress, then the standings and one replay command.
// It also writes DIR/spec.json, the spec with its team paths made absolute, so that `verify`
// and `merge` know what was played. `merge` merges shard folders into one (journal, match config,
// spec, standings); `verify` re-plays a sample of a folder's journal lines (evenly spread, the
// first and last included) and checks that each gives the same score and log digest.
// `tournament`, `merge`, `ab` and `regret` also write DIR/report.html, a self-contained HTML page
// with inline SVG plots (tournament_html_report.h, ab_html_report.h, regret_html_report.h), and
// print "report: DIR/report.html" as their last line.
// Each returns the exit code: 0, 2 for bad input or a refused merge, 1 when verify finds a
// mismatch or a match failed.
#pragma once

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace arena {

struct TournamentFlags {
  std::string spec;  // empty: the built-in default
  std::string out;
  int jobs = 0;  // 0: the number of cores
  std::string shard;
  bool resume = false;
  std::string logs = "none";
  std::string log_compress;            // none or zstd; empty: zstd for --logs all, else none
  std::filesystem::path default_root;  // where playbooks/ is, for the built-in default
  bool terminal = false;               // stdout is a terminal: redraw a progress bar
  std::string junit;                   // --junit FILE, or empty
};

struct AbFlags {
  std::string a, b, opponents, seeds, out, config, junit, logs = "none";
  std::string log_compress;  // as TournamentFlags' log_compress
  int jobs = 0;
  std::optional<double> half_s;
  bool resume = false;
  bool gate = false;
  bool terminal = false;
};

struct RegretFlags {
  std::string team, opponents, seeds, out, config, rules, junit;
  std::string report;  // --report DIR[,DIR...]: combine finished runs instead of playing
  int jobs = 0;
  std::optional<double> half_s;
  bool resume = false;
  bool terminal = false;
};

int regret_command(const RegretFlags& flags, std::ostream& out, std::ostream& err);

// The exit code of a failed gate, apart from bad input (2) and failed matches (1).
inline constexpr int kGateFailed = 3;

int ab_command(const AbFlags& flags, std::ostream& out, std::ostream& err);

int tournament_command(const TournamentFlags& flags, std::ostream& out, std::ostream& err);
// `junit`: a JUnit XML file to write (a case per merged match, per re-played match), or empty.
// `partial`: merge an incomplete set of shards too (otherwise refused, naming the missing ones).
int merge_command(const std::vector<std::string>& dirs, const std::string& out_dir,
                  const std::string& junit, std::ostream& out, std::ostream& err,
                  bool partial = false);
int verify_command(const std::string& dir, int sample, const std::string& junit, std::ostream& out,
                   std::ostream& err);

}  // namespace arena
