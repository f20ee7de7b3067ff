// `arena view LOG [--out FILE.html]`: writes the replay page of a match log
// (arena/report/replay_page.h): one self-contained HTML file to open in a browser, by default
// beside the log (DIR/view.html for DIR/log.jsonl, else the log's name with .html).
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "arena/cli/commands.h"
#include "arena/report/replay_page.h"

namespace arena::cli {

namespace {

struct ViewOptions {
  std::string log;
  std::string out;  // empty: beside the log
};

int run_view_command(const ViewOptions& options) {
  const std::filesystem::path page =
      options.out.empty() ? replay_page_path(options.log) : std::filesystem::path(options.out);
  const Result<std::size_t> frames = write_replay_page_file(options.log, page);
  if (!frames.ok()) return bad_input(frames.error().what());
  std::cout << "view      " << options.log << " (" << frames.value() << " frames)\n";
  std::cout << "out       " << page.string() << " (HTML, open it in a browser)\n";
  return 0;
}

}  // namespace

Command add_view_command(CLI::App& app) {
  auto options = std::make_shared<ViewOptions>();
  CLI::App* view = app.add_subcommand(
      "view",
      "Write the replay page of a match log: one HTML file to watch the match in a browser.");
  view->add_option("log", options->log, "Match log (log.jsonl)")->required();
  view->add_option("--out", options->out,
                   "HTML file to write (default: view.html beside log.jsonl, else LOG.html)");
  return {view, [options] { return run_view_command(*options); }};
}

}  // namespace arena::cli
