// A match played into a folder with its reports; see match_folder.h.
#include "arena/report/match_folder.h"

#include <fstream>
#include <string>

#include "arena/report/match_html_report.h"
#include "arena/report/match_report.h"
#include "arena/report/replay_page.h"
#include "arena/run/scenario.h"

namespace arena {

namespace {

bool write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  return static_cast<bool>(out);
}

}  // namespace

Result<MatchSummary> run_match_to_dir(const MatchSetup& setup, std::uint64_t seed,
                                      const std::filesystem::path& out_dir,
                                      LogCompression compression) {
  Result<MatchSummary> run =
      run_scenario_to_dir(match_scenario(setup, seed), seed, out_dir, compression);
  if (!run.ok()) return run;
  // The resolved match config, so that the report's replay command needs nothing else (a
  // tournament writes its DIR/match.json the same way).
  const std::filesystem::path config = out_dir / "match.json";
  if (!write_text(config, to_json(setup.config.world, setup.config.perception).dump(2) + "\n"))
    return InputError(config.string() + ": write failed");
  const Result<std::size_t> view =
      write_replay_page_file(out_dir / run.value().log_file, out_dir / "view.html");
  if (!view.ok()) return view.error();
  const std::filesystem::path report = out_dir / "report.html";
  if (!write_text(report, match_html(setup, run.value(), match_replay_command(setup, seed, config),
                                     "view.html")))
    return InputError(report.string() + ": write failed");
  return run;
}

}  // namespace arena
