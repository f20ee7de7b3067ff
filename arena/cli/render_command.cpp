// `arena render LOG --frame K [--out FILE.svg]`: draws frame line K (0-based) of a match log as
// a top-down SVG of the field (arena/report/field_svg.h): robots, ball and, for each robot of an
// acting team, its tactic and skill, its path, its aim and its target. Written to FILE.svg, or
// to stdout without --out.
#include <cstdint>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include "arena/cli/commands.h"
#include "arena/report/field_svg.h"
#include "arena/report/log_frame.h"

namespace arena::cli {

namespace {

struct RenderOptions {
  std::string log;
  std::int64_t frame = 0;
  std::string out;  // empty: stdout
};

int run_render_command(const RenderOptions& options) {
  const Result<FieldPicture> picture = read_log_frame(options.log, options.frame);
  if (!picture.ok()) return bad_input(picture.error().what());
  const std::string svg = field_svg(picture.value());
  if (options.out.empty()) {
    std::cout << svg;
    return 0;
  }
  std::ofstream out(options.out, std::ios::binary | std::ios::trunc);
  out << svg;
  out.close();
  if (!out) return bad_input("--out: " + options.out + ": cannot write file");
  std::cout << "render    " << options.log << " frame " << options.frame << "\n";
  std::cout << "out       " << options.out << " (SVG)\n";
  return 0;
}

}  // namespace

Command add_render_command(CLI::App& app) {
  auto options = std::make_shared<RenderOptions>();
  CLI::App* render = app.add_subcommand(
      "render", "Draw frame line K of a match log as a top-down SVG of the field.");
  render->add_option("log", options->log, "Match log (log.jsonl)")->required();
  render->add_option("--frame", options->frame, "Frame line, 0-based")->required();
  render->add_option("--out", options->out, "SVG file to write (default: stdout)");
  return {render, [options] { return run_render_command(*options); }};
}

}  // namespace arena::cli
