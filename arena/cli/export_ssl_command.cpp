// `arena export-ssl LOG --out FILE.log[.gz] [--source vision|truth] [--team yellow|blue]`: a
// match log as an SSL log file for the SSL community's log players and viewers
// (arena/ssl/ssl_export.h, docs/ssl-export.md). Prints what it wrote; a log that cannot be read
// (truncated, corrupt, not a match log) is reported with its file and line, exit code 2.
#include <iostream>
#include <map>
#include <memory>
#include <string>

#include "arena/cli/commands.h"
#include "arena/io/json_reader.h"
#include "arena/io/number_format.h"
#include "arena/ssl/ssl_export.h"

namespace arena::cli {

namespace {

struct ExportSslOptions {
  std::string log;
  std::string out;
  ssl::Source source = ssl::Source::kVision;
  std::string team;  // "yellow", "blue" or empty for both
};

int run_export_ssl_command(const ExportSslOptions& options) {
  ssl::ExportOptions export_options;
  export_options.log = options.log;
  export_options.out = options.out;
  export_options.source = options.source;
  if (!options.team.empty()) {
    export_options.team =
        options.team == "yellow" ? sim::wire::TeamColour::kYellow : sim::wire::TeamColour::kBlue;
  }
  ssl::ExportCounts counts;
  try {
    counts = ssl::export_ssl(export_options);
  } catch (const InputError& e) {
    return bad_input(e.what());
  }
  std::cout << "export-ssl " << options.log << " (" << counts.frame_lines << " frame lines, "
            << fixed(counts.duration_s, 1) << " s)\n";
  std::cout << "out        " << options.out << ": " << counts.records << " records\n";
  for (int camera = 0; camera < 2; ++camera) {
    if (counts.detection_frames[camera] == 0) continue;
    std::cout << "camera " << camera << "   " << (camera == 0 ? "yellow" : "blue") << "'s, "
              << counts.detection_frames[camera] << " detection frames ("
              << (options.source == ssl::Source::kVision ? "vision" : "truth") << ")\n";
  }
  std::cout << "geometry   " << counts.geometry_packets << " packets\n";
  std::cout << "referee    " << counts.referee_messages << " messages\n";
  return 0;
}

}  // namespace

Command add_export_ssl_command(CLI::App& app) {
  auto options = std::make_shared<ExportSslOptions>();
  CLI::App* command = app.add_subcommand(
      "export-ssl", "Write a match log as an SSL log file (vision and referee messages).");
  command->add_option("log", options->log, "Match log (log.jsonl)")->required();
  command->add_option("--out", options->out, "SSL log file to write (FILE.log, or FILE.log.gz)")
      ->required();
  const std::map<std::string, ssl::Source> sources = {{"vision", ssl::Source::kVision},
                                                      {"truth", ssl::Source::kTruth}};
  command
      ->add_option("--source", options->source,
                   "Detection frames from each team's vision (default) or the ground truth")
      ->transform(CLI::CheckedTransformer(sources, CLI::ignore_case));
  command
      ->add_option("--team", options->team,
                   "Only this team's camera (default: both; camera 0 is yellow's, 1 blue's)")
      ->check(CLI::IsMember({"yellow", "blue"}));
  return {command, [options] { return run_export_ssl_command(*options); }};
}

}  // namespace arena::cli
